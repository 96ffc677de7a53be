// Section D, the rules about operation calls: what a caller must have for the operation it calls
// (STM8 variables, STM9 events, STM10 clocks), and the controller's duty to supply the
// variables required by the operations its machines call (C3).
//
// A call names a signature of a required interface; in a controller, the operation definition
// of that name implements it, so these checks run once per (controller, machine) pair, and once
// more for calls whose callee resolved straight to an operation definition.
#include <set>

#include "sema/rules/rules.h"

namespace rc::sema::rules {

using namespace ast;

namespace {

std::string kindWord(const VarDecl& v) { return v.isConst ? "const" : "var"; }

struct CallCheck {
  const Model& model;
  Reporter& report;
  const ControllerDecl* controller;  // null outside a controller

  // STM8–STM10 for one call of `op` by `caller`.
  void checkCall(const ContainerDecl& caller, const OperationDecl& op, const Stmt& call) {
    std::vector<const VarDecl*> callerVars = variablesOf(
        model, caller, {InterfaceMode::Uses, InterfaceMode::Requires, InterfaceMode::Provides});
    for (const auto* v : interfaceVariables(model, op, {InterfaceMode::Requires})) {
      const VarDecl* match = nullptr;
      const VarDecl* sameName = nullptr;
      for (const auto* w : callerVars) {
        if (w->name.text != v->name.text) continue;
        sameName = w;
        if (typesMatch(model.typeOf(*v), model.typeOf(*w))) match = w;
      }
      if (!match) {
        Diagnostic* d = report.error(
            "STM8", call.range,
            "'" + op.name.text + "' requires variable '" + v->name.text + "' but '" +
                caller.name.text + "' does not provide it" +
                (sameName ? " with a compatible type (it has type " + typeName(model.typeOf(*sameName)) +
                                ", '" + op.name.text + "' needs " + typeName(model.typeOf(*v)) + ")"
                          : ""));
        note(d, v->name.range, "'" + v->name.text + "' is required here");
      } else if (match->isConst != v->isConst) {
        Diagnostic* d = report.error(
            "STM8", call.range,
            "'" + op.name.text + "' requires " + kindWord(*v) + " '" + v->name.text + "' but '" +
                caller.name.text + "' declares it as " + kindWord(*match));
        note(d, match->name.range, "'" + caller.name.text + "' declares it here");
      }
    }
    std::vector<const EventDecl*> callerEvents = eventsOf(model, caller);
    for (const auto* e : eventsOf(model, op)) {
      bool ok = false;
      for (const auto* f : callerEvents)
        if (f->name.text == e->name.text && typesMatch(model.typeOf(*e), model.typeOf(*f))) ok = true;
      if (!ok) {
        Diagnostic* d = report.error("STM9", call.range,
                                     "'" + op.name.text + "' uses event '" + e->name.text + "' but '" +
                                         caller.name.text + "' does not use or define '" +
                                         e->name.text + "' (with the same type)");
        note(d, e->name.range, "'" + op.name.text + "' declares '" + e->name.text + "' here");
      }
    }
    std::vector<const ClockDecl*> callerClocks = clocksOf(model, caller);
    for (const auto* k : interfaceClocks(model, op, {InterfaceMode::Requires})) {
      bool ok = false;
      for (const auto* m : callerClocks) ok = ok || m->name.text == k->name.text;
      if (!ok) {
        Diagnostic* d = report.error("STM10", call.range,
                                     "'" + op.name.text + "' requires clock '" + k->name.text +
                                         "' but '" + caller.name.text + "' does not have it");
        note(d, k->name.range, "'" + k->name.text + "' is required here");
      }
    }
  }

  // Visits the calls of `caller` and, through them, of the operations it calls.
  void walk(const ContainerDecl& caller, const ContainerDecl& machine,
            std::set<const OperationDecl*>& visited) {
    forEachActionStmt(caller, [&](const Stmt& s) {
      if (s.kind != StmtKind::Call) return;
      const OperationDecl* op = calledOperation(model, s.callee, controller);
      if (!op) return;
      checkCall(caller, *op, s);
      if (controller) checkSupplied(machine, caller, *op, s);
      if (visited.insert(op).second) walk(*op, machine, visited);
    });
  }

  // C3 for operations: each variable an operation requires is found in the controller, or is
  // defined (declared, or through a `uses` interface) by the caller or by the machine the call
  // chain starts from. A variable the machine itself requires comes from the controller, which
  // C3 for the machine checks.
  void checkSupplied(const ContainerDecl& machine, const ContainerDecl& caller,
                     const OperationDecl& op, const Stmt& call) {
    std::vector<const VarDecl*> available =
        variablesOf(model, *controller, {InterfaceMode::Requires, InterfaceMode::Uses});
    for (const auto* v : variablesOf(model, caller, {InterfaceMode::Uses})) available.push_back(v);
    for (const auto* v : variablesOf(model, machine, {InterfaceMode::Uses})) available.push_back(v);
    for (const auto& u : interfacesOf(model, op, {InterfaceMode::Requires})) {
      std::vector<std::string> missing;
      for (const auto* v : ownVariables(*u.decl)) {
        bool ok = false;
        for (const auto* w : available)
          ok = ok || (w->name.text == v->name.text && typesMatch(model.typeOf(*v), model.typeOf(*w)));
        if (!ok) missing.push_back(v->name.text);
      }
      if (missing.empty()) continue;
      std::string list;
      for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
      // Point at the controller's definition or reference when there is one.
      SourceRange at = call.range;
      for (const auto& m : operationsOf(model, *controller))
        if (m.def == &op) at = m.item->name.range;
      Diagnostic* d = report.error(
          "C3", at,
          controller->name.text + " does not provide all variables required by operation " +
              op.name.text + " (missing variables: " + list + "): operation " + op.name.text +
              " requires interface " + u.decl->name.text + ", whose variable" +
              (missing.size() > 1 ? "s " : " ") + list + (missing.size() > 1 ? " are" : " is") +
              " provided by nothing in controller " + controller->name.text + " where it is used");
      note(d, call.range, "'" + op.name.text + "' is called here by " + caller.name.text);
      note(d, u.ref->range, "the requirement is here");
    }
  }
};

}  // namespace

void checkCalls(const Model& model, Reporter& report) {
  forEachElement(model, [&](const ContainerDecl& c) {
    if (const auto* ctrl = as<ControllerDecl>(&c)) {
      CallCheck check{model, report, ctrl};
      for (const auto& m : machinesOf(model, *ctrl)) {
        std::set<const OperationDecl*> visited;
        check.walk(*m.def, *m.def, visited);
      }
      return;
    }
    // Outside a controller only calls that name a definition directly can be checked.
    if (c.kind == ItemKind::StateMachine || c.kind == ItemKind::Operation) {
      CallCheck check{model, report, nullptr};
      std::set<const OperationDecl*> visited;
      check.walk(c, c, visited);
    }
  });
}

}  // namespace rc::sema::rules
