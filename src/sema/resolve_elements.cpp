// Name resolution, part 2: top-level elements and the architecture — interface references,
// sref/cref/rref/opref targets, connections, and the members each container sees.
#include <algorithm>

#include "sema/resolve_resolver.h"

namespace rc::sema::detail {

using namespace ast;

namespace {
Want wantOf(RefKind k) {
  switch (k) {
    case RefKind::Sref: return Want::StateMachine;
    case RefKind::Cref: return Want::Controller;
    case RefKind::Rref: return Want::Platform;
    case RefKind::Opref: return Want::Operation;
  }
  return Want::Any;
}
}  // namespace

void Resolver::resolveHeaders() {
  for (const auto& f : model_.files) {
    if (f->isAssertions) continue;
    const FileScope& fs = scopeOf(f.get());
    for (const auto& item : f->items) resolveHeadersIn(*item, fs);
  }
}

void Resolver::resolveHeadersIn(const Item& item, const FileScope& fs) {
  if (const auto* ir = as<InterfaceRef>(&item)) {
    resolveQN(ir->target, fs, Want::Interface, "L0");
    return;
  }
  if (const auto* r = as<ReferenceDecl>(&item)) {
    resolveQN(r->target, fs, wantOf(r->refKind), "L0");
    return;
  }
  if (const auto* c = as<ContainerDecl>(&item))
    for (const auto& i : c->items) resolveHeadersIn(*i, fs);
}

MemberScope Resolver::membersOf(const ContainerDecl& c) const {
  MemberScope ms;
  ms.owner = &c;
  auto addItems = [&](const ContainerDecl& from) {
    for (const auto& i : from.items) {
      if (const auto* vl = as<VarList>(i.get()))
        for (const auto& v : vl->vars) ms.vars.push_back(v.get());
      else if (i->kind == ItemKind::Event)
        ms.events.push_back(static_cast<const Decl*>(i.get()));
      else if (i->kind == ItemKind::Clock)
        ms.clocks.push_back(static_cast<const Decl*>(i.get()));
      else if (i->kind == ItemKind::OpSig)
        ms.ops.push_back(static_cast<const Decl*>(i.get()));
    }
  };
  addItems(c);
  if (const auto* op = as<OperationDecl>(&c))
    for (const auto& p : op->params) ms.vars.push_back(p.get());
  for (const auto& i : c.items) {
    const auto* ir = as<InterfaceRef>(i.get());
    if (!ir) continue;
    const auto* iface = as<InterfaceDecl>(model_.target(ir->target));
    if (iface) addItems(*iface);
  }
  return ms;
}

std::vector<const Decl*> Resolver::eventsOfEndpoint(const Decl* endpoint) const {
  const auto* def = as<ContainerDecl>(derefDecl(model_, endpoint));
  if (!def) return {};
  return membersOf(*def).events;
}

void Resolver::resolveBodies() {
  for (const auto& f : model_.files) {
    if (f->isAssertions) continue;
    const FileScope& fs = scopeOf(f.get());
    for (const auto& item : f->items) resolveElement(*item, fs);
  }
}

void Resolver::resolveElement(const Item& item, const FileScope& fs) {
  Ctx ctx;
  ctx.fs = &fs;
  switch (item.kind) {
    case ItemKind::Record:
      for (const auto& fd : static_cast<const RecordDecl&>(item).fields) {
        resolveType(fd->type.get(), ctx);
        typedDecls_.emplace_back(fd.get(), fd->type.get());
      }
      return;
    case ItemKind::Enumeration:
      for (const auto& l : static_cast<const EnumDecl&>(item).literals)
        for (const auto& t : l->params) resolveType(t.get(), ctx);
      return;
    case ItemKind::Function: {
      const auto& fn = static_cast<const FunctionDecl&>(item);
      functions_.push_back(&fn);
      MemberScope ms;
      for (const auto& p : fn.params) {
        resolveType(p->type.get(), ctx);
        typedDecls_.emplace_back(p.get(), p->type.get());
        ms.vars.push_back(p.get());
      }
      resolveType(fn.result.get(), ctx);
      typedDecls_.emplace_back(&fn, fn.result.get());
      ctx.ms = &ms;
      for (const auto& c : fn.conditions) resolveExpr(c->expr.get(), ctx);
      return;
    }
    case ItemKind::StateMachine:
    case ItemKind::Operation:
      resolveMachine(static_cast<const ContainerDecl&>(item), fs);
      return;
    case ItemKind::Interface:
    case ItemKind::RoboticPlatform:
    case ItemKind::Controller:
    case ItemKind::Module: {
      const auto& c = static_cast<const ContainerDecl&>(item);
      MemberScope ms = membersOf(c);
      resolveContainerDecls(c, fs, ms);
      for (const auto& i : c.items) {
        if (const auto* cn = as<ConnectionDecl>(i.get()))
          resolveConnection(*cn, c, fs);
        else if (as<ContainerDecl>(i.get()))
          resolveElement(*i, fs);
      }
      return;
    }
    default:
      return;
  }
}

void Resolver::resolveContainerDecls(const ContainerDecl& c, const FileScope& fs, const MemberScope& ms) {
  Ctx ctx;
  ctx.fs = &fs;
  ctx.ms = &ms;
  for (const auto& i : c.items) {
    if (const auto* vl = as<VarList>(i.get())) {
      resolveVarList(*vl, ctx);
    } else if (const auto* ev = as<EventDecl>(i.get())) {
      if (ev->type) resolveType(ev->type.get(), ctx);
      typedDecls_.emplace_back(ev, ev->type.get());
    } else if (const auto* op = as<OpSigDecl>(i.get())) {
      for (const auto& p : op->params) {
        resolveType(p->type.get(), ctx);
        typedDecls_.emplace_back(p.get(), p->type.get());
      }
    }
  }
}

void Resolver::resolveConnection(const ConnectionDecl& cn, const ContainerDecl& owner, const FileScope& fs) {
  (void)fs;
  // The nodes a connection may name: in a controller, the controller and its machines; in a
  // module, its platform and controllers (machines too: rule M1 reports those).
  std::vector<const Decl*> nodes;
  if (owner.kind == ItemKind::Controller) nodes.push_back(&owner);
  for (const auto& i : owner.items) {
    const auto* d = as<Decl>(i.get());
    if (!d) continue;
    bool node = false;
    if (owner.kind == ItemKind::Controller)
      node = d->kind == ItemKind::StateMachine ||
             (d->kind == ItemKind::Reference && static_cast<const ReferenceDecl*>(d)->refKind == RefKind::Sref);
    else if (owner.kind == ItemKind::Module)
      node = d->kind == ItemKind::RoboticPlatform || d->kind == ItemKind::Controller ||
             d->kind == ItemKind::StateMachine ||
             (d->kind == ItemKind::Reference && static_cast<const ReferenceDecl*>(d)->refKind != RefKind::Opref);
    if (node) nodes.push_back(d);
  }
  auto endpoint = [&](const Name& node, const Name& event) {
    const Decl* found = nullptr;
    std::vector<std::string> names;
    for (const Decl* d : nodes) {
      names.push_back(d->name.text);
      if (d->name.text == node.text && !found) found = d;
    }
    if (!found) {
      unresolved("L4", node.range, "ConnectionNode", node.text, names,
                 owner.kind == ItemKind::Controller
                     ? "a connection in controller '" + owner.name.text +
                           "' links the controller itself and its state machines (stm or sref)"
                     : "a connection in module '" + owner.name.text +
                           "' links its robotic platform and its controllers (inline or rref/cref)");
      return;
    }
    bind(node, found);
    std::vector<const Decl*> events = eventsOfEndpoint(found);
    std::vector<std::string> evNames;
    for (const Decl* e : events) {
      evNames.push_back(e->name.text);
      if (e->name.text == event.text) {
        bind(event, e);
        return;
      }
    }
    // A reference that did not resolve has already been reported.
    if (found->kind == ItemKind::Reference && !derefDecl(model_, found)) return;
    unresolved("L4", event.range, "Event", event.text, evNames,
               "'" + node.text + "' has no event '" + event.text +
                   "': declare it there or in an interface it uses");
  };
  endpoint(cn.from, cn.fromEvent);
  endpoint(cn.to, cn.toEvent);
}

}  // namespace rc::sema::detail
