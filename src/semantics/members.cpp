#include "semantics/members.h"

#include <algorithm>

namespace rc::semantics {

using namespace ast;

const Decl* dereference(const sema::Model& model, const Decl* decl) {
  for (int guard = 0; decl && decl->kind == ItemKind::Reference && guard < 16; ++guard)
    decl = model.target(static_cast<const ReferenceDecl*>(decl)->target);
  return decl;
}

namespace {

template <class T>
void addUnique(std::vector<const T*>& v, const T* x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

void addItems(const sema::Model& model, const ContainerDecl& c, InterfaceMode mode, bool direct,
              Members& m) {
  for (const auto& item : c.items) {
    if (const auto* vl = as<VarList>(item.get())) {
      if (vl->isConst) continue;
      for (const auto& v : vl->vars) {
        if (!direct && mode == InterfaceMode::Requires) addUnique(m.requiredVars, v.get());
        else addUnique(m.localVars, v.get());
      }
    } else if (const auto* e = as<EventDecl>(item.get())) {
      addUnique(m.events, e);
    } else if (const auto* k = as<ClockDecl>(item.get())) {
      addUnique(m.clocks, k);
      if (!direct && mode == InterfaceMode::Requires) addUnique(m.requiredClocks, k);
    } else if (const auto* o = as<OpSigDecl>(item.get())) {
      if (!direct && mode == InterfaceMode::Requires) addUnique<Decl>(m.requiredOps, o);
    } else if (const auto* op = as<OperationDecl>(item.get())) {
      if (direct) addUnique<Decl>(m.definedOps, op);
    } else if (const auto* r = as<ReferenceDecl>(item.get())) {
      if (direct && r->refKind == RefKind::Opref)
        if (const Decl* t = dereference(model, r)) addUnique(m.definedOps, t);
    } else if (const auto* ir = as<InterfaceRef>(item.get())) {
      if (!direct) continue;
      const auto* target = as<ContainerDecl>(dereference(model, model.target(ir->target)));
      if (target && target->kind == ItemKind::Interface) addItems(model, *target, ir->mode, false, m);
    }
  }
}

}  // namespace

Members membersOf(const sema::Model& model, const ContainerDecl& element) {
  Members m;
  addItems(model, element, InterfaceMode::Uses, true, m);
  // A variable both declared and required is the declared one.
  std::erase_if(m.requiredVars, [&](const VarDecl* v) {
    return std::find(m.localVars.begin(), m.localVars.end(), v) != m.localVars.end();
  });
  return m;
}

}  // namespace rc::semantics
