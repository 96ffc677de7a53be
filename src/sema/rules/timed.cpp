// Section C: timed expressions and clocks (TE1–TE5, TS1, and the TimedCondition warning).
#include <algorithm>

#include "sema/rules/rules.h"

namespace rc::sema::rules {

using namespace ast;

namespace {

bool isTimed(const Expr& e) { return e.kind == ExprKind::Since || e.kind == ExprKind::SinceEntry; }

bool containsTimed(const Expr& e) {
  bool found = false;
  forEachExpr(e, nullptr, [&](const Expr& x, const Expr*) { found = found || isTimed(x); });
  return found;
}

bool isTimedComparison(const Expr* p) {
  if (!p || p->kind != ExprKind::Binary) return false;
  switch (p->bop) {
    case BinaryOp::Lt: case BinaryOp::Le: case BinaryOp::Gt: case BinaryOp::Ge: case BinaryOp::Eq:
      return true;
    default:
      return false;
  }
}

// The clock of `since(C)`: the resolver may key it by the qualified name or by its one part.
const ClockDecl* clockOf(const Model& model, const Expr& e) {
  if (const auto* c = as<ClockDecl>(model.target(e.name))) return c;
  if (!e.name.empty()) return as<ClockDecl>(model.target(e.name.last()));
  return nullptr;
}

const Decl* sinceEntryState(const Model& model, const Expr& e) {
  if (const Decl* d = model.target(e.name)) return d;
  if (!e.name.empty()) return model.target(e.name.last());
  return nullptr;
}

bool contains(const std::vector<const ClockDecl*>& v, const ClockDecl* c) {
  return std::find(v.begin(), v.end(), c) != v.end();
}

struct MachineCheck {
  const Model& model;
  Reporter& report;
  const ContainerDecl& machine;  // stm or operation

  std::string machineName() const { return machine.name.text; }

  // Is node `n` declared (at any depth) inside the machine? Its container, when it is.
  const ContainerDecl* containerOfNode(const Decl* n) const {
    const ContainerDecl* found = nullptr;
    forEachNodeContainer(machine, [&](const ContainerDecl& c) {
      for (const Decl* m : nodesOf(c))
        if (m == n) found = &c;
    });
    return found;
  }

  // TE4, TE2, TE3, TE5 for one guard-like expression (condition, deadline, probability).
  // `transitionContainer` is the container of the transition it belongs to.
  void checkGuard(const Expr& root, const ContainerDecl* transitionContainer) {
    forEachExpr(root, nullptr, [&](const Expr& e, const Expr* parent) {
      if (!isTimed(e)) return;
      const char* what = e.kind == ExprKind::Since ? "since" : "sinceEntry";
      if (!isTimedComparison(parent)) {
        report.error("TE4", e.range,
                     std::string("Unsupported use of timed expression: ") + what +
                         "(…) must be an immediate operand of <, <=, >, >= or ==" +
                         (parent && parent->kind == ExprKind::Paren ? " (without parentheses)" : ""));
      } else {
        const Expr* other = parent->ops[0].get() == &e ? parent->ops[1].get() : parent->ops[0].get();
        const Type* t = other ? model.typeOf(*other) : nullptr;
        // int is accepted too: real models compare clocks with `const T : int` (rc2rs examples).
        if (t && t->kind != TypeKind::Nat && t->kind != TypeKind::Int && t->kind != TypeKind::Real &&
            t->kind != TypeKind::Error)
          report.error("TE4", other->range,
                       "Timed expression being compared should be of type nat or real, but this "
                       "expression has type " + typeName(t));
      }
      if (e.kind == ExprKind::Since)
        checkSinceClock(e);
      else
        checkSinceEntry(e, transitionContainer);
    });
  }

  void checkSinceClock(const Expr& e) {
    // TE2 applies to state machines only: an operation gets its clocks from its callers.
    if (machine.kind != ItemKind::StateMachine) return;
    const ClockDecl* clock = clockOf(model, e);
    if (!clock) return;
    if (contains(ownClocks(machine), clock) ||
        contains(interfaceClocks(model, machine, {InterfaceMode::Uses}), clock))
      return;
    Diagnostic* d = report.error(
        "TE2", e.range,
        "The clock " + clock->name.text + " in since(" + clock->name.text +
            ") is not declared within state machine " + machineName() +
            " (declare it there or in an interface it uses)");
    note(d, clock->name.range, "clock " + clock->name.text + " is declared here");
  }

  void checkSinceEntry(const Expr& e, const ContainerDecl* transitionContainer) {
    const Decl* state = sinceEntryState(model, e);
    if (!state) return;
    if (isFinal(state)) {
      report.error("TE3", e.range,
                   "The state in sinceEntry(" + e.name.str() + ") cannot be a final state");
      return;
    }
    const ContainerDecl* where = containerOfNode(state);
    if (!where) {
      Diagnostic* d = report.error("TE3", e.range,
                                   "The state " + state->name.text + " in sinceEntry(" +
                                       e.name.str() + ") is not declared within " +
                                       kindName(machine.kind) + " " + machineName());
      note(d, state->name.range, state->name.text + " is declared here");
      return;
    }
    if (transitionContainer && where != transitionContainer)
      report.error("TE5", e.range,
                   "The state " + state->name.text + " in sinceEntry(" + e.name.str() +
                       ") must belong to the same container as the transition that uses it (" +
                       std::string(kindName(transitionContainer->kind)) + " " +
                       transitionContainer->name.text + ")");
  }

  // TS1: a reset clock belongs to the machine or its interfaces.
  void checkReset(const Name& clockName) {
    const auto* clock = as<ClockDecl>(model.target(clockName));
    if (!clock || contains(clocksOf(model, machine), clock)) return;
    Diagnostic* d = report.error("TS1", clockName.range,
                                 "The clock " + clock->name.text + " reset here is not declared in " +
                                     std::string(kindName(machine.kind)) + " " + machineName() +
                                     " or in its interfaces");
    note(d, clock->name.range, "clock " + clock->name.text + " is declared here");
  }

  // TE1 and TS1 inside one statement tree.
  void checkStatement(const Stmt& body) {
    forEachStmt(body, [&](const Stmt& s) {
      if (s.kind == StmtKind::Reset) checkReset(s.clock);
      forEachStmtExpr(s, [&](const Expr& root) {
        forEachExpr(root, nullptr, [&](const Expr& e, const Expr*) {
          if (isTimed(e))
            report.error("TE1", e.range,
                         std::string("Timed expression not allowed in action: ") +
                             (e.kind == ExprKind::Since ? "since" : "sinceEntry") +
                             "(…) may only be used in transition conditions");
        });
      });
    });
  }

  void run() {
    forEachNodeContainer(machine, [&](const ContainerDecl& c) {
      for (const auto& item : c.items) {
        if (const auto* a = as<StateAction>(item.get()); a && a->body) checkStatement(*a->body);
        const auto* t = as<TransitionDecl>(item.get());
        if (!t) continue;
        for (const auto& r : t->resets) checkReset(r);
        if (t->condition) {
          checkGuard(*t->condition, &c);
          if (containsTimed(*t->condition))
            report.warning("TimedCondition", t->condition->range,
                           "A transition condition in " + machineName() +
                               " uses timed expressions. In the untimed semantics, the whole "
                               "condition is ignored");
        }
        if (t->deadline) checkGuard(*t->deadline, &c);
        if (t->probability) checkGuard(*t->probability, &c);
        if (t->trigger && t->trigger->value) checkGuard(*t->trigger->value, &c);
        if (t->action) checkStatement(*t->action);
      }
    });
  }
};

}  // namespace

void checkTimed(const Model& model, Reporter& report) {
  forEachElement(model, [&](const ContainerDecl& e) {
    if (e.kind != ItemKind::StateMachine && e.kind != ItemKind::Operation) return;
    MachineCheck{model, report, e}.run();
  });
}

}  // namespace rc::sema::rules
