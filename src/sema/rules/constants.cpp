// Constants: a constant's value must not depend on itself (ConstCycle), directly (`const c :
// int = c + 1`) or through other constants (`d = e`, `e = d`). Such a definition has no value:
// RoboTool's CSP would loop in FDR; without this rule the checker and the code generator
// silently read the unfinished constant as its type's default (c = 0 + 1), a wrong model.
#include <map>
#include <set>

#include "sema/rules/rules.h"

namespace rc::sema::rules {

using namespace ast;

namespace {

// The constants with an initial value that `init` names, each with the reference's place.
std::vector<std::pair<const VarDecl*, SourceRange>> constantsNamed(const Model& model, const Expr& init) {
  std::vector<std::pair<const VarDecl*, SourceRange>> out;
  forEachExpr(init, nullptr, [&](const Expr& e, const Expr*) {
    if (e.kind != ExprKind::NameRef) return;
    const auto* v = as<VarDecl>(model.target(e.name));
    if (v && v->isConst && v->init) out.push_back({v, e.range});
  });
  return out;
}

// Follows the references from `c`'s value depth first; on coming back to `c`, `path` holds the
// cycle (each step: the constant whose value names the next, and where).
bool leadsBack(const Model& model, const VarDecl& c, const VarDecl& at, std::set<const VarDecl*>& visited,
               std::vector<std::pair<const VarDecl*, SourceRange>>& path) {
  for (const auto& [next, where] : constantsNamed(model, *at.init)) {
    path.push_back({&at, where});
    if (next == &c) return true;
    if (visited.insert(next).second && leadsBack(model, c, *next, visited, path)) return true;
    path.pop_back();
  }
  return false;
}

void collectConstants(const Item& item, std::vector<const VarDecl*>& out) {
  if (const auto* vl = as<VarList>(&item)) {
    for (const auto& v : vl->vars)
      if (v->isConst && v->init) out.push_back(v.get());
    return;
  }
  if (const auto* c = as<ContainerDecl>(&item))
    for (const auto& child : c->items) collectConstants(*child, out);
}

}  // namespace

void checkConstants(const Model& model, Reporter& report) {
  std::vector<const VarDecl*> constants;
  for (const File* f : userFiles(model))
    for (const auto& item : f->items) collectConstants(*item, constants);
  std::set<const VarDecl*> reported;
  for (const VarDecl* c : constants) {
    if (reported.count(c)) continue;
    std::set<const VarDecl*> visited{c};
    std::vector<std::pair<const VarDecl*, SourceRange>> path;
    if (!leadsBack(model, *c, *c, visited, path)) continue;
    std::string chain = c->name.text;
    for (size_t i = 1; i < path.size(); ++i) chain += " -> " + path[i].first->name.text;
    chain += " -> " + c->name.text;
    for (const auto& step : path) reported.insert(step.first);
    Diagnostic* d = report.error("ConstCycle", c->name.range,
                                 "constant " + c->name.text + " is defined in terms of itself (" + chain +
                                     "): it has no value");
    note(d, path.front().second, "the reference that leads back to " + c->name.text);
  }
}

}  // namespace rc::sema::rules
