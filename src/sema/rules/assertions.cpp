// Section I, the assertion-file checks that are not name resolution: the type of a value given
// with `with constant … set to e` (AssertConstType) and the warning about required constants
// an assertion leaves unset (AssertConstUnset).
#include <set>

#include "sema/rules/rules.h"

namespace rc::sema::rules {

using namespace ast;

namespace {

void checkWithValues(const Model& model, const AssertionDecl& a, Reporter& report) {
  for (const auto& w : a.with) {
    const Decl* target = model.target(w.name);
    if (!target || !w.value) continue;
    const Type* expected = model.typeOf(*target);
    const Type* actual = model.typeOf(*w.value);
    if (!expected || !actual || compatible(expected, actual)) continue;
    Diagnostic* d = report.error(
        "AssertConstType", w.value->range,
        std::string(w.isParameter ? "parameter " : "constant ") + w.name.text + " of " + w.owner.str() +
            " has type " + typeName(expected) + ", but the value given has type " + typeName(actual));
    note(d, target->name.range, w.name.text + " is declared here");
  }
}

// The constants a machine or controller requires (through `requires` interfaces) that the
// assertion does not set.
void checkUnsetConstants(const Model& model, const AssertionDecl& a, const QualifiedName& element,
                         Reporter& report) {
  const Decl* d = model.target(element);
  d = d ? deref(model, d) : nullptr;
  if (!d || (d->kind != ItemKind::StateMachine && d->kind != ItemKind::Controller)) return;
  std::set<std::string> set;
  for (const auto& w : a.with)
    if (!w.isParameter) set.insert(w.name.text);
  std::string missing;
  std::set<std::string> listed;
  for (const auto* v : interfaceVariables(model, *static_cast<const ContainerDecl*>(d),
                                          {InterfaceMode::Requires}))
    if (v->isConst && !set.count(v->name.text) && listed.insert(v->name.text).second)
      missing += (missing.empty() ? "" : ", ") + v->name.text;
  if (!missing.empty())
    report.warning("AssertConstUnset", element.range,
                   "The element " + element.str() +
                       " requires constants that are not specified in the assertion (" + missing +
                       "); add them with `with constant … of " + element.str() + " set to …`");
}

}  // namespace

void checkAssertionFiles(const Model& model, Reporter& report) {
  for (const File* f : userFiles(model)) {
    if (!f->isAssertions) continue;
    for (const auto& item : f->items) {
      const auto* a = as<AssertionDecl>(item.get());
      if (!a) continue;
      checkWithValues(model, *a, report);
      if (!a->lhs.empty()) checkUnsetConstants(model, *a, a->lhs, report);
      if (!a->rhs.empty() && a->assertionKind != AssertionKind::Reachable)
        checkUnsetConstants(model, *a, a->rhs, report);
    }
  }
}

}  // namespace rc::sema::rules
