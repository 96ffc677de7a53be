#include "sema/rules/rules.h"

#include "sema/analyse.h"

namespace rc::sema {

namespace rules {

namespace {
void visitElements(const ast::Item& item, const std::function<void(const ast::ContainerDecl&)>& fn) {
  const auto* c = ast::as<ast::ContainerDecl>(&item);
  if (!c || c->kind == ast::ItemKind::State) return;
  fn(*c);
  for (const auto& child : c->items) visitElements(*child, fn);
}
}  // namespace

void forEachElement(const Model& model, const std::function<void(const ast::ContainerDecl&)>& fn) {
  for (const ast::File* f : userFiles(model))
    for (const auto& item : f->items) visitElements(*item, fn);
}

}  // namespace rules

void checkWellFormedness(const Model& model, DiagnosticEngine& diags) {
  rules::Reporter report(diags);
  rules::checkStates(model, report);
  rules::checkTimed(model, report);
  rules::checkComponents(model, report);
  rules::checkCalls(model, report);
  rules::checkConnections(model, report);
  rules::checkAssertionFiles(model, report);
  rules::checkTypes(model, report);
  rules::checkConstants(model, report);
}

}  // namespace rc::sema
