// Section B: states, junctions and transitions (S2, STM3, STM4, IJ1, IJ2, J1–J3, T1, T2,
// FS1, PJ1–PJ3, PT1, PT2, TT1).
//
// FS2 and FS3 (a final has no actions, sub-nodes or transitions) cannot be violated: the grammar
// gives `final` no body. FS1 and IJ1 are mostly prevented by linking (L1); they are reported
// here only when a reference did resolve to such a node.
#include <unordered_map>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>

#include "sema/rules/rules.h"

namespace rc::sema::rules {

using namespace ast;

namespace {

// "state machine S", "operation O", "state S" for messages.
std::string describe(const ContainerDecl& c) {
  return std::string(kindName(c.kind)) + " " + c.name.text;
}

const char* actionWord(ActionKind k) {
  switch (k) {
    case ActionKind::Entry: return "entry";
    case ActionKind::During: return "during";
    case ActionKind::Exit: return "exit";
  }
  return "?";
}

// S2: at most one entry, during and exit action per state.
void checkStateActions(const StateDecl& s, Reporter& report) {
  std::map<ActionKind, const StateAction*> first;
  for (const auto& item : s.items) {
    const auto* a = as<StateAction>(item.get());
    if (!a) continue;
    auto [it, inserted] = first.emplace(a->actionKind, a);
    if (inserted) continue;
    std::string word = actionWord(a->actionKind);
    Diagnostic* d = report.error("S2", a->range,
                                 "state " + s.name.text + " has more than one " + word +
                                     " action; a state has at most one " + word + " action");
    note(d, it->second->range, "the first " + word + " action is here");
  }
}

// The nodes of one container by name (first declaration wins).
using NodeMap = std::map<std::string, const Decl*>;
NodeMap nodeMap(const ContainerDecl& c) {
  NodeMap m;
  for (const Decl* n : nodesOf(c)) m.emplace(n->name.text, n);
  return m;
}

const Decl* lookup(const NodeMap& m, const Name& n) {
  auto it = m.find(n.text);
  return it == m.end() ? nullptr : it->second;
}

// STM3 and STM4: the initial node and at least one state or final.
void checkInitials(const ContainerDecl& c, Reporter& report) {
  std::vector<const Decl*> nodes = nodesOf(c);
  bool isStm = c.kind == ItemKind::StateMachine;
  if (nodes.empty() && !isStm) return;  // a simple state, or an operation without a body
  std::vector<const Decl*> initials;
  bool hasStateOrFinal = false;
  for (const Decl* n : nodes) {
    if (isInitial(n)) initials.push_back(n);
    if (isState(n) || isFinal(n)) hasStateOrFinal = true;
  }
  if (initials.size() != 1) {
    std::string what = isStm ? "A state machine"
                       : c.kind == ItemKind::Operation ? "An operation"
                                                       : "A composite state";
    std::string message = what + " should have exactly one initial state, but " + describe(c) +
                          (initials.empty() ? " has none"
                                            : " has " + std::to_string(initials.size()));
    SourceRange where = initials.empty() ? c.name.range : initials[1]->name.range;
    Diagnostic* d = isStm ? report.error("STM3", where, message)
                          : report.warning("STM3", where, message);
    if (initials.size() > 1) note(d, initials[0]->name.range, "the first initial is here");
  }
  if (!nodes.empty() && !hasStateOrFinal)
    report.error("STM4", c.name.range,
                 describe(c) + " should have at least one state or final state");
}

std::optional<double> literalValue(const Expr* e) {
  if (!e) return std::nullopt;
  switch (e->kind) {
    case ExprKind::IntLit:
    case ExprKind::RealLit: {
      char* end = nullptr;
      double v = std::strtod(e->text.c_str(), &end);
      if (end == e->text.c_str()) return std::nullopt;
      return v;
    }
    case ExprKind::Paren:
      return literalValue(e->ops.empty() ? nullptr : e->ops[0].get());
    case ExprKind::Unary:
      if (e->uop == UnaryOp::Neg)
        if (auto v = literalValue(e->ops[0].get())) return -*v;
      return std::nullopt;
    case ExprKind::Binary: {
      auto a = literalValue(e->ops[0].get()), b = literalValue(e->ops[1].get());
      if (!a || !b) return std::nullopt;
      switch (e->bop) {
        case BinaryOp::Plus: return *a + *b;
        case BinaryOp::Minus: return *a - *b;
        case BinaryOp::Mul: return *a * *b;
        case BinaryOp::Div:
          if (*b == 0) return std::nullopt;
          return *a / *b;
        default: return std::nullopt;
      }
    }
    default:
      return std::nullopt;
  }
}

std::string formatNumber(double v) {
  std::string s = std::to_string(v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

void checkTransition(const Model& model, const ContainerDecl& c, const NodeMap& nodes,
                     const TransitionDecl& t, Reporter& report) {
  const Decl* from = lookup(nodes, t.from);
  const Decl* resolvedFrom = model.target(t.from);
  const Decl* resolvedTo = model.target(t.to);

  // T1: both ends in this container (linking normally guarantees it).
  for (const auto& [name, node] : {std::pair{&t.from, resolvedFrom}, std::pair{&t.to, resolvedTo}}) {
    if (!node || lookup(nodes, *name) == node) continue;
    Diagnostic* d = report.error(
        "T1", name->range,
        "the source and target of transition " + t.name.text + " should belong to the same container (" +
            name->text + " is not a node of " + describe(c) + ")");
    note(d, node->name.range, name->text + " is declared here");
  }
  if (isFinal(resolvedFrom))
    report.error("FS1", t.from.range,
                 "transition " + t.name.text + " leaves final state " + t.from.text +
                     "; a final state has no outgoing transitions");
  if (isInitial(resolvedTo))
    report.error("IJ1", t.to.range,
                 "transition " + t.name.text + " targets initial junction " + t.to.text +
                     "; no transition may enter an initial junction");

  if (t.trigger) {
    // J3: triggers only on transitions that leave a state.
    if (from && !isState(from))
      report.error("J3", t.trigger->range,
                   "A transition containing a trigger must start on a state, but transition " +
                       t.name.text + " starts on " + kindName(from->kind) + " " + from->name.text);
    // T2: plain or input triggers only.
    if (t.trigger->kind == CommKind::Output || t.trigger->kind == CommKind::Sync)
      report.error("T2", t.trigger->range,
                   "Only simple or input communications can be used as transition triggers; `" +
                       t.trigger->event.text + (t.trigger->kind == CommKind::Output ? "!" : ".") +
                       "…` is an output");
  }
  // TT1: a deadline constrains the trigger.
  if (t.deadline && !t.trigger)
    report.error("TT1", t.deadline->range,
                 "Transition " + t.name.text + " has a deadline but no trigger");

  // Probabilistic transitions.
  bool fromProbabilistic = isProbabilistic(from);
  if (fromProbabilistic) {
    if (!t.probability)
      report.error("PJ1", t.name.range,
                   "transition " + t.name.text + " leaves probabilistic junction " + from->name.text +
                       " and so must have a probability");
    if (t.condition || t.conditionElse)
      report.error("PJ2", t.condition ? t.condition->range : t.name.range,
                   "transition " + t.name.text + " leaves probabilistic junction " + from->name.text +
                       " and so cannot have a condition");
  }
  if (t.probability) {
    if (from && !fromProbabilistic)
      report.error("PT1", t.probability->range,
                   "transition " + t.name.text +
                       " has a probability, so it must start at a probabilistic junction, but " +
                       from->name.text + " is not one");
    if (auto v = literalValue(t.probability.get())) {
      // RoboTool rejects a literal only; a computed value out of range (`1/2 + 1`, `-0.5`)
      // gets its "might not be between 0 and 1" warning, so ours is a warning too.
      const Expr* lit = t.probability.get();
      while (lit && lit->kind == ExprKind::Paren && !lit->ops.empty()) lit = lit->ops[0].get();
      bool literal = lit && (lit->kind == ExprKind::IntLit || lit->kind == ExprKind::RealLit);
      std::string msg = "the probability of transition " + t.name.text + " is " + formatNumber(*v) +
                        ", but a probability must be between 0 and 1";
      if (*v < 0 || *v > 1) {
        if (literal)
          report.error("PT2", t.probability->range, msg);
        else
          report.warning("PT2", t.probability->range, msg);
      }
    } else {
      report.warning("PT2", t.probability->range,
                     "the probability of transition " + t.name.text +
                         " might not be between 0 and 1");
    }
  }
}

// IJ2, J1, J2 and PJ3: counting the transitions at each node, by name within the container
// (as linking does), so an unresolved transition elsewhere does not matter.
void checkNodeDegrees(const ContainerDecl& c, Reporter& report) {
  // The transitions leaving and entering each node name, gathered once (a machine may have
  // tens of thousands of states: a scan per node would be quadratic).
  std::unordered_map<std::string, std::vector<const TransitionDecl*>> leaving, entering;
  for (const auto* t : transitionsOf(c)) {
    leaving[t->from.text].push_back(t);
    entering[t->to.text].push_back(t);
  }
  static const std::vector<const TransitionDecl*> kNone;
  auto of = [](const auto& map, const std::string& name) -> const std::vector<const TransitionDecl*>& {
    auto it = map.find(name);
    return it == map.end() ? kNone : it->second;
  };
  for (const Decl* n : nodesOf(c)) {
    if (!isInitial(n) && !isJunction(n) && !isProbabilistic(n)) continue;
    const auto& out = of(leaving, n->name.text);
    const auto& in = of(entering, n->name.text);
    if (isInitial(n)) {
      if (out.empty()) {
        report.error("IJ2", n->name.range,
                     "initial junction " + n->name.text +
                         " should have at least one outgoing transition");
      } else if (out.size() > 1) {
        Diagnostic* d = report.error("IJ2", out[1]->name.range,
                                     "initial junction " + n->name.text +
                                         " should not have more than one outgoing transition");
        note(d, out[0]->name.range, "the first transition from " + n->name.text + " is here");
      }
      continue;
    }
    if (!isJunction(n) && !isProbabilistic(n)) continue;
    std::string what = std::string(isJunction(n) ? "junction " : "probabilistic junction ") +
                       n->name.text;
    if (out.empty())
      report.error("J1", n->name.range, what + " should have at least one outgoing transition");
    if (in.empty())
      report.error("J2", n->name.range, what + " should have at least one incoming transition");
    if (isProbabilistic(n) && !out.empty()) {
      double sum = 0;
      bool allLiteral = true;
      for (const auto* t : out) {
        auto v = literalValue(t->probability.get());
        if (!v) {
          allLiteral = false;
          break;
        }
        sum += *v;
      }
      if (!allLiteral)
        report.warning("PJ3", n->name.range,
                       "the probabilities of the transitions leaving " + what +
                           " might not sum to 1");
      else if (std::fabs(sum - 1.0) > 1e-9)
        report.warning("PJ3", n->name.range,
                       "the probabilities of the transitions leaving " + what + " sum to " +
                           formatNumber(sum) + ", not 1");
    }
  }
}

void checkContainer(const Model& model, const ContainerDecl& c, Reporter& report) {
  if (const auto* s = as<StateDecl>(&c)) checkStateActions(*s, report);
  checkInitials(c, report);
  NodeMap nodes = nodeMap(c);
  for (const auto* t : transitionsOf(c)) checkTransition(model, c, nodes, *t, report);
  checkNodeDegrees(c, report);
}

}  // namespace

void checkStates(const Model& model, Reporter& report) {
  forEachElement(model, [&](const ContainerDecl& e) {
    if (e.kind != ItemKind::StateMachine && e.kind != ItemKind::Operation) return;
    forEachNodeContainer(e, [&](const ContainerDecl& c) { checkContainer(model, c, report); });
  });
}

}  // namespace rc::sema::rules
