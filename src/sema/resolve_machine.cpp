// Name resolution, part 3: state-machine and operation bodies — nodes and transitions (L1),
// events (L2), operation calls (L3), clocks (L5), sinceEntry (L6), variables and expression
// names (L7), enumeration literals and record fields (L8), and type expressions.
#include <algorithm>
#include <functional>

#include "sema/resolve_resolver.h"

namespace rc::sema::detail {

using namespace ast;

namespace {

bool isNodeDecl(const Item& i) { return i.kind == ItemKind::State || isa<NodeDecl>(i); }

void allNodes(const ContainerDecl& c, std::vector<const Decl*>& out) {
  for (const auto& i : c.items) {
    if (!isNodeDecl(*i)) continue;
    out.push_back(static_cast<const Decl*>(i.get()));
    if (const auto* s = as<StateDecl>(i.get())) allNodes(*s, out);
  }
}

std::vector<std::string> namesOf(const std::vector<const Decl*>& ds) {
  std::vector<std::string> out;
  for (const Decl* d : ds) out.push_back(d->name.text);
  return out;
}

std::vector<const Decl*> named(const std::vector<const Decl*>& ds, const std::string& name) {
  std::vector<const Decl*> out;
  for (const Decl* d : ds)
    if (d->name.text == name && std::find(out.begin(), out.end(), d) == out.end()) out.push_back(d);
  return out;
}

}  // namespace

void Resolver::resolveMachine(const ContainerDecl& machine, const FileScope& fs) {
  MemberScope ms = membersOf(machine);
  resolveContainerDecls(machine, fs, ms);
  Ctx ctx;
  ctx.fs = &fs;
  ctx.ms = &ms;
  ctx.machine = &machine;
  if (const auto* op = as<OperationDecl>(&machine))
    for (const auto& p : op->params) {
      resolveType(p->type.get(), ctx);
      typedDecls_.emplace_back(p.get(), p->type.get());
    }
  resolveNodeContainer(machine, ctx);
}

void Resolver::resolveNodeContainer(const ContainerDecl& c, Ctx& ctx) {
  const ContainerDecl* outer = ctx.container;
  ctx.container = &c;
  // The container's nodes by name, once for all its transitions.
  NodeIndex nodes;
  for (const auto& i : c.items)
    if (isNodeDecl(*i)) {
      const auto* d = static_cast<const Decl*>(i.get());
      nodes.all.push_back(d);
      auto& same = nodes.byName[d->name.text];
      if (std::find(same.begin(), same.end(), d) == same.end()) same.push_back(d);
    }
  for (const auto& i : c.items) {
    if (const auto* s = as<StateDecl>(i.get()))
      resolveNodeContainer(*s, ctx);
    else if (const auto* t = as<TransitionDecl>(i.get()))
      resolveTransition(*t, c, nodes, ctx);
    else if (const auto* a = as<StateAction>(i.get()))
      resolveStmt(a->body.get(), ctx);
    else if (const auto* cond = as<ConditionItem>(i.get()))
      resolveExpr(cond->expr.get(), ctx);
  }
  ctx.container = outer;
}

void Resolver::resolveTransition(const TransitionDecl& t, const ContainerDecl& c, const NodeIndex& nodes, Ctx& ctx) {
  const std::vector<const Decl*>& local = nodes.all;
  auto node = [&](const Name& n, bool isFrom) {
    if (n.text.empty()) return;
    std::vector<const Decl*> ok;
    for (const Decl* d : nodes.named(n.text))
      if (isFrom ? d->kind != ItemKind::Final : d->kind != ItemKind::Initial) ok.push_back(d);
    if (ok.size() == 1) {
      bind(n, ok[0]);
      return;
    }
    if (ok.size() > 1) {
      ambiguous(n.range, n.text, ok);
      return;
    }
    std::string hint;
    const auto& here = nodes.named(n.text);
    if (!here.empty()) {
      hint = isFrom ? "a transition cannot leave the final state '" + n.text + "'"
                    : "a transition cannot enter the initial junction '" + n.text + "'";
    } else {
      std::vector<const Decl*> everywhere;
      if (ctx.machine) allNodes(*ctx.machine, everywhere);
      if (ctx.machine && ctx.machine->name.text == n.text) everywhere.push_back(ctx.machine);
      if (!named(everywhere, n.text).empty())
        hint = "'" + n.text + "' is not a node of '" + c.name.text +
               "': a transition can only connect nodes of the container it is declared in; move the "
               "transition to the container of both nodes";
    }
    unresolved("L1", n.range, "Node", n.text, namesOf(local), hint);
  };
  node(t.from, true);
  node(t.to, false);
  if (t.trigger) resolveComm(*t.trigger, ctx);
  for (const auto& r : t.resets) resolveClock(r, r.range, ctx);
  resolveExpr(t.probability.get(), ctx);
  resolveExpr(t.deadline.get(), ctx);
  resolveExpr(t.condition.get(), ctx);
  resolveStmt(t.action.get(), ctx);
}

void Resolver::resolveComm(const Communication& comm, Ctx& ctx) {
  const std::vector<const Decl*> none;
  const auto& events = ctx.ms ? ctx.ms->events : none;
  auto found = named(events, comm.event.text);
  if (found.size() == 1) {
    bind(comm.event, found[0]);
  } else if (found.size() > 1) {
    ambiguous(comm.event.range, comm.event.text, found);
  } else if (!comm.event.text.empty()) {
    std::string owner = ctx.machine ? ctx.machine->name.text : std::string("this element");
    unresolved("L2", comm.event.range, "Event", comm.event.text, namesOf(events),
               "declare 'event " + comm.event.text + "' in '" + owner + "' or in an interface that '" + owner +
                   "' uses");
  }
  if (comm.kind == CommKind::Input && !comm.inputVar.empty()) resolveVariableRef(comm.inputVar, ctx, "input");
  resolveExpr(comm.value.get(), ctx);
  if (comm.filter) {
    size_t mark = ctx.binders.size();
    if (comm.filter->hasBinder) ctx.binders.push_back(&comm.filter->binder);
    resolveExpr(comm.filter->expr.get(), ctx);
    ctx.binders.resize(mark);
  }
}

void Resolver::resolveStmt(const Stmt* s, Ctx& ctx) {
  if (!s) return;
  switch (s->kind) {
    case StmtKind::Comm: resolveComm(s->comm, ctx); break;
    case StmtKind::Call: {
      const std::vector<const Decl*> none;
      const auto& ops = ctx.ms ? ctx.ms->ops : none;
      const QualifiedName& qn = s->callee;
      std::vector<const Decl*> found;
      if (qn.parts.size() == 1) {
        found = named(ops, qn.parts[0].text);
      } else if (!qn.empty()) {
        for (const Decl* d : candidatesQN(qn, *ctx.fs, Want::Any))
          if (d->kind == ItemKind::OpSig || d->kind == ItemKind::Operation) found.push_back(d);
      }
      if (found.size() == 1) {
        bind(qn, found[0]);
      } else if (found.size() > 1) {
        // One signature reached through two interfaces is the same operation.
        bind(qn, found[0]);
      } else if (!qn.empty()) {
        std::string owner = ctx.machine ? ctx.machine->name.text : std::string("this element");
        std::string hint = "operations are called through interfaces: make '" + owner +
                           "' require an interface that declares '" + qn.last().text + "(…)'";
        if (!lookupTop(*ctx.fs, qn.last().text, Want::Operation).empty())
          hint = "operation '" + qn.last().text + "' exists, but it is not visible in '" + owner +
                 "': declare its signature in an interface and make '" + owner + "' require that interface";
        unresolved("L3", qn.range, "OperationSig", qn.str(), namesOf(ops), hint);
      }
      for (const auto& a : s->args) resolveExpr(a.get(), ctx);
      break;
    }
    case StmtKind::Assign:
      resolveVariableRef(s->lhs.base, ctx, "assignment");
      for (const auto& sel : s->lhs.selectors)
        for (const auto& i : sel.index) resolveExpr(i.get(), ctx);
      resolveExpr(s->expr.get(), ctx);
      break;
    case StmtKind::Reset: resolveClock(s->clock, s->clock.range, ctx); break;
    default:
      resolveExpr(s->expr.get(), ctx);
      for (const auto& c : s->children) resolveStmt(c.get(), ctx);
      break;
  }
}

void Resolver::resolveVariableRef(const QualifiedName& qn, Ctx& ctx, const char* what) {
  (void)what;
  if (qn.empty()) return;
  if (qn.parts.size() == 1) {
    const std::vector<const Decl*> none;
    const auto& vars = ctx.ms ? ctx.ms->vars : none;
    auto found = named(vars, qn.parts[0].text);
    if (found.size() >= 1) {
      // The same variable can reach a machine twice (declared and required); the first wins.
      bind(qn, found[0]);
      return;
    }
    unresolved("L7", qn.range, "Variable", qn.str(), namesOf(vars),
               "declare 'var " + qn.str() + " : …' in '" +
                   (ctx.machine ? ctx.machine->name.text : std::string("this element")) +
                   "' or in an interface it uses or requires");
    return;
  }
  resolveQN(qn, *ctx.fs, Want::Value, "L7");
}

void Resolver::resolveClock(const Name& n, SourceRange range, Ctx& ctx) {
  const std::vector<const Decl*> none;
  const auto& clocks = ctx.ms ? ctx.ms->clocks : none;
  auto found = named(clocks, n.text);
  if (!found.empty()) {
    bind(n, found[0]);
    return;
  }
  std::string owner = ctx.machine ? ctx.machine->name.text : std::string("this element");
  unresolved("L5", range, "Clock", n.text, namesOf(clocks),
             "declare 'clock " + n.text + "' in '" + owner + "' or in an interface it uses");
}

void Resolver::resolveClockQN(const QualifiedName& qn, Ctx& ctx) {
  if (qn.empty()) return;
  if (qn.parts.size() == 1) {
    const std::vector<const Decl*> none;
    const auto& clocks = ctx.ms ? ctx.ms->clocks : none;
    auto found = named(clocks, qn.parts[0].text);
    if (!found.empty()) {
      bind(qn, found[0]);
      return;
    }
    std::string owner = ctx.machine ? ctx.machine->name.text : std::string("this element");
    unresolved("L5", qn.range, "Clock", qn.str(), namesOf(clocks),
               "declare 'clock " + qn.str() + "' in '" + owner + "' or in an interface it uses");
    return;
  }
  const Decl* d = resolveQN(qn, *ctx.fs, Want::Any, "L5");
  if (d && d->kind != ItemKind::Clock) {
    model_.qnTarget.erase(&qn);
    unresolved("L5", qn.range, "Clock", qn.str(), {}, "'" + qn.str() + "' is a " + kindName(d->kind));
  }
}

void Resolver::resolveSinceEntry(const QualifiedName& qn, Ctx& ctx) {
  if (qn.empty()) return;
  if (!ctx.machine) {
    unresolved("L6", qn.range, "State", qn.str(), {}, "sinceEntry can only name a state of the enclosing state machine");
    return;
  }
  std::vector<const Decl*> nodes;
  allNodes(*ctx.machine, nodes);
  std::vector<const Decl*> found;
  if (qn.parts.size() == 1) {
    // The nearest state of that name: in the current container, then outwards, then anywhere
    // in the machine (rule TE5 reports one that is not in the transition's container).
    for (const Item* c = ctx.container; c && found.empty(); c = c == ctx.machine ? nullptr : model_.parentOf(*c)) {
      const auto* cd = as<ContainerDecl>(c);
      if (!cd) break;
      for (const auto& i : cd->items)
        if ((i->kind == ItemKind::State || i->kind == ItemKind::Final) &&
            static_cast<const Decl*>(i.get())->name.text == qn.parts[0].text)
          found.push_back(static_cast<const Decl*>(i.get()));
    }
    if (found.empty())
      for (const Decl* d : named(nodes, qn.parts[0].text))
        if (d->kind == ItemKind::State || d->kind == ItemKind::Final) found.push_back(d);
  } else {
    // A path of states from the machine (`S1::S2`), or a fully qualified name.
    std::vector<const Decl*> cur{ctx.machine};
    for (const auto& p : qn.parts) {
      std::vector<const Decl*> next;
      for (const Decl* d : cur)
        for (const Decl* m : membersNamed(model_, d, p.text)) next.push_back(m);
      cur = std::move(next);
    }
    if (cur.empty()) cur = candidatesQN(qn, *ctx.fs, Want::Any);
    for (const Decl* d : cur)
      if (d->kind == ItemKind::State || d->kind == ItemKind::Final) found.push_back(d);
  }
  if (found.size() == 1) {
    bind(qn, found[0]);
  } else if (found.size() > 1) {
    ambiguous(qn.range, qn.str(), found);
  } else {
    std::vector<const Decl*> states;
    for (const Decl* d : nodes)
      if (d->kind == ItemKind::State) states.push_back(d);
    unresolved("L6", qn.range, "State", qn.str(), namesOf(states),
               "sinceEntry must name a state of state machine '" + ctx.machine->name.text + "'");
  }
}

std::vector<const Decl*> Resolver::visibleEnumLiterals(const FileScope& fs, const std::string& name) const {
  std::vector<const Decl*> out;
  auto scan = [&](const std::multimap<std::string, const Decl*>& elements) {
    for (const auto& [n, d] : elements) {
      const auto* e = as<EnumDecl>(d);
      if (!e) continue;
      for (const auto& l : e->literals)
        if (l->name.text == name && std::find(out.begin(), out.end(), l.get()) == out.end())
          out.push_back(l.get());
    }
  };
  // Nearest level first, as for other top-level names.
  if (auto it = model_.packages.find(fs.package); it != model_.packages.end()) scan(it->second.elements);
  if (!out.empty()) return out;
  scan(fs.singles);
  for (const Package* p : fs.wildcards) scan(p->elements);
  if (!out.empty()) return out;
  if (auto it = model_.packages.find(""); it != model_.packages.end()) scan(it->second.elements);
  return out;
}

void Resolver::resolveNameRef(const Expr& e, Ctx& ctx) {
  const QualifiedName& qn = e.name;
  if (qn.empty()) return;
  if (qn.parts.size() > 1) {
    resolveQN(qn, *ctx.fs, Want::Value, "L7");
    return;
  }
  const std::string& n = qn.parts[0].text;
  for (auto it = ctx.binders.rbegin(); it != ctx.binders.rend(); ++it)
    if ((*it)->text == n) {
      model_.binderTarget[&qn] = *it;
      return;
    }
  if (ctx.ms) {
    auto found = named(ctx.ms->vars, n);
    if (!found.empty()) {
      bind(qn, found[0]);
      return;
    }
  }
  auto top = lookupTop(*ctx.fs, n, Want::Value);
  preferFirstIdentical(top);
  if (top.size() == 1) {
    bind(qn, top[0]);
    return;
  }
  if (top.size() > 1) {
    ambiguous(qn.range, n, top);
    return;
  }
  auto lits = visibleEnumLiterals(*ctx.fs, n);
  preferFirstIdentical(lits);
  if (lits.size() == 1) {
    bind(qn, lits[0]);
    return;
  }
  if (lits.size() > 1) {
    ambiguous(qn.range, n, lits);
    return;
  }
  std::vector<std::string> names;
  if (ctx.ms) names = namesOf(ctx.ms->vars);
  for (const Name* b : ctx.binders) names.push_back(b->text);
  for (auto& t : topNames(*ctx.fs, Want::Value)) names.push_back(t);
  std::string owner = ctx.ms && ctx.ms->owner ? ctx.ms->owner->name.text : std::string();
  std::string hint;
  for (const auto& [pname, pkg] : model_.packages) {
    auto [lo, hi] = pkg.elements.equal_range(n);
    for (auto i = lo; i != hi && hint.empty(); ++i)
      if (wants(Want::Value, *i->second))
        hint = cat("'", n, "' is declared in package '", pname, "': add 'import ", pname, "::*' or write '", pname,
                   "::", n, "'");
  }
  if (!hint.empty()) {
  } else if (!lookupTop(*ctx.fs, n, Want::Any).empty())
    hint = "'" + n + "' is not a variable, constant, parameter, function or enumeration literal";
  else if (!owner.empty())
    hint = "declare it in '" + owner + "', or in an interface '" + owner + "' uses or requires";
  unresolved("L7", qn.range, "Variable", n, names, hint);
}

void Resolver::resolveEnumLit(const Expr& e, Ctx& ctx) {
  const QualifiedName& qn = e.name;
  if (qn.parts.size() != 2) {
    resolveQN(qn, *ctx.fs, Want::Value, "L8");
    return;
  }
  auto enums = lookupTop(*ctx.fs, qn.parts[0].text, Want::Enum);
  preferFirstIdentical(enums);
  if (enums.size() > 1) {
    ambiguous(qn.parts[0].range, qn.parts[0].text, enums);
    return;
  }
  if (enums.size() == 1) {
    const auto* en = static_cast<const EnumDecl*>(enums[0]);
    std::vector<std::string> names;
    for (const auto& l : en->literals) {
      names.push_back(l->name.text);
      if (l->name.text == qn.parts[1].text) {
        bind(qn, l.get());
        return;
      }
    }
    unresolved("L8", qn.parts[1].range, "Literal", qn.parts[1].text, names,
               "enumeration '" + en->name.text + "' has no literal '" + qn.parts[1].text + "'");
    return;
  }
  // `pkg::f` or `Stm::c` written in expression position.
  auto other = candidatesQN(qn, *ctx.fs, Want::Value);
  if (other.size() == 1) {
    bind(qn, other[0]);
    return;
  }
  unresolved("L8", qn.parts[0].range, "Enumeration", qn.parts[0].text, topNames(*ctx.fs, Want::Enum));
}

void Resolver::pushBinders(const std::vector<Binder>& bs, Ctx& ctx) {
  for (const auto& b : bs) {
    resolveType(b.type.get(), ctx);
    if (b.type) typedBinders_.emplace_back(&b.name, b.type.get());
    ctx.binders.push_back(&b.name);
  }
}

void Resolver::resolveExpr(const Expr* e, Ctx& ctx) {
  if (!e) return;
  size_t mark = ctx.binders.size();
  switch (e->kind) {
    case ExprKind::NameRef: resolveNameRef(*e, ctx); return;
    case ExprKind::EnumLit: resolveEnumLit(*e, ctx); return;
    case ExprKind::Since: resolveClockQN(e->name, ctx); return;
    case ExprKind::SinceEntry: resolveSinceEntry(e->name, ctx); return;
    case ExprKind::RecordLit: {
      const Decl* r = resolveQN(e->name, *ctx.fs, Want::Record, "L8");
      const auto* rec = as<RecordDecl>(r);
      for (size_t i = 0; i < e->fields.size(); ++i) {
        if (rec) {
          std::vector<std::string> names;
          const Decl* found = nullptr;
          for (const auto& f : rec->fields) {
            names.push_back(f->name.text);
            if (f->name.text == e->fields[i].text) found = f.get();
          }
          if (found)
            bind(e->fields[i], found);
          else
            unresolved("L8", e->fields[i].range, "Field", e->fields[i].text, names,
                       "record '" + rec->name.text + "' has no field '" + e->fields[i].text + "'");
        }
        if (i < e->ops.size()) resolveExpr(e->ops[i].get(), ctx);
      }
      return;
    }
    case ExprKind::Quantifier:
    case ExprKind::Lambda:
    case ExprKind::Definite:
    case ExprKind::Comprehension:
      pushBinders(e->binders, ctx);
      for (const auto& o : e->ops) resolveExpr(o.get(), ctx);
      ctx.binders.resize(mark);
      return;
    case ExprKind::Let:
      for (const auto& l : e->lets) {
        resolveExpr(l.value.get(), ctx);
        ctx.binders.push_back(&l.name);
      }
      for (const auto& o : e->ops) resolveExpr(o.get(), ctx);
      ctx.binders.resize(mark);
      return;
    case ExprKind::Cast:
    case ExprKind::TypeTest:
      resolveType(e->type.get(), ctx);
      for (const auto& o : e->ops) resolveExpr(o.get(), ctx);
      return;
    default:
      for (const auto& o : e->ops) resolveExpr(o.get(), ctx);
      return;
  }
}

void Resolver::resolveType(const TypeExpr* t, Ctx& ctx) {
  if (!t) return;
  typeExprs_.push_back(t);
  if (t->kind == TypeExprKind::Named) resolveQN(t->name, *ctx.fs, Want::Type, "L0");
  for (const auto& a : t->args) resolveType(a.get(), ctx);
  for (const auto& d : t->dims) resolveExpr(d.get(), ctx);
}

void Resolver::resolveVarList(const VarList& vl, Ctx& ctx) {
  for (const auto& v : vl.vars) {
    resolveType(v->type.get(), ctx);
    typedDecls_.emplace_back(v.get(), v->type.get());
    resolveExpr(v->init.get(), ctx);
  }
}

}  // namespace rc::sema::detail
