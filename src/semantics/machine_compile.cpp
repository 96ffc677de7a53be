// Compilation of a machine body: nodes in a tree of indices, transitions, and actions as
// instruction lists (a statement becomes straight-line code with jumps, so a running action
// is one program counter in the state vector).
#include "semantics/machine_compile.h"

#include <algorithm>

#include "semantics/members.h"

namespace rc::semantics {

using namespace ast;

namespace {

class NoVariables final : public Environment {
 public:
  bool lookup(const Decl*, Value&) override { return false; }
  std::int64_t since(const Decl*) override { return 0; }
  std::int64_t sinceEntry(const Decl*) override { return 0; }
};

bool isComparison(BinaryOp op) {
  return op == BinaryOp::Lt || op == BinaryOp::Le || op == BinaryOp::Gt || op == BinaryOp::Ge ||
         op == BinaryOp::Eq || op == BinaryOp::Neq;
}

const Expr* unparen(const Expr* e) {
  while (e && e->kind == ExprKind::Paren && !e->ops.empty()) e = e->ops[0].get();
  return e;
}

// Does `e` name the declaration `d` anywhere (let bodies included)?
bool mentions(const Expr& e, const Decl* d, const sema::Model& model) {
  if (e.kind == ExprKind::NameRef && model.target(e.name) == d) return true;
  for (const auto& op : e.ops)
    if (op && mentions(*op, d, model)) return true;
  for (const auto& lb : e.lets)
    if (lb.value && mentions(*lb.value, d, model)) return true;
  return false;
}

bool isClockRead(const Expr* e) {
  e = unparen(e);
  return e && (e->kind == ExprKind::Since || e->kind == ExprKind::SinceEntry);
}

class Compiler {
 public:
  Compiler(const ContainerDecl& element, std::string name, CompileContext& ctx)
      : element_(element), ctx_(ctx), eval_(ctx.instantiation) {
    def_ = std::make_unique<MachineDef>();
    def_->decl = &element;
    def_->isOperation = element.kind == ItemKind::Operation;
    def_->name = std::move(name);
  }

  std::unique_ptr<MachineDef> run() {
    collectMembers();
    collectNodes(element_, kNone, 0, "");
    if (def_->topInitial == kNone && ok_) {
      error(element_.name.range, "'" + element_.name.text + "' has no initial junction");
    }
    collectTransitionsAndActions(element_);
    // RoboTool declares a call channel for every required operation nobody defines, called or
    // not; csp blocks may name it (DuringAndDeadline renames `…::op1Call`).
    for (const ast::Decl* sig : requiredOps_) {
      if (def_->callIndex.count(sig) || ctx_.definedOperation(sig) != kNone) continue;
      CallEvent ce;
      ce.name = sig->name.text + "Call";
      ce.signature = sig;
      if (const auto* os = as<OpSigDecl>(sig))
        for (const auto& p : os->params) ce.params.push_back(ctx_.model.typeOf(*p));
      def_->uncalledRequired.push_back(std::move(ce));
    }
    for (const auto& n : def_->nodes) def_->maxDepth = std::max(def_->maxDepth, n.depth + 1);
    if (!clockCapSet_) def_->clockCap = 1;  // clocks never read: their value does not matter
    if (!ok_) return nullptr;
    return std::move(def_);
  }

 private:
  void error(SourceRange r, std::string msg) {
    ctx_.diags.error("SEM1", r, std::move(msg));
    ok_ = false;
  }

  void collectMembers() {
    Members m = membersOf(ctx_.model, element_);
    for (const auto* v : m.localVars) {
      def_->variableIndex[v] = static_cast<int>(def_->variables.size());
      def_->variables.push_back(v);
      def_->variableTypes.push_back(ctx_.model.typeOf(*v));
    }
    def_->sharedVariables = m.requiredVars;
    requiredOps_ = m.requiredOps;
    for (const auto* e : m.events) {
      MachineEvent me;
      me.decl = e;
      me.name = e->name.text;
      const sema::Type* t = ctx_.model.typeOf(*e);
      me.type = (t && t->kind != sema::TypeKind::Unit) ? t : nullptr;
      def_->eventIndex[e] = static_cast<int>(def_->events.size());
      def_->events.push_back(me);
    }
    for (const auto* c : m.clocks) {
      def_->clockIndex[c] = static_cast<int>(def_->clocks.size());
      def_->clocks.push_back(c);
      def_->clockRequired.push_back(std::find(m.requiredClocks.begin(), m.requiredClocks.end(), c) !=
                                    m.requiredClocks.end());
    }
    if (const auto* op = as<OperationDecl>(&element_))
      for (const auto& p : op->params) {
        def_->paramIndex[p.get()] = static_cast<int>(def_->params.size());
        def_->params.push_back(p.get());
        def_->paramTypes.push_back(ctx_.model.typeOf(*p));
      }
  }

  void collectNodes(const ContainerDecl& c, int parent, int depth, const std::string& prefix) {
    std::vector<int> here;
    int initial = kNone;
    for (const auto& item : c.items) {
      Node n;
      n.decl = as<Decl>(item.get());
      switch (item->kind) {
        case ItemKind::Initial: n.kind = NodeKind::Initial; break;
        case ItemKind::Junction: n.kind = NodeKind::Junction; break;
        case ItemKind::Final: n.kind = NodeKind::Final; break;
        case ItemKind::State: n.kind = NodeKind::State; break;
        case ItemKind::Probabilistic:
          // RoboTool's CSP reads a probabilistic choice as internal choice: a junction whose
          // outgoing transitions are all offered as τ. Probabilities are not analysed.
          n.kind = NodeKind::Junction;
          ctx_.diags.warning("SEMPROB", item->range,
                             "probabilistic junction '" + as<Decl>(item.get())->name.text +
                                 "': the checker reads its choice as non-deterministic (internal choice, as RoboTool's "
                                 "CSP does); its probabilities are not analysed");
          break;
        default: continue;
      }
      n.parent = parent;
      n.depth = depth;
      n.path = prefix.empty() ? n.decl->name.text : prefix + "::" + n.decl->name.text;
      int index = static_cast<int>(def_->nodes.size());
      def_->nodeIndex[n.decl] = index;
      def_->nodes.push_back(n);
      here.push_back(index);
      if (n.kind == NodeKind::Initial) {
        if (initial != kNone) error(item->range, "a second initial junction in '" + c.name.text + "'");
        initial = index;
      }
      if (const auto* s = as<StateDecl>(item.get())) {
        std::string path = def_->nodes[index].path;  // a copy: the recursion grows `nodes`
        collectNodes(*s, index, depth + 1, path);
      }
    }
    if (parent == kNone) {
      def_->topNodes = here;
      def_->topInitial = initial;
    } else {
      def_->nodes[parent].children = here;
      def_->nodes[parent].initial = initial;
      if (!here.empty() && initial == kNone)
        error(c.name.range, "composite state '" + c.name.text + "' has no initial junction");
    }
  }

  void collectTransitionsAndActions(const ContainerDecl& c) {
    for (const auto& item : c.items) {
      if (const auto* s = as<StateDecl>(item.get())) {
        int index = def_->nodeIndex.at(s);
        for (const auto& a : s->items)
          if (const auto* sa = as<StateAction>(a.get())) {
            int start = compileBlock(sa->body.get());
            if (sa->actionKind == ActionKind::Entry) def_->nodes[index].entry = start;
            if (sa->actionKind == ActionKind::During) {
              def_->nodes[index].during = start;
              def_->hasDuring = true;
            }
            if (sa->actionKind == ActionKind::Exit) def_->nodes[index].exit = start;
          }
        collectTransitionsAndActions(*s);
      } else if (const auto* t = as<TransitionDecl>(item.get())) {
        compileTransition(*t);
      }
    }
  }

  int nodeOf(const Name& n) {
    const Decl* d = ctx_.model.target(n);
    auto it = d ? def_->nodeIndex.find(d) : def_->nodeIndex.end();
    if (it == def_->nodeIndex.end()) {
      error(n.range, "node '" + n.text + "' is not resolved");
      return kNone;
    }
    return it->second;
  }

  int eventOf(const Name& n) {
    const Decl* d = ctx_.model.target(n);
    auto it = d ? def_->eventIndex.find(d) : def_->eventIndex.end();
    if (it != def_->eventIndex.end()) return it->second;
    // An event of an operation called from a machine is the caller's event of that name; the
    // definition itself declares it, so it is found above. Anything else is a resolution gap.
    error(n.range, "event '" + n.text + "' is not an event of '" + element_.name.text + "'");
    return kNone;
  }

  void compileTransition(const TransitionDecl& td) {
    Transition t;
    t.decl = &td;
    t.source = nodeOf(td.from);
    t.target = nodeOf(td.to);
    // `probability p` (from a probabilistic junction): the choice is internal, p is not used.
    if (td.trigger) {
      const Communication& c = *td.trigger;
      if (c.filter) error(c.filter->range, "communication filters `[| … |]` are not supported by the model checker yet");
      t.event = eventOf(c.event);
      switch (c.kind) {
        case CommKind::Plain: t.trigger = TriggerKind::Plain; break;
        case CommKind::Input:
          t.trigger = TriggerKind::Input;
          t.inputVar = c.inputVar.empty() ? nullptr : &c.inputVar;
          break;
        case CommKind::Output: t.trigger = TriggerKind::Output; t.value = c.value.get(); break;
        case CommKind::Sync: t.trigger = TriggerKind::Sync; t.value = c.value.get(); break;
      }
    }
    t.condition = td.condition.get();
    t.conditionElse = td.conditionElse;
    if (t.condition && t.inputVar) {
      const Decl* input = ctx_.model.target(*t.inputVar);
      t.conditionReadsInput = input && mentions(*t.condition, input, ctx_.model);
    }
    if (t.condition) {
      noteClockUses(t.condition);
      if (eval_.mentionsClock(*t.condition)) {
        t.clockCondition = true;
      }
    }
    for (const auto& r : td.resets) t.resets.push_back(clockOf(r));
    t.deadline = td.deadline.get();
    if (t.deadline) {
      def_->usesSinceEntry = true;
      t.enabledSlot = def_->enabledSlots++;
    }
    if (td.action) t.action = compileBlock(td.action.get());
    if (t.source != kNone) def_->nodes[t.source].outgoing.push_back(static_cast<int>(def_->transitions.size()));
    def_->transitions.push_back(std::move(t));
  }

  int clockOf(const Name& n) {
    const Decl* d = ctx_.model.target(n);
    auto it = d ? def_->clockIndex.find(d) : def_->clockIndex.end();
    if (it == def_->clockIndex.end()) {
      error(n.range, "clock '" + n.text + "' is not a clock of '" + element_.name.text + "'");
      return 0;
    }
    return it->second;
  }

  // Clocks saturate one above the largest constant they are compared with (semantics.md §3);
  // a clock read anywhere else keeps the whole core_clock_type.
  void noteClockUses(const Expr* e) {
    if (!e) return;
    if (e->kind == ExprKind::SinceEntry) def_->usesSinceEntry = true;
    if (e->kind == ExprKind::Binary && isComparison(e->bop) && e->ops.size() == 2) {
      const Expr* a = e->ops[0].get();
      const Expr* b = e->ops[1].get();
      if (isClockRead(a) || isClockRead(b)) {
        const Expr* other = isClockRead(a) ? b : a;
        if (isClockRead(unparen(other))) {
          widenClock(ctx_.instantiation.bounds().clockMax);
        } else {
          NoVariables env;
          Value v;
          if (eval_.evaluate(*other, env, v) == EvalStatus::Ok &&
              (v.kind == ValueKind::Int || v.kind == ValueKind::Real))
            widenClock(static_cast<std::int64_t>(v.asDouble()) + 1);
          else
            widenClock(ctx_.instantiation.bounds().clockMax);
        }
        if (unparen(a)->kind == ExprKind::SinceEntry || unparen(b)->kind == ExprKind::SinceEntry)
          def_->usesSinceEntry = true;
        return;
      }
    }
    if (e->kind == ExprKind::Since) {
      widenClock(ctx_.instantiation.bounds().clockMax);
      return;
    }
    for (const auto& op : e->ops) noteClockUses(op.get());
    for (const auto& l : e->lets) noteClockUses(l.value.get());
  }

  void widenClock(std::int64_t cap) {
    if (!clockCapSet_ || cap > def_->clockCap) def_->clockCap = std::max<std::int64_t>(cap, 1);
    clockCapSet_ = true;
  }

  // --- statements ---------------------------------------------------------------------

  int compileBlock(const Stmt* s) {
    int start = static_cast<int>(def_->code.size());
    compileStmt(s, 0);
    Instr end;
    end.op = OpCode::End;
    emit(end);
    return start;
  }

  int emit(Instr i) {
    def_->code.push_back(std::move(i));
    return static_cast<int>(def_->code.size()) - 1;
  }

  void compileStmt(const Stmt* s, int deadlineDepth) {
    if (!s) return;
    Instr in;
    in.range = s->range;
    switch (s->kind) {
      case StmtKind::Seq:
        for (const auto& c : s->children) compileStmt(c.get(), deadlineDepth);
        return;
      case StmtKind::Paren:
        if (!s->children.empty()) compileStmt(s->children[0].get(), deadlineDepth);
        return;
      case StmtKind::Skip:
        return;
      case StmtKind::If: {
        noteClockUses(s->expr.get());
        in.op = OpCode::JumpIfFalse;
        in.expr = s->expr.get();
        int test = emit(in);
        if (!s->children.empty()) compileStmt(s->children[0].get(), deadlineDepth);
        if (s->children.size() > 1 && s->children[1]) {
          Instr j;
          j.op = OpCode::Jump;
          int jump = emit(j);
          def_->code[test].target = static_cast<int>(def_->code.size());
          compileStmt(s->children[1].get(), deadlineDepth);
          def_->code[jump].target = static_cast<int>(def_->code.size());
        } else {
          def_->code[test].target = static_cast<int>(def_->code.size());
        }
        return;
      }
      case StmtKind::Comm: {
        const Communication& c = s->comm;
        if (c.filter) error(c.filter->range, "communication filters `[| … |]` are not supported by the model checker yet");
        in.event = eventOf(c.event);
        if (c.kind == CommKind::Input) {
          in.op = OpCode::Input;
          in.inputVar = c.inputVar.empty() ? nullptr : &c.inputVar;
        } else {
          in.op = OpCode::Output;
          in.expr = c.value.get();
          noteClockUses(in.expr);
        }
        emit(in);
        return;
      }
      case StmtKind::Call: {
        const Decl* callee = ctx_.model.target(s->callee);
        if (!callee) {
          error(s->callee.range, "operation '" + s->callee.str() + "' is not resolved");
          return;
        }
        for (const auto& a : s->args) {
          in.args.push_back(a.get());
          noteClockUses(a.get());
        }
        int defined = ctx_.definedOperation(callee);
        if (defined != kNone) {
          in.op = OpCode::CallDefined;
          in.operation = defined;
        } else {
          in.op = OpCode::CallUndefined;
          in.event = callEventOf(callee);
        }
        emit(in);
        return;
      }
      case StmtKind::Assign:
        in.op = OpCode::Assign;
        in.lhs = &s->lhs;
        in.expr = s->expr.get();
        noteClockUses(in.expr);
        emit(in);
        return;
      case StmtKind::Wait:
        in.op = OpCode::Wait;
        in.expr = s->expr.get();
        emit(in);
        return;
      case StmtKind::Reset:
        in.op = OpCode::Reset;
        in.slot = clockOf(s->clock);
        emit(in);
        return;
      case StmtKind::Deadline: {
        in.op = OpCode::DeadlineBegin;
        in.expr = s->expr.get();
        in.slot = deadlineDepth;
        def_->deadlineSlots = std::max(def_->deadlineSlots, deadlineDepth + 1);
        emit(in);
        if (!s->children.empty()) compileStmt(s->children[0].get(), deadlineDepth + 1);
        Instr end;
        end.op = OpCode::DeadlineEnd;
        end.slot = deadlineDepth;
        end.range = s->range;
        emit(end);
        return;
      }
    }
  }

  int callEventOf(const Decl* callee) {
    auto it = def_->callIndex.find(callee);
    if (it != def_->callIndex.end()) return it->second;
    CallEvent ce;
    ce.name = callee->name.text + "Call";
    ce.signature = callee;
    if (const auto* sig = as<OpSigDecl>(callee))
      for (const auto& p : sig->params) ce.params.push_back(ctx_.model.typeOf(*p));
    if (const auto* op = as<OperationDecl>(callee))
      for (const auto& p : op->params) ce.params.push_back(ctx_.model.typeOf(*p));
    int index = static_cast<int>(def_->calls.size());
    def_->calls.push_back(std::move(ce));
    def_->callIndex[callee] = index;
    return index;
  }

  const ContainerDecl& element_;
  CompileContext& ctx_;
  ExpressionEvaluator eval_;
  std::unique_ptr<MachineDef> def_;
  bool ok_ = true;
  bool clockCapSet_ = false;
  std::vector<const Decl*> requiredOps_;
};

}  // namespace

std::unique_ptr<MachineDef> compileMachine(const ContainerDecl& element, std::string name,
                                           CompileContext& context) {
  Compiler c(element, std::move(name), context);
  return c.run();
}

}  // namespace rc::semantics
