#include "sema/rules/query.h"

#include <algorithm>

namespace rc::sema::rules {

using namespace ast;

Diagnostic* Reporter::add(Severity s, const std::string& code, SourceRange range,
                          const std::string& message) {
  auto key = std::make_tuple(code, range.file, range.begin, range.end, message);
  if (!seen_.insert(key).second) return nullptr;
  return s == Severity::Error ? &diags_.error(code, range, message)
                              : &diags_.warning(code, range, message);
}
Diagnostic* Reporter::error(const std::string& code, SourceRange range, const std::string& message) {
  return add(Severity::Error, code, range, message);
}
Diagnostic* Reporter::warning(const std::string& code, SourceRange range,
                              const std::string& message) {
  return add(Severity::Warning, code, range, message);
}

void note(Diagnostic* d, SourceRange range, const std::string& message) {
  if (d) d->notes.push_back({range, message});
}

std::vector<const File*> userFiles(const Model& model) {
  std::vector<const File*> out;
  for (const auto& f : model.files) {
    const File* p = f.get();
    if (std::find(model.builtinFiles.begin(), model.builtinFiles.end(), p) ==
        model.builtinFiles.end())
      out.push_back(p);
  }
  return out;
}

const Decl* deref(const Model& model, const Decl* d) {
  if (const auto* r = as<ReferenceDecl>(d)) return model.target(r->target);
  return d;
}

std::vector<UsedInterface> interfacesOf(const Model& model, const ContainerDecl& c,
                                        std::initializer_list<InterfaceMode> modes) {
  std::vector<UsedInterface> out;
  for (const auto& item : c.items) {
    const auto* ref = as<InterfaceRef>(item.get());
    if (!ref || std::find(modes.begin(), modes.end(), ref->mode) == modes.end()) continue;
    if (const auto* i = as<InterfaceDecl>(model.target(ref->target))) out.push_back({ref, i});
  }
  return out;
}

std::vector<UsedInterface> allInterfacesOf(const Model& model, const ContainerDecl& c) {
  return interfacesOf(model, c,
                      {InterfaceMode::Uses, InterfaceMode::Provides, InterfaceMode::Requires});
}

std::vector<const VarDecl*> ownVariables(const ContainerDecl& c) {
  std::vector<const VarDecl*> out;
  for (const auto& item : c.items) {
    if (const auto* list = as<VarList>(item.get()))
      for (const auto& v : list->vars) out.push_back(v.get());
    else if (const auto* v = as<VarDecl>(item.get()))
      out.push_back(v);
  }
  return out;
}

template <class T>
static std::vector<const T*> ownOfKind(const ContainerDecl& c) {
  std::vector<const T*> out;
  for (const auto& item : c.items)
    if (const auto* d = as<T>(item.get())) out.push_back(d);
  return out;
}

std::vector<const EventDecl*> ownEvents(const ContainerDecl& c) { return ownOfKind<EventDecl>(c); }
std::vector<const ClockDecl*> ownClocks(const ContainerDecl& c) { return ownOfKind<ClockDecl>(c); }
std::vector<const OpSigDecl*> ownOpSigs(const ContainerDecl& c) { return ownOfKind<OpSigDecl>(c); }

std::vector<const VarDecl*> interfaceVariables(const Model& model, const ContainerDecl& c,
                                               std::initializer_list<InterfaceMode> modes) {
  std::vector<const VarDecl*> out;
  for (const auto& u : interfacesOf(model, c, modes))
    for (const auto* v : ownVariables(*u.decl)) out.push_back(v);
  return out;
}

std::vector<const OpSigDecl*> interfaceOpSigs(const Model& model, const ContainerDecl& c,
                                              std::initializer_list<InterfaceMode> modes) {
  std::vector<const OpSigDecl*> out;
  for (const auto& u : interfacesOf(model, c, modes))
    for (const auto* o : ownOpSigs(*u.decl)) out.push_back(o);
  return out;
}

std::vector<const ClockDecl*> interfaceClocks(const Model& model, const ContainerDecl& c,
                                              std::initializer_list<InterfaceMode> modes) {
  std::vector<const ClockDecl*> out;
  for (const auto& u : interfacesOf(model, c, modes))
    for (const auto* k : ownClocks(*u.decl)) out.push_back(k);
  return out;
}

std::vector<const VarDecl*> variablesOf(const Model& model, const ContainerDecl& c,
                                        std::initializer_list<InterfaceMode> modes) {
  std::vector<const VarDecl*> out = ownVariables(c);
  for (const auto* v : interfaceVariables(model, c, modes)) out.push_back(v);
  return out;
}

std::vector<const EventDecl*> eventsOf(const Model& model, const ContainerDecl& c) {
  std::vector<const EventDecl*> out = ownEvents(c);
  for (const auto& u : allInterfacesOf(model, c))
    for (const auto* e : ownEvents(*u.decl)) out.push_back(e);
  return out;
}

std::vector<const ClockDecl*> clocksOf(const Model& model, const ContainerDecl& c) {
  std::vector<const ClockDecl*> out = ownClocks(c);
  for (const auto& u : allInterfacesOf(model, c))
    for (const auto* k : ownClocks(*u.decl)) out.push_back(k);
  return out;
}

bool hasEvents(const InterfaceDecl& i) { return !ownEvents(i).empty(); }
bool hasOpSigs(const InterfaceDecl& i) { return !ownOpSigs(i).empty(); }
bool hasClocks(const InterfaceDecl& i) { return !ownClocks(i).empty(); }

std::vector<Member> machinesOf(const Model& model, const ControllerDecl& c) {
  std::vector<Member> out;
  for (const auto& item : c.items) {
    if (const auto* s = as<StateMachineDecl>(item.get())) {
      out.push_back({s, s});
    } else if (const auto* r = as<ReferenceDecl>(item.get()); r && r->refKind == RefKind::Sref) {
      if (const auto* s = as<StateMachineDecl>(model.target(r->target))) out.push_back({r, s});
    }
  }
  return out;
}

std::vector<Member> operationsOf(const Model& model, const ControllerDecl& c) {
  std::vector<Member> out;
  for (const auto& item : c.items) {
    if (const auto* o = as<OperationDecl>(item.get())) {
      out.push_back({o, o});
    } else if (const auto* r = as<ReferenceDecl>(item.get()); r && r->refKind == RefKind::Opref) {
      if (const auto* o = as<OperationDecl>(model.target(r->target))) out.push_back({r, o});
    }
  }
  return out;
}

bool memberHasName(const Member& m, const std::string& name) {
  return m.def->name.text == name || m.item->name.text == name;
}

const OperationDecl* calledOperation(const Model& model, const QualifiedName& callee,
                                     const ControllerDecl* controller) {
  const Decl* t = model.target(callee);
  if (!t) return nullptr;
  if (const auto* o = as<OperationDecl>(deref(model, t))) return o;
  if (!controller || !as<OpSigDecl>(t)) return nullptr;
  // A required signature: the controller's definition of that name implements it. Prefer the
  // definition's own name; an opref's instance name is a fallback.
  auto ops = operationsOf(model, *controller);
  for (const auto& m : ops)
    if (m.def->name.text == t->name.text) return static_cast<const OperationDecl*>(m.def);
  for (const auto& m : ops)
    if (m.item->name.text == t->name.text) return static_cast<const OperationDecl*>(m.def);
  return nullptr;
}

bool isNode(const Item& i) { return isa<StateDecl>(i) || isa<NodeDecl>(i); }
bool isInitial(const Item* i) { return i && i->kind == ItemKind::Initial; }
bool isFinal(const Item* i) { return i && i->kind == ItemKind::Final; }
bool isJunction(const Item* i) { return i && i->kind == ItemKind::Junction; }
bool isProbabilistic(const Item* i) { return i && i->kind == ItemKind::Probabilistic; }
bool isState(const Item* i) { return i && i->kind == ItemKind::State; }

std::vector<const Decl*> nodesOf(const ContainerDecl& c) {
  std::vector<const Decl*> out;
  for (const auto& item : c.items)
    if (isNode(*item)) out.push_back(static_cast<const Decl*>(item.get()));
  return out;
}

std::vector<const TransitionDecl*> transitionsOf(const ContainerDecl& c) {
  return ownOfKind<TransitionDecl>(c);
}

void forEachNodeContainer(const ContainerDecl& c,
                          const std::function<void(const ContainerDecl&)>& fn) {
  fn(c);
  for (const auto& item : c.items)
    if (const auto* s = as<StateDecl>(item.get())) forEachNodeContainer(*s, fn);
}

void forEachStmt(const Stmt& s, const std::function<void(const Stmt&)>& fn) {
  fn(s);
  for (const auto& child : s.children)
    if (child) forEachStmt(*child, fn);
}

void forEachActionStmt(const ContainerDecl& machine, const std::function<void(const Stmt&)>& fn) {
  forEachNodeContainer(machine, [&](const ContainerDecl& c) {
    for (const auto& item : c.items) {
      if (const auto* a = as<StateAction>(item.get()); a && a->body) forEachStmt(*a->body, fn);
      if (const auto* t = as<TransitionDecl>(item.get()); t && t->action) forEachStmt(*t->action, fn);
    }
  });
}

void forEachExpr(const Expr& e, const Expr* parent,
                 const std::function<void(const Expr&, const Expr*)>& fn) {
  fn(e, parent);
  for (const auto& op : e.ops)
    if (op) forEachExpr(*op, &e, fn);
  for (const auto& l : e.lets)
    if (l.value) forEachExpr(*l.value, &e, fn);
}

void forEachStmtExpr(const Stmt& s, const std::function<void(const Expr&)>& fn) {
  if (s.expr) fn(*s.expr);
  if (s.comm.value) fn(*s.comm.value);
  if (s.comm.filter && s.comm.filter->expr) fn(*s.comm.filter->expr);
  for (const auto& a : s.args)
    if (a) fn(*a);
  for (const auto& sel : s.lhs.selectors)
    for (const auto& i : sel.index)
      if (i) fn(*i);
}

namespace {

// Does `machine` itself (not its calls) communicate on `event` in direction `dir`?
SourceRange directCommunication(const ContainerDecl& machine, const std::string& event,
                                Direction dir) {
  SourceRange found;
  forEachActionStmt(machine, [&](const Stmt& s) {
    if (found.valid() || s.kind != StmtKind::Comm || s.comm.event.text != event) return;
    bool input = s.comm.kind == CommKind::Input;
    if (input == (dir == Direction::Input)) found = s.comm.range;
  });
  if (found.valid() || dir != Direction::Input) return found;
  // Triggers are inputs (outputs as triggers are rejected by T2).
  forEachNodeContainer(machine, [&](const ContainerDecl& c) {
    for (const auto* t : transitionsOf(c))
      if (!found.valid() && t->trigger && t->trigger->event.text == event &&
          (t->trigger->kind == CommKind::Plain || t->trigger->kind == CommKind::Input))
        found = t->trigger->range;
  });
  return found;
}

void searchCalls(const Model& model, const ContainerDecl& machine, const ControllerDecl* controller,
                 const std::string& event, Direction dir, std::set<const OperationDecl*>& visited,
                 CommUse& out) {
  forEachActionStmt(machine, [&](const Stmt& s) {
    if (out.found || s.kind != StmtKind::Call) return;
    const OperationDecl* op = calledOperation(model, s.callee, controller);
    if (!op || !visited.insert(op).second) return;
    SourceRange r = directCommunication(*op, event, dir);
    if (r.valid()) {
      out = {true, op, r};
      return;
    }
    CommUse inner;
    searchCalls(model, *op, controller, event, dir, visited, inner);
    if (inner.found) out = {true, op, inner.where};
  });
}

}  // namespace

CommUse findCommunication(const Model& model, const ContainerDecl& machine,
                          const ControllerDecl* controller, const std::string& event,
                          Direction dir) {
  CommUse out;
  SourceRange r = directCommunication(machine, event, dir);
  if (r.valid()) return {true, nullptr, r};
  std::set<const OperationDecl*> visited;
  searchCalls(model, machine, controller, event, dir, visited, out);
  return out;
}

std::string nameOf(const Decl* d) { return d ? d->name.text : std::string("?"); }

std::string typeName(const Type* t) { return t ? typeToString(t) : std::string("?"); }

bool typesMatch(const Type* required, const Type* offered) {
  if (!required || !offered) return true;
  return compatible(required, offered) || compatible(offered, required);
}

}  // namespace rc::sema::rules
