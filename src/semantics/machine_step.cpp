// The step rules of one machine instance. A frame runs one thing at a time on its main thread
// (entry, exit and transition actions, which run to completion) while the during actions of
// entered states run on their own threads, beside it, and can be interrupted by any enabled
// transition out of their state or an enclosing one. An operation a thread calls runs in a
// frame of its own, a child of the caller's frame in the instance's frame tree: the calling
// thread waits for it, every other thread goes on, and a transition that exits the state
// whose during action called it abandons it (with everything it called in turn).
// After every move the frame is settled: deterministic internal instructions (assignments,
// conditionals, clock resets, the ends of actions) run at once, so that a move stops only
// where the outside world or a choice is involved.
#include "semantics/machine_step.h"

#include <algorithm>

namespace rc::semantics {

using namespace ast;

namespace {

// The caller's variable an operation frame's `decl` stands for: the same declaration (a shared
// interface), or — for a variable the operation requires — the caller's variable of that name
// (test13: IncrementI requires `i` through an interface; the calling machine declares its own).
int callerVariable(const MachineDef& caller, const MachineDef& operation, const ast::Decl* decl) {
  if (auto it = caller.variableIndex.find(decl); it != caller.variableIndex.end()) return it->second;
  if (std::find(operation.sharedVariables.begin(), operation.sharedVariables.end(), decl) ==
      operation.sharedVariables.end())
    return kNone;
  for (std::size_t i = 0; i < caller.variables.size(); ++i)
    if (caller.variables[i]->name.text == decl->name.text) return static_cast<int>(i);
  return kNone;
}

// The frame and slot that hold clock `slot` of frame `k`: an operation's required clock is the
// caller's clock of the same declaration or name (clocks4-required: `test` requires the
// machine's clock C through an interface).
std::pair<std::size_t, int> clockOwner(const std::vector<Frame>& stack, std::size_t k, int slot,
                                       const std::vector<std::unique_ptr<MachineDef>>& defs) {
  while (stack[k].parent >= 0) {
    const MachineDef& def = *defs[stack[k].def];
    if (slot < 0 || static_cast<std::size_t>(slot) >= def.clockRequired.size() || !def.clockRequired[slot]) break;
    const ast::Decl* clock = def.clocks[slot];
    const std::size_t parent = static_cast<std::size_t>(stack[k].parent);
    const MachineDef& below = *defs[stack[parent].def];
    int found = kNone;
    if (auto it = below.clockIndex.find(clock); it != below.clockIndex.end()) found = it->second;
    for (std::size_t i = 0; found == kNone && i < below.clocks.size(); ++i)
      if (below.clocks[i]->name.text == clock->name.text) found = static_cast<int>(i);
    if (found == kNone) break;
    k = parent;
    slot = found;
  }
  return {k, slot};
}

// --- the frame tree (frame.h): pre-order, a frame's children ordered by the calling thread ---

// The child of frame k that thread `thread` of k called (-1: its main thread), or -1.
int childOf(const std::vector<Frame>& tree, int k, int thread) {
  for (std::size_t j = static_cast<std::size_t>(k) + 1; j < tree.size(); ++j)
    if (tree[j].parent == k && tree[j].caller == thread) return static_cast<int>(j);
  return -1;
}

// One past the last frame of the subtree rooted at k: in pre-order a subtree is contiguous,
// and the first frame after it has a parent before k.
std::size_t subtreeEnd(const std::vector<Frame>& tree, std::size_t k) {
  std::size_t end = k + 1;
  while (end < tree.size() && tree[end].parent >= static_cast<int>(k)) ++end;
  return end;
}

// Removes frame k and everything it called.
void eraseSubtree(std::vector<Frame>& tree, std::size_t k) {
  const std::size_t end = subtreeEnd(tree, k);
  const int removed = static_cast<int>(end - k);
  tree.erase(tree.begin() + static_cast<std::ptrdiff_t>(k), tree.begin() + static_cast<std::ptrdiff_t>(end));
  for (std::size_t j = k; j < tree.size(); ++j)
    if (tree[j].parent >= static_cast<int>(end)) tree[j].parent -= removed;
}

// Abandons the calls of frame k's during threads at depth `fromDepth` and deeper.
void abandonDuringCalls(std::vector<Frame>& tree, std::size_t k, int fromDepth) {
  for (std::size_t j = k + 1; j < tree.size();) {
    if (tree[j].parent < static_cast<int>(k)) break;  // past k's subtree
    if (tree[j].parent == static_cast<int>(k) && tree[j].caller >= fromDepth) {
      eraseSubtree(tree, j);
    } else {
      j = tree[j].parent == static_cast<int>(k) ? subtreeEnd(tree, j) : j + 1;
    }
  }
}

// Inserts `f` as the child of frame `parent` called by `thread`, where the canonical order puts
// it; returns its index.
std::size_t insertChild(std::vector<Frame>& tree, std::size_t parent, int thread, Frame&& f) {
  std::size_t pos = parent + 1;
  while (pos < tree.size() && tree[pos].parent == static_cast<int>(parent) && tree[pos].caller < thread)
    pos = subtreeEnd(tree, pos);
  for (std::size_t j = pos; j < tree.size(); ++j)
    if (tree[j].parent >= static_cast<int>(pos)) ++tree[j].parent;
  f.parent = static_cast<int>(parent);
  f.caller = thread;
  tree.insert(tree.begin() + static_cast<std::ptrdiff_t>(pos), std::move(f));
  return pos;
}

// How many calls deep frame k is.
int callDepth(const std::vector<Frame>& tree, int k) {
  int n = 0;
  for (; tree[k].parent >= 0; k = tree[k].parent) ++n;
  return n;
}

}  // namespace

class MachineStepper::Env final : public Environment {
 public:
  // Reads only: guards are evaluated on the configuration itself, never on a copy.
  Env(MachineStepper& s, const Config& c, int instance) : s_(s), c_(c), instance_(instance) {}

  bool lookup(const Decl* decl, Value& out) override {
    const Frame& f = c_.instances[instance_][s_.focus_];
    const MachineDef& def = s_.defOf(f);
    if (auto it = def.variableIndex.find(decl); it != def.variableIndex.end()) {
      out = f.vars[it->second];
      return true;
    }
    if (auto it = def.paramIndex.find(decl); it != def.paramIndex.end()) {
      out = f.params[it->second];
      return true;
    }
    // An operation reads the variables of the machine that called it (the same declaration,
    // reached through a shared interface).
    auto& stack = c_.instances[instance_];
    for (int k = s_.focus_; stack[k].parent >= 0; k = stack[k].parent) {
      const Frame& caller = stack[stack[k].parent];
      const int index = callerVariable(s_.defOf(caller), s_.defOf(stack[k]), decl);
      if (index != kNone) {
        out = caller.vars[index];
        return true;
      }
    }
    if (auto it = s_.setup_.sharedSlots.find(decl); it != s_.setup_.sharedSlots.end()) {
      const int copy = s_.copyOf(instance_, it->second);
      out = copy >= 0 ? c_.copies[copy].value : c_.shared[it->second];
      return true;
    }
    if (const auto* v = as<VarDecl>(decl); v && v->isConst) {
      auto alias = s_.setup_.constantAliases.find(decl);
      const ast::Decl* reference = static_cast<std::size_t>(instance_) < s_.setup_.instanceReferences.size()
                                       ? s_.setup_.instanceReferences[instance_]
                                       : nullptr;
      out = s_.setup_.instantiation->constant(alias == s_.setup_.constantAliases.end() ? decl : alias->second,
                                              reference);
      return true;
    }
    return false;
  }
  std::int64_t since(const Decl* clock) override {
    const Frame& f = c_.instances[instance_][s_.focus_];
    const MachineDef& def = s_.defOf(f);
    if (clock == s_.setup_.observedClock && !c_.clockResetSeen) s_.readBeforeReset_ = true;
    if (!s_.setup_.timed) return 0;
    auto it = def.clockIndex.find(clock);
    if (it == def.clockIndex.end()) return 0;
    auto& stack = c_.instances[instance_];
    auto [k, slot] = clockOwner(stack, static_cast<std::size_t>(s_.focus_), it->second, *s_.setup_.defs);
    return stack[k].clocks[slot];
  }
  std::int64_t sinceEntry(const Decl* state) override {
    if (!s_.setup_.timed) return 0;
    const Frame& f = c_.instances[instance_][s_.focus_];
    const MachineDef& def = s_.defOf(f);
    auto it = def.nodeIndex.find(state);
    if (it == def.nodeIndex.end() || f.entryClocks.empty()) return 0;
    return f.entryClocks[def.nodes[it->second].depth];
  }

 private:
  MachineStepper& s_;
  const Config& c_;
  int instance_;
};

// A scratch Config from the pool, holding a copy of `from` until it goes out of scope.
class MachineStepper::Scratch {
 public:
  Scratch(MachineStepper& s, const Config& from, int instance) : s_(s), focus_(s.focus_) {
    if (s_.scratchDepth_ == s_.scratchPool_.size()) {
      s_.scratchPool_.emplace_back();
      s_.scratchPool_.back().config = std::make_unique<Config>();
    }
    ScratchSlot& slot = s_.scratchPool_[s_.scratchDepth_++];
    config_ = slot.config.get();
    if (&from == s_.base_ && slot.generation == s_.baseGeneration_ && s_.baseGeneration_ != 0) {
      // Only what a move of one instance can change differs from the base.
      if (slot.dirty >= 0) config_->instances[slot.dirty] = from.instances[slot.dirty];
      config_->shared = from.shared;
      config_->copies = from.copies;
      config_->buffers = from.buffers;
      config_->clockResetSeen = from.clockResetSeen;
      config_->clockReadBeforeReset = from.clockReadBeforeReset;
    } else {
      *config_ = from;  // copy-assignment: the slot's vectors keep their capacity
    }
    if (&from == s_.base_) {
      slot.generation = s_.baseGeneration_;
      slot.dirty = instance;
    } else {
      slot.generation = 0;
    }
  }
  // The move built in the scratch may have called or returned (moving the focus): the next
  // move is built from the same source frame.
  ~Scratch() {
    --s_.scratchDepth_;
    s_.focus_ = focus_;
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  Config& config() { return *config_; }

 private:
  MachineStepper& s_;
  int focus_;
  Config* config_;
};

MachineStepper::MachineStepper(StepperSetup setup)
    : setup_(std::move(setup)), evaluator_(*setup_.instantiation) {}

void MachineStepper::fail(const std::string& message, SourceRange range) {
  if (error_) return;
  const sema::Model& m = setup_.instantiation->model();
  std::string where;
  if (m.sources && range.file != kNoFile) {
    auto lc = m.sources->lineCol(range.file, range.begin);
    where = std::string(m.sources->path(range.file)) + ":" + std::to_string(lc.line) + ":" +
            std::to_string(lc.column) + ": ";
  }
  error_ = where + message;
}

bool MachineStepper::eval(Config& c, int instance, const Expr& e, Value& out, EvalStatus* status) {
  Env env(*this, c, instance);
  readBeforeReset_ = false;
  EvalStatus st = evaluator_.evaluate(e, env, out);
  if (readBeforeReset_) c.clockReadBeforeReset = true;
  if (status) *status = st;
  if (st == EvalStatus::Error) {
    fail(evaluator_.message(), evaluator_.range().file != kNoFile ? evaluator_.range() : e.range);
    return false;
  }
  return st == EvalStatus::Ok;
}

bool MachineStepper::evalConst(const Config& c, int instance, const Expr& e, Value& out, bool& readBeforeReset) {
  Env env(*this, c, instance);
  readBeforeReset_ = false;
  EvalStatus st = evaluator_.evaluate(e, env, out);
  if (readBeforeReset_) readBeforeReset = true;
  if (st == EvalStatus::Error) {
    fail(evaluator_.message(), evaluator_.range().file != kNoFile ? evaluator_.range() : e.range);
    return false;
  }
  return st == EvalStatus::Ok;
}

const std::vector<Value>* MachineStepper::carrierOf(const sema::Type* t, SourceRange where) {
  std::string err;
  const auto* values = setup_.instantiation->domain().carrier(t, &err);
  if (!values) fail("cannot enumerate the values of " + sema::typeToString(t) + ": " + err, where);
  return values;
}

bool MachineStepper::deferInputsOf(const sema::Type* t) const {
  if (setup_.deferInputs) return true;
  const ValueDomain& domain = setup_.instantiation->domain();
  return domain.kind() == DomainKind::Concrete && domain.carrier(t, nullptr) == nullptr;
}

const std::vector<Value>* MachineStepper::inputValues(const LocalMove& move) {
  const MachineEvent& event = (*setup_.defs)[move.def]->events[move.index];
  const ValueDomain& domain = setup_.instantiation->domain();
  if (domain.kind() == DomainKind::Concrete) return domain.carrier(event.type, nullptr);
  std::string err;
  const auto* values = domain.carrier(event.type, &err);
  if (!values)
    fail("cannot decide: the model chooses a value of " + sema::typeToString(event.type) + " for its input '" +
             event.name + "' (nothing sends it one), and the values cannot be enumerated: " + err,
         event.decl ? event.decl->range : SourceRange{});
  return values;
}

bool MachineStepper::completeInput(Config& next, int instance, const LocalMove& move, const Value& offered) {
  // The value must be one the input would have been offered had its type been enumerated,
  // and the input takes that element of the carrier (compare() equates 1.0 with 1).
  std::string err;
  const std::optional<Value> member =
      setup_.instantiation->domain().memberOf((*setup_.defs)[move.def]->events[move.index].type, offered, &err);
  if (!err.empty()) {
    const MachineEvent& event = (*setup_.defs)[move.def]->events[move.index];
    fail("cannot enumerate the values of " + sema::typeToString(event.type) + ": " + err,
         event.decl ? event.decl->range : SourceRange{});
  }
  if (!member) return false;
  const Value& value = *member;
  focus_ = move.frame;
  Frame& f = top(next, instance);
  const MachineDef& def = defOf(f);
  switch (move.deferred) {
    case LocalMove::Deferred::No:
      return false;
    case LocalMove::Deferred::Trigger: {
      const Transition& t = def.transitions[move.site];
      if (t.inputVar && !assignName(next, instance, *t.inputVar, value)) return false;
      if (t.conditionReadsInput && !(t.clockCondition && !setup_.timed)) {
        Value holds;
        if (!eval(next, instance, *t.condition, holds) || !holds.isTrue()) return false;
      }
      fire(next, instance, move.site);
      return true;
    }
    case LocalMove::Deferred::Main: {
      const Instr& in = def.code[f.main.pc];
      if (in.inputVar && !assignName(next, instance, *in.inputVar, value)) return false;
      ++top(next, instance).main.pc;
      settle(next, instance);
      return true;
    }
    case LocalMove::Deferred::During: {
      const Instr& in = def.code[f.during[move.site].pc];
      if (in.inputVar && !assignName(next, instance, *in.inputVar, value)) return false;
      ++top(next, instance).during[move.site].pc;
      normalizeDuring(next, instance, move.site);
      return true;
    }
  }
  return false;
}

std::vector<int> MachineStepper::pathOf(const Frame& f) const {
  std::vector<int> path;
  const MachineDef& def = defOf(f);
  for (int n = f.leaf; n != kNone; n = def.nodes[n].parent) path.push_back(n);
  return path;
}

// --- starting and settling ------------------------------------------------------------------

void MachineStepper::start(Config& c, int instance, int def, std::vector<Value> params, int caller) {
  const MachineDef& d = *(*setup_.defs)[def];
  Frame f;
  f.def = def;
  f.caller = caller;
  f.leaf = d.topInitial;
  f.mode = Mode::AtPseudo;
  f.enterDepth = 0;
  f.during.assign(d.hasDuring ? d.maxDepth : 0, Thread{});
  f.deadlines.assign(d.deadlineSlots, 0);
  f.clocks.assign(d.clocks.size(), 0);
  f.entryClocks.assign(d.usesSinceEntry ? d.maxDepth : 0, 0);
  f.enabledClocks.assign(d.enabledSlots, 0);
  f.vars.resize(d.variables.size());
  for (std::size_t i = 0; i < d.variables.size(); ++i)
    f.vars[i] = setup_.instantiation->domain().defaultValue(d.variableTypes[i]);
  f.params = std::move(params);
  for (std::size_t i = f.params.size(); i < d.params.size(); ++i)
    f.params.push_back(setup_.instantiation->domain().defaultValue(d.paramTypes[i]));
  f.params.resize(d.params.size());
  auto& tree = c.instances[instance];
  if (tree.empty()) {
    tree.push_back(std::move(f));
    focus_ = 0;
  } else {
    focus_ = static_cast<int>(insertChild(tree, static_cast<std::size_t>(focus_), caller, std::move(f)));
  }
  // Initialisers run in declaration order when the machine starts.
  for (std::size_t i = 0; i < d.variables.size(); ++i)
    if (d.variables[i]->init) {
      Value v;
      if (eval(c, instance, *d.variables[i]->init, v)) top(c, instance).vars[i] = v;
    }
  settle(c, instance);
}

void MachineStepper::becomeStable(Frame& f) { finishEntering(f, false); }

void MachineStepper::finishEntering(Frame& f, bool terminate) {
  if (setup_.visibleStates && !defOf(f).isOperation && f.leaf != kNone) {
    f.mode = Mode::Announcing;
    f.exiting = f.leaf;
    f.main = Thread{};
    f.transition = terminate ? -2 : kNone;  // -2: a top-level final state: terminate after
    return;
  }
  if (terminate) {
    f.mode = Mode::Terminating;
    f.enterDepth = 0;
  } else {
    becomeStableNow(f);
  }
}

void MachineStepper::announceMove(const Config& c, int instance, const Sink& sink) {
  Scratch nextScratch(*this, c, instance);
  Config& next = nextScratch.config();
  Frame& f = top(next, instance);
  const MachineDef& def = defOf(f);
  LocalMove move;
  move.kind = MoveKind::Entered;
  move.def = f.def;
  move.frame = focus_;
  move.index = f.exiting;
  const int parent = def.nodes[f.exiting].parent;
  if (parent != kNone && def.nodes[parent].depth >= f.enterDepth) {
    f.exiting = parent;  // the enclosing state, entered by the same transition, comes next
  } else {
    const bool terminate = f.transition == -2;
    f.exiting = kNone;
    f.transition = kNone;
    if (terminate) {
      f.mode = Mode::Terminating;
      f.enterDepth = 0;
    } else {
      becomeStableNow(f);
    }
    settle(next, instance);
  }
  sink(move, next);
}

void MachineStepper::becomeStableNow(Frame& f) {
  const MachineDef& def = defOf(f);
  f.mode = Mode::Stable;
  f.main = Thread{};
  f.transition = kNone;
  f.exiting = kNone;
  if (def.hasDuring) {
    for (int n = f.leaf; n != kNone; n = def.nodes[n].parent) {
      int depth = def.nodes[n].depth;
      if (depth >= f.enterDepth) f.during[depth] = Thread{def.nodes[n].during, 0};
    }
  }
  // Every state entered by this transition counts `sinceEntry` from now: a composite state is
  // entered only once its inner state is (semantics.md §4.2; clocks5 expects 4 tocks).
  if (!f.entryClocks.empty())
    for (int n = f.leaf; n != kNone; n = def.nodes[n].parent)
      if (def.nodes[n].depth >= f.enterDepth) f.entryClocks[def.nodes[n].depth] = 0;
  f.enterDepth = 0;
}

void MachineStepper::enterTarget(Config& c, int instance, int transition) {
  Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  const Transition& t = def.transitions[transition];
  f.leaf = t.target;
  f.transition = kNone;
  f.exiting = kNone;
  f.main = Thread{};
  const Node& n = def.nodes[t.target];
  switch (n.kind) {
    case NodeKind::Junction:
    case NodeKind::Initial:
      f.mode = Mode::AtPseudo;
      break;
    case NodeKind::State:
      f.mode = Mode::Entering;
      f.main.pc = n.entry;
      break;
    case NodeKind::Final:
      if (!f.entryClocks.empty()) f.entryClocks[n.depth] = 0;
      finishEntering(f, n.parent == kNone);
      break;
  }
}

// The code block on the main thread has finished: move to the next phase.
void MachineStepper::blockEnd(Config& c, int instance) {
  Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  f.main = Thread{};
  switch (f.mode) {
    case Mode::Entering: {
      const Node& n = def.nodes[f.leaf];
      if (!n.children.empty()) {
        f.leaf = n.initial;
        f.mode = Mode::AtPseudo;
      } else {
        becomeStable(f);
      }
      break;
    }
    case Mode::Exiting: {
      const Transition& t = def.transitions[f.transition];
      if (f.exiting == t.source) {
        f.mode = Mode::Action;
        f.exiting = kNone;
        f.main.pc = t.action;
      } else {
        f.exiting = def.nodes[f.exiting].parent;
        f.main.pc = def.nodes[f.exiting].exit;
      }
      break;
    }
    case Mode::Action:
      enterTarget(c, instance, f.transition);
      break;
    default:
      break;
  }
}

const MachineStepper::ResolvedName& MachineStepper::resolve(const QualifiedName& name) {
  // Mixed by a multiply: the names of one action lie at strides of a power of two apart in the
  // AST's nodes, which the plain address bits would map to the same entry.
  const auto key = reinterpret_cast<std::uintptr_t>(&name) >> 4;
  ResolvedName& entry = nameCache_[(key * 0x9E3779B97F4A7C15ull >> 40) & (kNameCacheSize - 1)];
  if (entry.name != &name) {
    const sema::Model& m = setup_.instantiation->model();
    entry.name = &name;
    entry.decl = m.target(name);
    entry.type = entry.decl ? m.typeOf(*entry.decl) : nullptr;
  }
  return entry;
}

bool MachineStepper::assignName(Config& c, int instance, const QualifiedName& name, const Value& v) {
  const ResolvedName& resolved = resolve(name);
  const Decl* d = resolved.decl;
  Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  const sema::Type* type = resolved.type;
  if (type && !setup_.instantiation->domain().contains(type, v)) {  // blocks (§3)
    const ValueDomain& dom = setup_.instantiation->domain();
    if (!dom.wantsNote(name.range)) return false;
    const std::string bound = dom.boundDescription(type);
    dom.noteOutOfBounds(name.range, toSourceString(v) + " for " + name.str() + " is outside " + bound +
                                        ": the machine stops here" +
                                        (bound.find("--set") == std::string::npos ? " (widen the bound with --set)" : ""));
    return false;
  }
  if (auto it = def.variableIndex.find(d); it != def.variableIndex.end()) {
    f.vars[it->second] = v;
    return true;
  }
  if (auto it = def.paramIndex.find(d); it != def.paramIndex.end()) {
    f.params[it->second] = v;
    return true;
  }
  auto& stack = c.instances[instance];
  for (int k = focus_; stack[k].parent >= 0; k = stack[k].parent) {
    Frame& caller = stack[stack[k].parent];
    const int index = callerVariable(defOf(caller), defOf(stack[k]), d);
    if (index != kNone) {
      caller.vars[index] = v;
      return true;
    }
  }
  if (auto it = setup_.sharedSlots.find(d); it != setup_.sharedSlots.end()) {
    const int copy = copyOf(instance, it->second);
    if (copy >= 0) {
      c.copies[copy].value = v;
      c.copies[copy].unpublished = true;
    } else {
      c.shared[it->second] = v;
    }
    return true;
  }
  fail("'" + name.str() + "' is not a variable this machine can write", name.range);
  return false;
}

bool MachineStepper::assign(Config& c, int instance, const LValue& lhs, const Value& v) {
  if (lhs.selectors.empty()) return assignName(c, instance, lhs.base, v);
  const sema::Model& m = setup_.instantiation->model();
  Value whole;
  Env env(*this, c, instance);
  if (!env.lookup(m.target(lhs.base), whole)) {
    fail("'" + lhs.base.str() + "' is not a variable this machine can write", lhs.range);
    return false;
  }
  // Walk down the selectors to the element, then rebuild the value on the way back.
  std::vector<Value*> chain{&whole};
  for (const auto& sel : lhs.selectors) {
    Value* cur = chain.back();
    if (!sel.isField) {
      // `a[i] = v`: sequences and vectors are indexed from 1; outside the sequence the
      // statement blocks, like reading there does.
      if (sel.index.size() != 1 || (cur->kind != ValueKind::Seq && cur->kind != ValueKind::Tuple)) {
        fail("assignment to an element needs one index into a sequence or vector", sel.range);
        return false;
      }
      Value i;
      if (!eval(c, instance, *sel.index[0], i)) return false;
      if (i.kind != ValueKind::Int || i.i < 1 || static_cast<std::size_t>(i.i) > cur->elems.size()) return false;
      chain.push_back(&cur->elems[static_cast<std::size_t>(i.i - 1)]);
      continue;
    }
    if (cur->kind != ValueKind::Record) {
      fail("field assignment to a value that is not a record", sel.range);
      return false;
    }
    const auto* rec = as<RecordDecl>(cur->decl);
    int index = kNone;
    if (rec)
      for (std::size_t i = 0; i < rec->fields.size(); ++i)
        if (rec->fields[i]->name.text == sel.field.text) index = static_cast<int>(i);
    if (index == kNone || index >= static_cast<int>(cur->elems.size())) {
      fail("record has no field '" + sel.field.text + "'", sel.range);
      return false;
    }
    chain.push_back(&cur->elems[index]);
  }
  *chain.back() = v;
  return assignName(c, instance, lhs.base, whole);
}

// Executes one instruction that needs nobody else; false when it cannot (blocked or an error),
// which leaves the frame stuck there (the statement behaves as STOP).
bool MachineStepper::execSilent(Config& c, int instance, Thread& thread, const Instr& in) {
  Value v;
  switch (in.op) {
    case OpCode::Assign:
      if (!eval(c, instance, *in.expr, v)) return false;
      if (!assign(c, instance, *in.lhs, v)) return false;
      ++thread.pc;
      return true;
    case OpCode::JumpIfFalse:
      if (!eval(c, instance, *in.expr, v)) return false;
      thread.pc = v.isTrue() ? thread.pc + 1 : in.target;
      return true;
    case OpCode::Jump:
      thread.pc = in.target;
      return true;
    case OpCode::Reset: {
      Frame& f = top(c, instance);
      if (in.slot < static_cast<int>(f.clocks.size())) {
        auto& stack = c.instances[instance];
        auto [k, slot] = clockOwner(stack, static_cast<std::size_t>(focus_), in.slot, *setup_.defs);
        stack[k].clocks[slot] = 0;
      }
      if (setup_.observedClock && defOf(f).clocks[in.slot] == setup_.observedClock) c.clockResetSeen = true;
      ++thread.pc;
      return true;
    }
    case OpCode::DeadlineBegin: {
      Frame& f = top(c, instance);
      if (setup_.timed) {
        if (!eval(c, instance, *in.expr, v)) return false;
        std::int64_t d = std::max<std::int64_t>(0, static_cast<std::int64_t>(v.asDouble()));
        f.deadlines[in.slot] = d + 1;
      }
      ++thread.pc;
      return true;
    }
    case OpCode::DeadlineEnd:
      if (setup_.timed) top(c, instance).deadlines[in.slot] = 0;
      ++thread.pc;
      return true;
    default:
      return false;
  }
}

bool MachineStepper::settle(Config& c, int instance) {
  for (int guard = 0; guard < 100000; ++guard) {
    auto& stack = c.instances[instance];
    Frame& f = stack[focus_];
    const MachineDef& def = defOf(f);
    switch (f.mode) {
      case Mode::Stable:
        for (std::size_t d = 0; d < f.during.size(); ++d)
          if (!normalizeDuring(c, instance, static_cast<int>(d))) return false;
        return true;
      case Mode::AtPseudo:
      case Mode::Announcing:
      case Mode::Done:
        return true;
      case Mode::Terminating:
        if (f.parent >= 0) {  // an operation returns to the thread that called it
          const int caller = f.caller;
          const int parent = f.parent;
          eraseSubtree(stack, static_cast<std::size_t>(focus_));
          focus_ = parent;
          if (caller < 0) {
            ++stack[parent].main.pc;
            continue;  // the caller's main thread goes on
          }
          ++stack[parent].during[caller].pc;
          return normalizeDuring(c, instance, caller);
        }
        if (def.isOperation) f.mode = Mode::Done;  // an operation ends with ✓, no `terminate`
        return true;
      default:
        break;
    }
    if (f.main.pc == kNoPc) {
      blockEnd(c, instance);
      continue;
    }
    const Instr& in = def.code[f.main.pc];
    const bool visibleWrite = in.op == OpCode::Assign && visibleWriteSlot(c, instance, in) != kNone;
    if (setup_.latchOutputs && (visibleWrite || (in.op == OpCode::Output && in.expr)) && !f.latched) {
      Value v;
      if (eval(c, instance, *in.expr, v)) top(c, instance).latched = std::move(v);
    }
    if (visibleWrite) return true;  // a visible set_x: a move
    switch (in.op) {
      case OpCode::End:
        blockEnd(c, instance);
        continue;
      case OpCode::Output:
      case OpCode::Input:
      case OpCode::CallUndefined:
        return true;
      case OpCode::Wait: {
        if (!setup_.timed) {
          ++f.main.pc;
          continue;
        }
        if (f.main.wait > 0) return true;
        Value v;
        if (!eval(c, instance, *in.expr, v)) return false;
        Frame& g = top(c, instance);
        if (v.kind == ValueKind::Set) return true;  // a choice of durations: moves() offers it
        std::int64_t n = static_cast<std::int64_t>(v.asDouble());
        if (n <= 0) {
          ++g.main.pc;
          continue;
        }
        g.main.wait = n;
        return true;
      }
      case OpCode::CallDefined: {
        if (childOf(stack, focus_, -1) >= 0) return true;  // the main thread waits for its call
        if (callDepth(stack, focus_) >= 16) {
          fail("operation calls nest more than 16 deep (recursion is not supported)", in.range);
          return false;
        }
        std::vector<Value> args;
        for (const Expr* a : in.args) {
          Value v;
          if (!eval(c, instance, *a, v)) return false;
          args.push_back(std::move(v));
        }
        start(c, instance, in.operation, std::move(args));
        return true;  // start() settled the new frame
      }
      default: {
        // Beside other threads, a statement that reads or writes the memory is a step of its
        // own (mainMoves offers it): a thread beside it may read or write in between.
        if ((in.op == OpCode::Assign || in.op == OpCode::JumpIfFalse || in.op == OpCode::Reset) &&
            !mainRunsAlone(c, instance))
          return true;
        Thread t = top(c, instance).main;
        if (!execSilent(c, instance, t, in)) return false;
        top(c, instance).main = t;
        continue;
      }
    }
  }
  fail("an action does not finish (more than 100000 internal steps)", defOf(top(c, instance)).decl->range);
  return false;
}

// --- guards and firing ----------------------------------------------------------------------

bool MachineStepper::enabledConst(const Config& c, int instance, const Frame& f, int transition,
                                  bool& readBeforeReset) {
  const MachineDef& def = defOf(f);
  const Transition& t = def.transitions[transition];
  if (t.conditionElse) {
    for (int u : def.nodes[t.source].outgoing) {
      if (u == transition || def.transitions[u].conditionElse) continue;
      if (enabledConst(c, instance, f, u, readBeforeReset)) return false;
    }
    return true;
  }
  if (!t.condition) return true;
  // A predicate on the received value: checked per value when the input is offered.
  if (t.conditionReadsInput) return true;
  // Untimed: a condition on clocks is weakened to true (semantics.md §6.6; clocks0 expects the
  // machine to stay deadlock-free, which only the weakening gives).
  if (t.clockCondition && !setup_.timed) return true;
  Value v;
  if (!evalConst(c, instance, *t.condition, v, readBeforeReset)) return false;
  return v.isTrue();
}

void MachineStepper::fire(Config& c, int instance, int transition) {
  Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  const Transition& t = def.transitions[transition];
  for (int k : t.resets) {
    if (k < static_cast<int>(f.clocks.size())) {
      auto& stack = c.instances[instance];
      auto [frame, slot] = clockOwner(stack, static_cast<std::size_t>(focus_), k, *setup_.defs);
      stack[frame].clocks[slot] = 0;
    }
    if (setup_.observedClock && def.clocks[k] == setup_.observedClock) c.clockResetSeen = true;
  }
  const int sourceDepth = def.nodes[t.source].depth;
  for (std::size_t d = sourceDepth; d < f.during.size(); ++d) f.during[d] = Thread{};
  // The during actions of the states it exits are abandoned, with the operations they called;
  // those of the states around the source go on (the frame tree keeps them).
  if (c.instances[instance].size() > 1)
    abandonDuringCalls(c.instances[instance], static_cast<std::size_t>(focus_), sourceDepth);
  std::fill(f.deadlines.begin(), f.deadlines.end(), 0);
  // The deadlines of the transitions out of the states it exits start again when they are
  // entered again.
  if (!f.enabledClocks.empty())
    for (const Transition& u : def.transitions)
      if (u.enabledSlot != kNone && def.nodes[u.source].depth >= sourceDepth) f.enabledClocks[u.enabledSlot] = 0;
  const int targetDepth = def.nodes[t.target].depth;
  f.enterDepth = f.mode == Mode::Stable ? targetDepth : std::min(f.enterDepth, targetDepth);
  f.mode = Mode::Exiting;
  f.transition = transition;
  f.exiting = f.leaf;
  f.main = Thread{def.nodes[f.leaf].exit, 0};
  settle(c, instance);
}

void MachineStepper::offerTransition(const Config& c, int instance, int transition, const Sink& sink) {
  const Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  const Transition& t = def.transitions[transition];
  // The guard is probed on `c` itself; what probing records (a read of the observed clock
  // before its reset) goes into every successor, as when a copy was probed.
  bool readBeforeReset = false;
  if (!enabledConst(c, instance, f, transition, readBeforeReset)) return;
  LocalMove move;
  move.def = f.def;
  move.frame = focus_;
  move.index = t.event;
  auto emit = [&](const Value* input) {
    Scratch nextScratch(*this, c, instance);
    Config& next = nextScratch.config();
    if (readBeforeReset) next.clockReadBeforeReset = true;
    if (input && t.inputVar && !assignName(next, instance, *t.inputVar, *input)) return;
    if (t.conditionReadsInput && !(t.clockCondition && !setup_.timed)) {
      Value holds;
      if (!eval(next, instance, *t.condition, holds) || !holds.isTrue()) return;
    }
    fire(next, instance, transition);
    sink(move, next);
  };
  switch (t.trigger) {
    case TriggerKind::None:
      move.kind = MoveKind::Tau;
      emit(nullptr);
      return;
    case TriggerKind::Plain:
      move.kind = MoveKind::Event;
      move.out = false;
      move.value = Value::unit();
      emit(nullptr);
      return;
    case TriggerKind::Input: {
      move.kind = MoveKind::Event;
      move.out = false;
      const sema::Type* type = def.events[t.event].type;
      if (!type) {
        move.value = Value::unit();
        emit(nullptr);
        return;
      }
      if (deferInputsOf(type)) {
        Scratch nextScratch(*this, c, instance);
        Config& next = nextScratch.config();
        if (readBeforeReset) next.clockReadBeforeReset = true;
        move.deferred = LocalMove::Deferred::Trigger;
        move.site = transition;
        sink(move, next);
        return;
      }
      const auto* values = carrierOf(type, t.decl->range);
      if (!values) return;
      for (const Value& v : *values) {
        move.value = v;
        emit(&v);
      }
      return;
    }
    case TriggerKind::Output:
    case TriggerKind::Sync: {
      move.kind = MoveKind::Event;
      move.out = t.trigger == TriggerKind::Output;
      if (!t.value || !evalConst(c, instance, *t.value, move.value, readBeforeReset)) {
        if (!t.value) move.value = Value::unit();
        else return;
      }
      emit(nullptr);
      return;
    }
  }
}

// --- the moves of a frame -------------------------------------------------------------------

int MachineStepper::visibleWriteSlot(const Config& c, int instance, const Instr& in) {
  if (setup_.visibleSlots.empty() || in.op != OpCode::Assign || !in.lhs) return kNone;
  const Decl* d = resolve(in.lhs->base).decl;
  const Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  if (def.variableIndex.count(d) || def.paramIndex.count(d)) return kNone;
  const auto& stack = c.instances[instance];
  for (int k = focus_; stack[k].parent >= 0; k = stack[k].parent)
    if (callerVariable(defOf(stack[stack[k].parent]), defOf(stack[k]), d) != kNone) return kNone;
  auto it = setup_.sharedSlots.find(d);
  if (it == setup_.sharedSlots.end() || !setup_.visibleSlots[it->second]) return kNone;
  return it->second;
}

void MachineStepper::visibleWriteMove(const Config& c, int instance, int depth, const Sink& sink) {
  Scratch nextScratch(*this, c, instance);
  Config& next = nextScratch.config();
  Frame& f = top(next, instance);
  Thread& t = depth < 0 ? f.main : f.during[depth];
  const Instr& in = defOf(f).code[t.pc];
  const int slot = visibleWriteSlot(c, instance, in);
  Value v;
  if (depth < 0 && f.latched) {
    v = *f.latched;
    f.latched.reset();
  } else if (!eval(next, instance, *in.expr, v)) {
    return;
  }
  if (!assign(next, instance, *in.lhs, v)) return;
  LocalMove move;
  move.kind = MoveKind::Set;
  move.def = f.def;
  move.frame = focus_;
  move.index = slot;
  const int copy = copyOf(instance, slot);  // the whole variable (a field write changes part of it)
  move.value = copy >= 0 ? next.copies[copy].value : next.shared[slot];
  ++t.pc;
  if (depth < 0) settle(next, instance);
  else normalizeDuring(next, instance, depth);
  sink(move, next);
}

bool MachineStepper::mainRunsAlone(const Config& c, int instance) const {
  const auto& tree = c.instances[instance];
  for (std::size_t k = 0; k < tree.size(); ++k) {
    if (k > 0 && tree[k].caller >= 0) return false;
    for (const Thread& t : tree[k].during)
      if (t.pc != kNoPc) return false;
  }
  return true;
}

void MachineStepper::mainSilentMove(const Config& c, int instance, const Sink& sink) {
  Scratch nextScratch(*this, c, instance);
  Config& next = nextScratch.config();
  Frame& f = top(next, instance);
  Thread t = f.main;
  if (!execSilent(next, instance, t, defOf(f).code[t.pc])) return;
  top(next, instance).main = t;
  settle(next, instance);
  LocalMove move;
  move.kind = MoveKind::Tau;
  move.def = top(c, instance).def;
  move.frame = focus_;
  sink(move, next);
}

void MachineStepper::mainMoves(const Config& c, int instance, const Sink& sink) {
  const Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  if (f.main.pc == kNoPc) return;
  const Instr& in = def.code[f.main.pc];
  LocalMove move;
  move.def = f.def;
  move.frame = focus_;
  move.index = in.event;
  switch (in.op) {
    case OpCode::Assign:
      if (visibleWriteSlot(c, instance, in) != kNone) visibleWriteMove(c, instance, -1, sink);
      else mainSilentMove(c, instance, sink);
      return;
    case OpCode::JumpIfFalse:
    case OpCode::Reset:
      mainSilentMove(c, instance, sink);
      return;
    case OpCode::Output: {
      Scratch nextScratch(*this, c, instance);
      Config& next = nextScratch.config();
      move.kind = MoveKind::Event;
      move.out = true;
      if (f.latched) {
        move.value = *f.latched;
      } else if (in.expr) {
        if (!eval(next, instance, *in.expr, move.value)) return;
      } else {
        move.value = Value::unit();
      }
      top(next, instance).latched.reset();
      ++top(next, instance).main.pc;
      settle(next, instance);
      sink(move, next);
      return;
    }
    case OpCode::Input: {
      move.kind = MoveKind::Event;
      move.out = false;
      const sema::Type* type = def.events[in.event].type;
      if (!type) {
        Scratch nextScratch(*this, c, instance);
        Config& next = nextScratch.config();
        move.value = Value::unit();
        ++top(next, instance).main.pc;
        settle(next, instance);
        sink(move, next);
        return;
      }
      if (deferInputsOf(type)) {
        Scratch nextScratch(*this, c, instance);
        move.deferred = LocalMove::Deferred::Main;
        sink(move, nextScratch.config());
        return;
      }
      const auto* values = carrierOf(type, in.range);
      if (!values) return;
      for (const Value& v : *values) {
        Scratch nextScratch(*this, c, instance);
        Config& next = nextScratch.config();
        if (in.inputVar && !assignName(next, instance, *in.inputVar, v)) continue;
        move.value = v;
        ++top(next, instance).main.pc;
        settle(next, instance);
        sink(move, next);
      }
      return;
    }
    case OpCode::CallUndefined: {
      Scratch nextScratch(*this, c, instance);
      Config& next = nextScratch.config();
      move.kind = MoveKind::Call;
      std::vector<Value> args;
      for (const Expr* a : in.args) {
        Value v;
        if (!eval(next, instance, *a, v)) return;
        args.push_back(std::move(v));
      }
      move.value = Value::tuple(std::move(args));
      ++top(next, instance).main.pc;
      settle(next, instance);
      sink(move, next);
      return;
    }
    case OpCode::Wait: {
      if (!setup_.timed || f.main.wait > 0) return;
      Scratch probeScratch(*this, c, instance);
      Config& probe = probeScratch.config();
      Value v;
      if (!eval(probe, instance, *in.expr, v) || v.kind != ValueKind::Set) return;
      move.kind = MoveKind::Tau;
      for (const Value& d : v.elems) {
        Scratch nextScratch(*this, probe, instance);
        Config& next = nextScratch.config();
        std::int64_t n = static_cast<std::int64_t>(d.asDouble());
        Frame& g = top(next, instance);
        if (n <= 0) {
          ++g.main.pc;
          settle(next, instance);
        } else {
          g.main.wait = n;
        }
        sink(move, next);
      }
      return;
    }
    default:
      return;
  }
}

// A during thread whose next instruction is an End or a started wait needs no move.
bool MachineStepper::normalizeDuring(Config& c, int instance, int depth) {
  for (int guard = 0; guard < 1000; ++guard) {
    Frame& f = top(c, instance);
    Thread& t = f.during[depth];
    if (t.pc == kNoPc) return true;
    const Instr& in = defOf(f).code[t.pc];
    if (in.op == OpCode::End) {
      t = Thread{};
      return true;
    }
    if (in.op == OpCode::Assign && visibleWriteSlot(c, instance, in) != kNone) return true;
    if (in.op == OpCode::Wait) {
      if (!setup_.timed) {
        ++t.pc;
        continue;
      }
      if (t.wait > 0) return true;
      Value v;
      if (!eval(c, instance, *in.expr, v)) return false;
      Thread& u = top(c, instance).during[depth];
      if (v.kind == ValueKind::Set) return true;
      std::int64_t n = static_cast<std::int64_t>(v.asDouble());
      if (n <= 0) {
        ++u.pc;
        continue;
      }
      u.wait = n;
      return true;
    }
    return true;
  }
  return true;
}

void MachineStepper::duringMoves(const Config& c, int instance, int depth, const Sink& sink) {
  const Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  const Thread& thread = f.during[depth];
  if (thread.pc == kNoPc) return;
  const Instr& in = def.code[thread.pc];
  // A thread that called an operation waits for it (the call's frame moves instead).
  if (in.op == OpCode::CallDefined && c.instances[instance].size() > 1 &&
      childOf(c.instances[instance], focus_, depth) >= 0)
    return;
  LocalMove move;
  move.def = f.def;
  move.frame = focus_;
  move.index = in.event;
  auto finish = [&](Config& next) {
    ++top(next, instance).during[depth].pc;
    normalizeDuring(next, instance, depth);
    sink(move, next);
  };
  if (in.op == OpCode::Assign && visibleWriteSlot(c, instance, in) != kNone) {
    visibleWriteMove(c, instance, depth, sink);
    return;
  }
  switch (in.op) {
    case OpCode::Output: {
      Scratch nextScratch(*this, c, instance);
      Config& next = nextScratch.config();
      move.kind = MoveKind::Event;
      move.out = true;
      if (in.expr) {
        if (!eval(next, instance, *in.expr, move.value)) return;
      } else {
        move.value = Value::unit();
      }
      finish(next);
      return;
    }
    case OpCode::Input: {
      move.kind = MoveKind::Event;
      const sema::Type* type = def.events[in.event].type;
      if (!type) {
        Scratch nextScratch(*this, c, instance);
        Config& next = nextScratch.config();
        move.value = Value::unit();
        finish(next);
        return;
      }
      if (deferInputsOf(type)) {
        Scratch nextScratch(*this, c, instance);
        move.deferred = LocalMove::Deferred::During;
        move.site = depth;
        sink(move, nextScratch.config());
        return;
      }
      const auto* values = carrierOf(type, in.range);
      if (!values) return;
      for (const Value& v : *values) {
        Scratch nextScratch(*this, c, instance);
        Config& next = nextScratch.config();
        if (in.inputVar && !assignName(next, instance, *in.inputVar, v)) continue;
        move.value = v;
        finish(next);
      }
      return;
    }
    case OpCode::CallUndefined: {
      Scratch nextScratch(*this, c, instance);
      Config& next = nextScratch.config();
      move.kind = MoveKind::Call;
      std::vector<Value> args;
      for (const Expr* a : in.args) {
        Value v;
        if (!eval(next, instance, *a, v)) return;
        args.push_back(std::move(v));
      }
      move.value = Value::tuple(std::move(args));
      finish(next);
      return;
    }
    case OpCode::CallDefined: {
      // The operation runs in a frame of its own beside the frame's other threads; the
      // transitions that exit this state abandon it (fire()), as they abandon the rest of the
      // during action.
      if (callDepth(c.instances[instance], focus_) >= 16) {
        fail("operation calls nest more than 16 deep (recursion is not supported)", in.range);
        return;
      }
      Scratch nextScratch(*this, c, instance);
      Config& next = nextScratch.config();
      std::vector<Value> args;
      for (const Expr* a : in.args) {
        Value v;
        if (!eval(next, instance, *a, v)) return;
        args.push_back(std::move(v));
      }
      move.kind = MoveKind::Tau;
      start(next, instance, in.operation, std::move(args), depth);
      sink(move, next);
      return;
    }
    case OpCode::Wait: {
      if (!setup_.timed || thread.wait > 0) return;
      Scratch probeScratch(*this, c, instance);
      Config& probe = probeScratch.config();
      Value v;
      if (!eval(probe, instance, *in.expr, v) || v.kind != ValueKind::Set) return;
      move.kind = MoveKind::Tau;
      for (const Value& d : v.elems) {
        Scratch nextScratch(*this, probe, instance);
        Config& next = nextScratch.config();
        Thread& t = top(next, instance).during[depth];
        std::int64_t n = static_cast<std::int64_t>(d.asDouble());
        if (n <= 0) {
          ++t.pc;
          normalizeDuring(next, instance, depth);
        } else {
          t.wait = n;
        }
        sink(move, next);
      }
      return;
    }
    default: {
      Scratch nextScratch(*this, c, instance);
      Config& next = nextScratch.config();
      Thread t = top(next, instance).during[depth];
      if (!execSilent(next, instance, t, in)) return;
      top(next, instance).during[depth] = t;
      normalizeDuring(next, instance, depth);
      move.kind = MoveKind::Tau;
      sink(move, next);
      return;
    }
  }
}

void MachineStepper::moves(const Config& c, int instance, const Sink& sink) {
  // Every frame of the tree moves on its own threads: the machine, and each operation running
  // for one of its threads (or for a thread of an operation, and so on).
  const std::size_t frames = c.instances[instance].size();
  for (std::size_t k = 0; k < frames; ++k) {
    focus_ = static_cast<int>(k);
    frameMoves(c, instance, sink);
  }
  focus_ = 0;
}

void MachineStepper::frameMoves(const Config& c, int instance, const Sink& sink) {
  const Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  // The during threads of the states that stay entered run beside the main thread, whatever
  // it does (an inner state's entry action, an inner transition): semantics.md §4.2, a
  // composite's during action runs in parallel with its body.
  auto during = [&] {
    for (std::size_t d = 0; d < f.during.size(); ++d) duringMoves(c, instance, static_cast<int>(d), sink);
  };
  switch (f.mode) {
    case Mode::AtPseudo: {
      for (int t : def.nodes[f.leaf].outgoing) offerTransition(c, instance, t, sink);
      // Ancestors already entered (a junction inside an active composite) can still leave.
      for (int n = def.nodes[f.leaf].parent; n != kNone; n = def.nodes[n].parent)
        if (def.nodes[n].depth < f.enterDepth)
          for (int t : def.nodes[n].outgoing) offerTransition(c, instance, t, sink);
      during();
      return;
    }
    case Mode::Stable: {
      for (int n = f.leaf; n != kNone; n = def.nodes[n].parent)
        for (int t : def.nodes[n].outgoing) offerTransition(c, instance, t, sink);
      during();
      return;
    }
    case Mode::Entering:
    case Mode::Exiting:
    case Mode::Action:
      // A main thread that called an operation waits for it.
      if (c.instances[instance].size() == 1 || childOf(c.instances[instance], focus_, -1) < 0)
        mainMoves(c, instance, sink);
      during();
      return;
    case Mode::Terminating: {
      if (focus_ != 0 || def.isOperation) return;
      Scratch nextScratch(*this, c, instance);
      Config& next = nextScratch.config();
      top(next, instance).mode = Mode::Done;
      LocalMove move;
      move.kind = MoveKind::Terminate;
      sink(move, next);
      return;
    }
    case Mode::Done:
      return;
    case Mode::Announcing:
      announceMove(c, instance, sink);
      return;
  }
}

// --- time -------------------------------------------------------------------------------------

bool MachineStepper::canTock(const Config& c, int instance) {
  const auto& stack = c.instances[instance];
  for (const Frame& f : stack)
    for (auto d : f.deadlines)
      if (d == 1) return false;  // a deadline has expired: time stops (timelock)
  bool can = true;
  for (std::size_t k = 0; can && k < stack.size(); ++k) {
    focus_ = static_cast<int>(k);
    can = frameCanTock(c, instance);
  }
  focus_ = 0;
  return can;
}

bool MachineStepper::frameCanTock(const Config& c, int instance) {
  const auto& stack = c.instances[instance];
  const Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  // Urgent steps of the during threads: platform calls, visible writes, waits to start.
  auto duringLetsTimePass = [&] {
    for (const Thread& t : f.during) {
      if (t.pc == kNoPc) continue;
      const Instr& in = def.code[t.pc];
      if (in.op == OpCode::CallUndefined) return false;
      if (in.op == OpCode::Assign && visibleWriteSlot(c, instance, in) != kNone) return false;  // urgent
      if (in.op == OpCode::Wait && t.wait == 0) return false;
    }
    return true;
  };
  switch (f.mode) {
    case Mode::Done:
    case Mode::Announcing:  // urgent, as the hidden `entered` it stands for
      return false;
    case Mode::Entering:
    case Mode::Exiting:
    case Mode::Action: {
      if (!duringLetsTimePass()) return false;
      if (f.main.pc == kNoPc) return false;
      const Instr& in = def.code[f.main.pc];
      if (in.op == OpCode::Output || in.op == OpCode::Input) return true;
      if (in.op == OpCode::Wait) return f.main.wait > 0;
      // A call in progress: the operation's frame decides.
      if (in.op == OpCode::CallDefined) return stack.size() > 1 && childOf(stack, focus_, -1) >= 0;
      return false;  // urgent: platform calls (semantics.md §6.3) and internal steps
    }
    case Mode::Stable: {
      if (!duringLetsTimePass()) return false;
      // A transition deadline `<{d}`: the trigger must happen within d units of the
      // transition becoming available (semantics.md §6.5, docs/semantics-notes.md).
      bool ignored = false;  // probing records nothing here (the old code probed a copy)
      if (def.enabledSlots > 0)
        for (int n = f.leaf; n != kNone; n = def.nodes[n].parent)
          for (int ti : def.nodes[n].outgoing) {
            const Transition& t = def.transitions[ti];
            if (t.enabledSlot == kNone) continue;
            Value d;
            if (!evalConst(c, instance, *t.deadline, d, ignored)) continue;
            if (f.enabledClocks[t.enabledSlot] >= static_cast<std::int64_t>(d.asDouble()) &&
                enabledConst(c, instance, f, ti, ignored))
              return false;
          }
      return true;
    }
    case Mode::AtPseudo:
      return duringLetsTimePass();
    case Mode::Terminating:
      return true;
  }
  return true;
}

// Before a tock: each transition with a deadline counts the tock if it is available now (its
// source entered and stable, its guard true), else starts again from zero.
void MachineStepper::countAvailableDeadlineTransitions(Config& c, int instance) {
  Frame& f = top(c, instance);
  const MachineDef& def = defOf(f);
  bool ignored = false;
  for (const Transition& t : def.transitions) {
    if (t.enabledSlot == kNone) continue;
    bool available = false;
    if (f.mode == Mode::Stable)
      for (int n = f.leaf; n != kNone && !available; n = def.nodes[n].parent) available = n == t.source;
    const int index = static_cast<int>(&t - def.transitions.data());
    if (available) available = enabledConst(c, instance, f, index, ignored);
    // Saturates at the deadline: beyond it only "expired" matters.
    std::int64_t cap = std::max<std::int64_t>(def.clockCap, 1);
    Value d;
    if (available && evalConst(c, instance, *t.deadline, d, ignored))
      cap = std::max<std::int64_t>(1, static_cast<std::int64_t>(d.asDouble()));
    auto& k = top(c, instance).enabledClocks[t.enabledSlot];
    k = available ? std::min<std::int64_t>(k + 1, cap) : 0;
  }
}

void MachineStepper::tock(Config& c, int instance) {
  auto& stack = c.instances[instance];
  bool resettle = false;
  for (std::size_t k = 0; k < stack.size(); ++k) {
    focus_ = static_cast<int>(k);
    Frame& f = stack[k];
    const MachineDef& def = defOf(f);
    if (def.enabledSlots > 0) countAvailableDeadlineTransitions(c, instance);
    for (auto& x : f.clocks) x = std::min<std::int64_t>(x + 1, def.clockCap);
    for (auto& x : f.entryClocks) x = std::min<std::int64_t>(x + 1, std::max<std::int64_t>(def.clockCap, 1));
    for (auto& d : f.deadlines)
      if (d > 1) --d;
    if (f.main.pc != kNoPc && f.main.wait > 0 && --f.main.wait == 0) {
      ++f.main.pc;
      resettle = true;
    }
    for (std::size_t d = 0; d < f.during.size(); ++d) {
      Thread& t = stack[k].during[d];
      if (t.pc != kNoPc && t.wait > 0 && --t.wait == 0) {
        ++t.pc;
        normalizeDuring(c, instance, static_cast<int>(d));
      }
    }
  }
  // Settled only once every frame has seen the tock: a main thread that goes on (and maybe
  // returns from a call, letting its caller go on) must not meet this tock a second time.
  // Settling a settled frame changes nothing; from the last frame back, a return changes no
  // frame before the one being settled but its caller, settled in turn.
  if (resettle)
    for (std::size_t k = stack.size(); k-- > 0;) {
      if (k >= stack.size()) continue;
      focus_ = static_cast<int>(k);
      settle(c, instance);
    }
  focus_ = 0;
}

bool MachineStepper::isEntered(const Config& c, int instance, const Decl* node) const {
  const Frame& f = c.instances[instance].front();
  const MachineDef& def = defOf(f);
  auto it = def.nodeIndex.find(node);
  if (it == def.nodeIndex.end()) return false;
  int target = it->second;
  std::vector<int> path = pathOf(f);
  // Nodes below the one being exited have left already; the leaf being entered has not
  // finished its entry action yet.
  int cut = 0;
  if (f.mode == Mode::Exiting) {
    while (cut < static_cast<int>(path.size()) && path[cut] != f.exiting) ++cut;
  } else if (f.mode == Mode::Action) {
    const Transition& t = def.transitions[f.transition];
    while (cut < static_cast<int>(path.size()) && path[cut] != t.source) ++cut;
    ++cut;
  } else if (f.mode == Mode::Entering) {
    cut = 1;
  }
  for (int i = cut; i < static_cast<int>(path.size()); ++i)
    if (path[i] == target) return def.nodes[target].kind == NodeKind::State ||
                                  def.nodes[target].kind == NodeKind::Final;
  return false;
}

void MachineStepper::describe(const Config& c, int instance, std::vector<MachineConfiguration>& out,
                              const std::string& name) const {
  const auto& stack = c.instances[instance];
  for (std::size_t k = 0; k < stack.size(); ++k) {
    const Frame& f = stack[k];
    const MachineDef& def = defOf(f);
    MachineConfiguration mc;
    mc.name = k == 0 ? name : name + " → " + def.name;
    std::vector<int> path = pathOf(f);
    for (auto it = path.rbegin(); it != path.rend(); ++it) mc.activeStates.push_back(def.nodes[*it].path);
    auto nodeName = [&](int n) { return n == kNone ? std::string("?") : def.nodes[n].path; };
    auto transName = [&](int t) {
      return t == kNone ? std::string("?") : def.transitions[t].decl->name.text;
    };
    switch (f.mode) {
      case Mode::AtPseudo: mc.activity = "at junction " + nodeName(f.leaf); break;
      case Mode::Entering: mc.activity = "entry action of " + nodeName(f.leaf); break;
      case Mode::Stable: mc.activity = "idle"; break;
      case Mode::Exiting: mc.activity = "exit action of " + nodeName(f.exiting) + " (transition " + transName(f.transition) + ")"; break;
      case Mode::Action: mc.activity = "action of transition " + transName(f.transition); break;
      case Mode::Terminating: mc.activity = "final state reached"; break;
      case Mode::Done: mc.activity = "terminated"; break;
      case Mode::Announcing: mc.activity = "entering " + nodeName(f.exiting); break;
    }
    if (f.main.wait > 0) mc.activity += ", waiting " + std::to_string(f.main.wait);
    for (std::size_t i = 0; i < def.variables.size(); ++i)
      mc.variables.emplace_back(def.variables[i]->name.text, toSourceString(f.vars[i]));
    for (std::size_t i = 0; i < def.params.size(); ++i)
      mc.variables.emplace_back(def.params[i]->name.text, toSourceString(f.params[i]));
    for (std::size_t i = 0; i < def.clocks.size(); ++i) {
      std::string v = std::to_string(f.clocks[i]);
      if (f.clocks[i] >= def.clockCap) v = "≥" + v;
      mc.clocks.emplace_back(def.clocks[i]->name.text, v);
    }
    out.push_back(std::move(mc));
  }
}

}  // namespace rc::semantics
