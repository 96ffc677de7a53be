// The execution rules of RoboChart state machines and operations in generated code: the same
// rules as the semantics engine of the robochart tool (src/semantics/machine_step.cpp), for one
// concrete run instead of every possible one. A machine is a stack of frames (the machine,
// then the operations it is running); each frame runs one thing at a time on its main thread
// (entry, exit and transition actions, which run to completion) while the during actions of
// entered states run on their own threads and can be interrupted by any enabled transition.
//
// The structure of a machine (nodes, transitions, instruction lists) is a set of static tables
// the generator writes; what depends on the model's data (guards, assignments, communications)
// is a small set of hooks the generated class implements with switches. No heap is used: the
// generated classes own every array.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <type_traits>

namespace robochart {

inline constexpr int kNone = -1;

// Generated classes compile their transitions (fire_<t>, stepTransition) and a called operation
// makes its first moves before it is pushed. Building with ROBOCHART_INTERPRETED_RULES turns
// both off: the runner's rules alone, one move per step — the reference the tests compare the
// compiled code with.
#ifdef ROBOCHART_INTERPRETED_RULES
inline constexpr bool kCompiledRules = false;
#else
inline constexpr bool kCompiledRules = true;
#endif

enum class NodeKind : std::uint8_t { Initial, Junction, State, Final };
enum class Trigger : std::uint8_t { None, Plain, Input, Output, Sync };
enum class Op : std::uint8_t {
  Assign, Output, Input, CallUndefined, CallDefined, Wait, Reset, JumpIfFalse, Jump,
  DeadlineBegin, DeadlineEnd, End,
};

struct NodeInfo {
  NodeKind kind;
  int parent;          // enclosing composite state, kNone at the top
  int depth;           // 0 for top-level nodes
  int initial;         // a composite's initial node
  int entry, during, exit;  // first instruction of each action, kNone when absent
  int firstOutgoing, outgoingCount;  // range in DefInfo::outgoing
  const char* path;    // "Searching::Exploring", for messages
  // Bit k: the node's ancestor (or itself) at depth k has a during action, so only those
  // during threads can run while the node is the leaf (all bits from depth 63 on).
  std::uint64_t duringMask;
};

// Calls use(k) for each during thread that can run while `node` is the leaf, innermost last;
// stops at the first call that returns true (and returns true).
template <class Use>
inline bool anyDuring(const NodeInfo& node, int maxDepth, Use use) {
  for (std::uint64_t m = node.duringMask; m != 0; m &= m - 1) {
    const int k = __builtin_ctzll(m);
    if (k == 63) {  // (nesting this deep: every thread from depth 63 on)
      for (int j = 63; j < maxDepth; ++j)
        if (use(j)) return true;
      return false;
    }
    if (k >= maxDepth) return false;
    if (use(k)) return true;
  }
  return false;
}

struct TransitionInfo {
  int source, target;
  Trigger trigger;
  bool hasCondition, conditionElse, hasDeadline;
  int firstReset, resetCount;  // range in DefInfo::resets (clock slots)
  int action;                 // first instruction, kNone when absent
  int event;                  // the trigger's event (index in the definition), kNone without
  const char* name;
};

struct InstrInfo {
  Op op;
  int target;  // Jump / JumpIfFalse
  int slot;    // Reset: clock slot; DeadlineBegin/End: deadline slot
  int event;   // Output / Input: the event (index in the definition)
};

struct DefInfo {
  const char* name;
  bool isOperation;
  const NodeInfo* nodes;
  const int* outgoing;
  const TransitionInfo* transitions;
  const int* resets;
  const InstrInfo* code;
  int topInitial;
  int maxDepth;
  int clockCount;
  int deadlineSlots;
  bool hasDuring;
  bool usesSinceEntry;
  std::int64_t clockCap;  // clocks saturate here, as in the semantics
  const char* const* clockNames;
  const bool* clockRequired;  // an operation's clock that is its caller's clock of that name
  const int* eventSync;       // per event: its synchronous connection, kNone when it has none
  bool hasWait;               // some block has a wait
};

enum class Mode : std::uint8_t { AtPseudo, Entering, Stable, Exiting, Action, Terminating, Done };

struct Thread {
  int pc = kNone;
  std::int64_t wait = 0;  // remaining time units of a wait(n) at pc
};

// What a run reports: missed deadlines, livelocks, errors. The generated main prints them.
class Reporter {
 public:
  virtual ~Reporter() = default;
  virtual void report(const char* machine, const char* what, const char* where) = 0;
};

// One frame: a machine or an operation definition, with the hooks the generator implements.
// The generated classes are `final`, and the runner reaches every frame as its own class (see
// MachineRunner): the hooks are virtual only for a frame it would not know. A generated class
// also gives the runner its tables as `kInfo`, its arrays (friend) and `takeTransition`.
class Behaviour {
 public:
  Behaviour(const DefInfo& info, Thread* during, std::int64_t* deadlines, std::int64_t* clocks,
            std::int64_t* entryClocks)
      : info_(info), during_(during), deadlines_(deadlines), clocks_(clocks), entryClocks_(entryClocks) {}
  virtual ~Behaviour() = default;
  Behaviour(const Behaviour&) = delete;
  Behaviour& operator=(const Behaviour&) = delete;

  const DefInfo& info() const { return info_; }

  // Hooks (generated). Guards and amounts read only; communicate() and trigger() do the
  // communication (and record it) only when it can happen now and report whether it did.
  virtual void resetVariables() = 0;           // defaults, then initialisers in order
  virtual bool guard(int transition) = 0;      // the transition's condition
  virtual std::int64_t deadlineOf(int transition) = 0;
  virtual bool trigger(int transition) = 0;    // takes the trigger's communication
  virtual bool assign(int pc) = 0;             // Assign; false: the value is outside the variable's type
  virtual bool test(int pc) = 0;               // JumpIfFalse's condition
  virtual std::int64_t amount(int pc) = 0;     // Wait / DeadlineBegin
  virtual bool communicate(int pc) = 0;        // Output / Input / CallUndefined
  virtual Behaviour* call(int pc) = 0;         // CallDefined: the operation, parameters set
  // Synchronous connections: store the value a peer gave to transition `index` (kind 0) or the
  // input instruction at `index` (kind 1); compute the value this machine gives.
  virtual void deliver(int /*kind*/, int /*index*/, const void* /*value*/) {}
  virtual void outputValue(int /*kind*/, int /*index*/, void* /*out*/) {}

  // since(C) for clock slot `slot`; an operation's required clock is its caller's.
  std::int64_t since(int slot) const {
    const Behaviour* owner = this;
    while (owner->below_ && owner->info_.clockRequired[slot]) {
      const Behaviour* b = owner->below_;
      int found = kNone;
      for (int i = 0; i < b->info_.clockCount; ++i)
        if (std::strcmp(b->info_.clockNames[i], owner->info_.clockNames[slot]) == 0) found = i;
      if (found == kNone) break;
      owner = b;
      slot = found;
    }
    return owner->clocks_[slot];
  }
  std::int64_t sinceEntry(int depth) const { return info_.usesSinceEntry ? entryClocks_[depth] : 0; }

  // Is `f` this frame or one it was called from (its caller, that one's caller, …)? For a frame
  // on its runner's stack, that is the stack from here down (`below_` is set when a frame starts).
  bool runsAtOrBelow(const Behaviour& f) const {
    for (const Behaviour* b = this; b; b = b->below_)
      if (b == &f) return true;
    return false;
  }

 private:
  template <class>
  friend class MachineRunner;
  friend struct FrameRules;
  void resetClock(int slot) {
    Behaviour* owner = this;
    while (owner->below_ && owner->info_.clockRequired[slot]) {
      Behaviour* b = owner->below_;
      int found = kNone;
      for (int i = 0; i < b->info_.clockCount; ++i)
        if (std::strcmp(b->info_.clockNames[i], owner->info_.clockNames[slot]) == 0) found = i;
      if (found == kNone) break;
      owner = b;
      slot = found;
    }
    owner->clocks_[slot] = 0;
  }

  const DefInfo& info_;
  Thread* during_;
  std::int64_t* deadlines_;
  std::int64_t* clocks_;
  std::int64_t* entryClocks_;
  Behaviour* below_ = nullptr;  // the frame that called this operation

 protected:
  // The frame's position, read and set by the runner and by a generated class's compiled
  // transitions (fire_<t>, which follow the same rules as MachineRunner::fire and settle).
  int leaf_ = kNone;
  Mode mode_ = Mode::AtPseudo;
  int transition_ = kNone;
  int exiting_ = kNone;
  int enterDepth_ = 0;
  int caller_ = -1;  // the during thread (depth) of the frame below that called, or -1 (main)
  bool transitionDeadlineReported_ = false;
  Thread main_;
};

// The rules that change one frame only (no other frame, no reporter): shared by the runner and
// the compiled transitions of generated classes, so both move a frame the same way. For a
// generated class F the tables are its constexpr `kInfo`.
struct FrameRules {
  template <class F>
  static const DefInfo& def(const F& f) {
    if constexpr (std::is_same_v<F, Behaviour>) return f.info_;
    else return F::kInfo;
  }

  static void resetClock(Behaviour& f, int slot) { f.resetClock(slot); }

  // A lean compiled transition (machine_emit's `lean_`) writes the frame's position only where it
  // hands over or ends, so it must start where the rules have none pending: a stable frame or a
  // pseudo-state, with no block running. Checked in debug builds (the tests build generated code so).
  template <class F>
  static void checkFireStart([[maybe_unused]] const F& f) {
#ifndef NDEBUG
    if ((f.mode_ != Mode::Stable && f.mode_ != Mode::AtPseudo) || f.main_.pc != kNone || f.main_.wait != 0 ||
        f.transition_ != kNone || f.exiting_ != kNone)
      std::abort();
#endif
  }

  // Transition t starts (its trigger taken): clock resets, the during actions of the source and
  // below stop, deadlines end, the frame exits its leaf. The caller then runs the exit actions.
  template <class F>
  static void beginFire(F& f, int t) {
    const DefInfo& d = def(f);
    const TransitionInfo& tr = d.transitions[t];
    for (int i = 0; i < tr.resetCount; ++i) {
      const int slot = d.resets[tr.firstReset + i];
      if (d.clockRequired[slot]) f.resetClock(slot);
      else f.clocks_[slot] = 0;  // the frame's own clock (always, in a machine)
    }
    const int sourceDepth = d.nodes[tr.source].depth;
    if (d.hasDuring)
      for (int k = sourceDepth; k < d.maxDepth; ++k) f.during_[k] = Thread{};
    for (int s = 0; s < d.deadlineSlots; ++s) f.deadlines_[s] = 0;
    const int targetDepth = d.nodes[tr.target].depth;
    f.enterDepth_ = f.mode_ == Mode::Stable ? targetDepth : std::min(f.enterDepth_, targetDepth);
    f.mode_ = Mode::Exiting;
    f.transition_ = t;
    f.exiting_ = f.leaf_;
    f.main_ = Thread{};
  }

  template <class F>
  static void becomeStable(F& f) {
    const DefInfo& d = def(f);
    f.mode_ = Mode::Stable;
    f.main_ = Thread{};
    f.transition_ = kNone;
    f.exiting_ = kNone;
    f.transitionDeadlineReported_ = false;
    if (d.hasDuring)
      for (int n = f.leaf_; n != kNone; n = d.nodes[n].parent)
        if (d.nodes[n].depth >= f.enterDepth_) f.during_[d.nodes[n].depth] = Thread{d.nodes[n].during, 0};
    // A composite state counts sinceEntry from when its inner state has been entered too.
    if (d.usesSinceEntry)
      for (int n = f.leaf_; n != kNone; n = d.nodes[n].parent)
        if (d.nodes[n].depth >= f.enterDepth_) f.entryClocks_[d.nodes[n].depth] = 0;
    f.enterDepth_ = 0;
  }

  template <class F>
  static void enterTarget(F& f, int t) {
    const DefInfo& d = def(f);
    const TransitionInfo& tr = d.transitions[t];
    f.leaf_ = tr.target;
    f.transition_ = kNone;
    f.exiting_ = kNone;
    f.main_ = Thread{};
    const NodeInfo& n = d.nodes[tr.target];
    switch (n.kind) {
      case NodeKind::Junction:
      case NodeKind::Initial:
        f.mode_ = Mode::AtPseudo;
        break;
      case NodeKind::State:
        f.mode_ = Mode::Entering;
        f.main_.pc = n.entry;
        break;
      case NodeKind::Final:
        if (d.usesSinceEntry) f.entryClocks_[n.depth] = 0;
        if (n.parent == kNone) {
          f.mode_ = Mode::Terminating;
          f.enterDepth_ = 0;
        } else {
          becomeStable(f);
        }
        break;
    }
  }

  // The code block on the main thread has finished: the next phase.
  template <class F>
  static void blockEnd(F& f) {
    const DefInfo& d = def(f);
    f.main_ = Thread{};
    switch (f.mode_) {
      case Mode::Entering: {
        const NodeInfo& n = d.nodes[f.leaf_];
        if (n.initial != kNone) {
          f.leaf_ = n.initial;
          f.mode_ = Mode::AtPseudo;
        } else {
          becomeStable(f);
        }
        break;
      }
      case Mode::Exiting: {
        const TransitionInfo& tr = d.transitions[f.transition_];
        if (f.exiting_ == tr.source) {
          f.mode_ = Mode::Action;
          f.exiting_ = kNone;
          f.main_.pc = tr.action;
        } else {
          f.exiting_ = d.nodes[f.exiting_].parent;
          f.main_.pc = d.nodes[f.exiting_].exit;
        }
        break;
      }
      case Mode::Action:
        enterTarget(f, f.transition_);
        break;
      default:
        break;
    }
  }

  // A during thread whose next instruction is an End or a started wait needs no move.
  template <class F>
  static void normalizeDuring(F& f, int k) {
    const DefInfo& d = def(f);
    for (int guard = 0; guard < 1000; ++guard) {
      Thread& t = f.during_[k];
      if (t.pc == kNone) return;
      const InstrInfo& in = d.code[t.pc];
      if (in.op == Op::End) {
        t = Thread{};
        return;
      }
      if (in.op != Op::Wait || t.wait > 0) return;
      std::int64_t n = f.amount(t.pc);
      if (n > 0) {
        t.wait = n;
        return;
      }
      ++t.pc;
    }
  }
};

// The side of a machine instance a peer on a synchronous connection completes (machine_emit's
// `ch_.runner[k]`): whatever the peer's machine class is.
class SyncPeer {
 public:
  // Synchronous connection `conn`: a peer gives `value` (offerInput) or wants one (takeOutput).
  // When this machine is ready for it now, the communication happens on both sides at once (one
  // hidden step of the semantics) and this machine moves on; otherwise false.
  virtual bool offerInput(int conn, const void* value) = 0;
  virtual bool takeOutput(int conn, void* value) = 0;
  // The value takeOutput would give now, without moving (a receiver's condition on it decides).
  virtual bool peekOutput(int conn, void* value) = 0;

 protected:
  ~SyncPeer() = default;
};

// Does generated frame class F write out its stable step for runner R (directStep)?
template <class F, class R, class = void>
struct HasDirectStep : std::false_type {};
template <class F, class R>
struct HasDirectStep<F, R, std::void_t<decltype(std::declval<F&>().directStep(std::declval<R&>()))>> : std::true_type {};

// Runs one machine instance: its frame stack, and the moves it makes on its own. `Instance` is
// the generated holder of the instance's frames: `machine` (the machine's frame) and
// `withFrame(f, use)`, which calls use(frame) with the frame as its own generated class.
//
// Why a template: the rules below are written once for a frame type F, and F is the frame's
// generated class: its tables are the constexpr `kInfo` (table fields are constants, no pointer
// chasing), its hooks direct calls the compiler can inline (the classes are final), and a state's
// transition scan is written out per state (takeTransition). F = Behaviour (a frame withFrame
// does not know) reads `info_` and calls through the virtual table. The rules themselves are
// unchanged: they mirror src/semantics/machine_step.cpp.
// The frames of one machine's stack: the machine's and up to 16 operations' (the semantics
// allows operation calls 16 deep). An operation that can call itself has this many frames, so
// that a call always finds one that is not running (the call nested too deep too: the runner
// reports it without starting the frame).
inline constexpr int kRecursiveFrames = 17;

// The frame a call of a recursive operation uses: the first of its frames that is not running at
// or below the calling frame `caller` (the top of the stack).
template <class F, std::size_t N>
F& freeFrame(F (&frames)[N], const Behaviour& caller) {
  for (F& f : frames)
    if (!caller.runsAtOrBelow(f)) return f;
  return frames[N - 1];  // (not reached: N is one more than the operation frames a stack holds)
}

template <class Instance>
class MachineRunner final : public SyncPeer {
 public:
  static constexpr int kMaxFrames = kRecursiveFrames;  // the semantics allows operation calls 16 deep

  MachineRunner(const char* name, Instance& instance, Reporter& reporter)
      : name_(name), instance_(instance), reporter_(reporter) {}

  const char* name() const { return name_; }
  Instance& instance() { return instance_; }

  void start() {
    size_ = 0;
    push(instance_.machine, -1);
  }

  // Makes the first move possible now (innermost source first, transitions in declaration
  // order, then during actions; see docs/codegen-library.md) and settles; false when the
  // machine can do nothing more without new input or time passing.
  [[gnu::always_inline]] bool step() {
    if (failed_) return false;
    if (size_ == 1) {  // no operation running: nothing to interrupt
      // A generated machine without synchronous events has its stable step written out per
      // state (directStep); it calls the rules below for everything else.
      if constexpr (kCompiledRules && HasDirectStep<decltype(instance_.machine), MachineRunner>::value)
        return instance_.machine.directStep(*this);
      return stepFrame(instance_.machine);
    }
    if (onTop([&](auto& f) { return stepFrame(f); })) return true;
    // Transitions of the frames below an operation called from a during action interrupt it.
    for (int k = size_ - 1; k >= 1; --k) {
      const bool calledFromDuring = stack_[k]->caller_ >= 0;
      Behaviour& g = *stack_[k - 1];
      if (!calledFromDuring || g.mode_ != Mode::Stable) continue;
      if (asFrame(g, [&](auto& gf) { return interruptOperations(gf, k); })) return true;
    }
    return false;
  }

  // For a generated directStep: the rules' step of the frame (any mode), their settle after a
  // compiled transition that handed over, and a move of during thread k.
  template <class F>
  bool rulesStep(F& f) { return stepFrame(f); }
  void settleNow() { settle(); }
  template <class F>
  bool duringStep(F& f, int k) { return duringMove(f, k); }
  // During thread k of frame f is at a call of operation op (its parameters set): the call, as
  // duringMove makes it.
  template <class F, class Op>
  void duringCall(F& f, int k, Op& op) {
    if (callOperation(op, k)) {
      ++f.during_[k].pc;  // it returned at once
      normalizeDuring(f, k);
    }
  }

  bool offerInput(int conn, const void* value) override { return syncMove(conn, const_cast<void*>(value), true, true); }
  bool takeOutput(int conn, void* value) override { return syncMove(conn, value, false, true); }
  bool peekOutput(int conn, void* value) override { return syncMove(conn, value, false, false); }

  // Is the machine waiting at its top-level final state (ready to terminate)?
  // (With one frame the top is the machine's own, whose class the runner knows.)
  bool terminating() const { return size_ == 1 && instance_.machine.mode_ == Mode::Terminating; }
  void finish() { top().mode_ = Mode::Done; }
  bool done() const { return size_ == 1 && instance_.machine.mode_ == Mode::Done; }
  // Stopped by a report (blocked, operations nested too deep, an action that never ends).
  bool failed() const { return failed_; }

  // Can one time unit pass? Reports (once) a deadline that has expired: time would have to
  // stop there (a timelock of the model), which real time cannot do.
  bool canTock() {
    bool ok = true;
    if (size_ == 1) {  // no operation running
      expireDeadlines(instance_.machine, ok);
      return canTockAtTop(instance_.machine, ok);
    }
    forEachFrame([&](auto& f) { expireDeadlines(f, ok); });
    return onTop([&](auto& f) { return canTockAtTop(f, ok); });
  }

  // A statement deadline of frame f that ends now is reported once (ok becomes false).
  template <class F>
  void expireDeadlines(F& f, bool& ok) {
    for (int s = 0; s < def(f).deadlineSlots; ++s)
      if (f.deadlines_[s] == 1) {
        reporter_.report(name_, "missed deadline", where(f));
        f.deadlines_[s] = 0;
        ok = false;
      }
  }

  // One time unit passes: clocks, deadlines and waits advance.
  void tock() {
    if (size_ == 1) {
      auto& f = instance_.machine;
      advanceClocks(f);
      if (advanceWaits(f)) settle();
      return;
    }
    forEachFrame([&](auto& f) { advanceClocks(f); });
    if (onTop([&](auto& f) { return advanceWaits(f); })) settle();
  }

  // For messages and monitoring: the active state path of the machine's own frame.
  const char* activeState() const {
    const Behaviour& f = *stack_[0];
    return f.leaf_ == kNone ? "" : f.info_.nodes[f.leaf_].path;
  }

 private:
  // Calls `use` with the frame as its own generated class.
  template <class Use>
  decltype(auto) asFrame(Behaviour& f, Use use) {
    return instance_.withFrame(f, use);
  }
  // The top frame; most of the time it is the machine's own (no operation running).
  template <class Use>
  decltype(auto) onTop(Use use) {
    if (size_ == 1) return use(instance_.machine);
    return asFrame(top(), use);
  }
  // Every frame, bottom (the machine) first.
  template <class Use>
  void forEachFrame(Use use) {
    if (size_ == 0) return;
    use(instance_.machine);  // stack_[0]
    for (int k = 1; k < size_; ++k) asFrame(*stack_[k], use);
  }

  // The frame's tables: compile-time constants for a generated class (its `kInfo`).
  template <class F>
  static const DefInfo& def(const F& f) { return FrameRules::def(f); }

  // The first transition of stable frame f's leaf, then of its ancestors (declaration order
  // within a node), that is enabled and whose trigger's communication has happened; it is not
  // fired yet. A generated class has this scan written out per state (takeTransition).
  // At a pseudo-state, only the ancestors above `enteredDepth` (already entered) count.
  template <class F>
  int takeTransition(F& f, int enteredDepth) {
    if constexpr (!std::is_same_v<F, Behaviour>) {
      return f.takeTransition(f.leaf_, enteredDepth);
    } else {
      const DefInfo& d = def(f);
      for (int n = f.leaf_; n != kNone; n = d.nodes[n].parent) {
        if (n != f.leaf_ && d.nodes[n].depth >= enteredDepth) continue;
        const NodeInfo& node = d.nodes[n];
        for (int i = 0; i < node.outgoingCount; ++i) {
          int t = d.outgoing[node.firstOutgoing + i];
          if (enabled(f, t) && takesTrigger(f, t)) return t;
        }
      }
      return kNone;
    }
  }
  template <class F>
  int takeStableTransition(F& f) {
    return takeTransition(f, kAllDepths);
  }
  static constexpr int kAllDepths = 1 << 30;

  Behaviour& top() { return *stack_[size_ - 1]; }
  const Behaviour& top() const { return *stack_[size_ - 1]; }

  const char* where(const Behaviour& f) const {
    return f.leaf_ == kNone ? f.info_.name : f.info_.nodes[f.leaf_].path;
  }

  template <class F>
  [[gnu::always_inline]] bool stepFrame(F& f) {
    const DefInfo& d = def(f);
    switch (f.mode_) {
      case Mode::AtPseudo:
        return takeAndFire(f, f.enterDepth_);
      case Mode::Stable: {
        const int r = stepStable(f);
        if (r == 1) return true;
        return r == 3 && anyDuring(d.nodes[f.leaf_], d.maxDepth, [&](int k) { return duringMove(f, k); });
      }
      case Mode::Entering:
      case Mode::Exiting:
      case Mode::Action:
        return mainMove(f);
      case Mode::Terminating:
      case Mode::Done:
        return false;
    }
    return false;
  }

  // Frame g (at index k - 1) is stable below an operation its during action called: its
  // transitions abandon the operations above it.
  template <class F>
  bool interruptOperations(F& g, int k) {
    const int t = takeStableTransition(g);
    if (t == kNone) return false;
    size_ = k;  // abandon the operations above g
    fire(g, t);
    return true;
  }

  // takeTransition, then fire what it took; false when nothing was enabled. A generated class
  // does both in one switch (stepTransition: 0 nothing, 1 fired and settled, 2 fired and the
  // rules must settle it).
  template <class F>
  [[gnu::always_inline]] bool takeAndFire(F& f, int enteredDepth) {
    if constexpr (kCompiledRules && !std::is_same_v<F, Behaviour>) {  // a generated class
      if (exchanging_ == 0) {
        const int r = f.stepTransition(enteredDepth);
        if (r == 2) settle();
        return r == 1 || r == 2;
      }
    }
    return takeAndFireInterpreted(f, enteredDepth);
  }
  // A stable frame takes its first transition: 1 when one fired, 0 when none did and no during
  // thread can move, 3 when none did and one may (the generated stepTransition knows per leaf).
  template <class F>
  [[gnu::always_inline]] int stepStable(F& f) {
    if constexpr (kCompiledRules && !std::is_same_v<F, Behaviour>) {  // a generated class
      if (exchanging_ == 0) {
        const int r = f.stepTransition(kAllDepths);
        if (r == 2) settle();
        return r == 2 ? 1 : r;
      }
    }
    if (takeAndFireInterpreted(f, kAllDepths)) return 1;
    return def(f).hasDuring ? 3 : 0;
  }
  // (out of line: the compiled path above stays small enough to inline)
  template <class F>
  [[gnu::noinline]] bool takeAndFireInterpreted(F& f, int enteredDepth) {
    const int t = takeTransition(f, enteredDepth);
    if (t == kNone) return false;
    fire(f, t);
    return true;
  }

  template <class F>
  bool canTockAtTop(F& f, bool ok) {
    const DefInfo& d = def(f);
    switch (f.mode_) {
      case Mode::Done:
        return ok;
      case Mode::Entering:
      case Mode::Exiting:
      case Mode::Action: {
        if (f.main_.pc == kNone) return false;
        Op op = d.code[f.main_.pc].op;
        if (op == Op::Output || op == Op::Input) return ok;
        if (op == Op::Wait) return ok && f.main_.wait > 0;
        return false;
      }
      case Mode::Stable: {
        if (d.hasDuring && anyDuring(d.nodes[f.leaf_], d.maxDepth, [&](int k) {
              const Thread& t = f.during_[k];
              if (t.pc == kNone) return false;
              Op op = d.code[t.pc].op;
              return op == Op::CallUndefined || (op == Op::Wait && t.wait == 0);
            }))
          return false;
        if (!d.usesSinceEntry || f.transitionDeadlineReported_) return ok;
        for (int n = f.leaf_; n != kNone; n = d.nodes[n].parent) {
          const NodeInfo& node = d.nodes[n];
          for (int i = 0; i < node.outgoingCount; ++i) {
            int t = d.outgoing[node.firstOutgoing + i];
            if (!d.transitions[t].hasDeadline) continue;
            if (enabled(f, t) && f.entryClocks_[d.nodes[d.transitions[t].source].depth] >= f.deadlineOf(t)) {
              reporter_.report(name_, "missed transition deadline", d.transitions[t].name);
              f.transitionDeadlineReported_ = true;
              ok = false;
            }
          }
        }
        return ok;
      }
      case Mode::AtPseudo:
      case Mode::Terminating:
        return ok;
    }
    return ok;
  }

  template <class F>
  void advanceClocks(F& f) {
    const DefInfo& d = def(f);
    for (int c = 0; c < d.clockCount; ++c) f.clocks_[c] = std::min<std::int64_t>(f.clocks_[c] + 1, d.clockCap);
    if (d.usesSinceEntry)
      for (int c = 0; c < d.maxDepth; ++c)
        f.entryClocks_[c] = std::min<std::int64_t>(f.entryClocks_[c] + 1, std::max<std::int64_t>(d.clockCap, 1));
    for (int s = 0; s < d.deadlineSlots; ++s)
      if (f.deadlines_[s] > 1) --f.deadlines_[s];
  }

  // The waits of the top frame advance; true when its main thread must settle again.
  template <class F>
  bool advanceWaits(F& f) {
    const DefInfo& d = def(f);
    if (!d.hasWait) return false;
    bool resettle = false;
    if (f.main_.pc != kNone && f.main_.wait > 0 && --f.main_.wait == 0) {
      ++f.main_.pc;
      resettle = true;
    }
    if (d.hasDuring)
      for (int k = 0; k < d.maxDepth; ++k) {
        Thread& t = f.during_[k];
        if (t.pc != kNone && t.wait > 0 && --t.wait == 0) {
          ++t.pc;
          normalizeDuring(f, k);
        }
      }
    return resettle;
  }

  void push(Behaviour& f, int caller) {
    if (size_ == kMaxFrames) {
      reporter_.report(name_, "operation calls nest too deep", f.info_.name);
      failed_ = true;
      return;
    }
    prepare(f, caller);
    stack_[size_++] = &f;
    settle();
  }

  // Frame f starts: at its initial junction, clocks at zero, variables reset; called by the
  // current top frame (its main thread when caller < 0, else its during thread `caller`). F is
  // the frame's generated class when known (its tables constants), else Behaviour.
  template <class F>
  void prepare(F& f, int caller) {
    const DefInfo& d = def(f);
    Behaviour& b = f;  // (an operation class has its own caller_, a pointer to its caller's frame)
    b.below_ = size_ > 0 ? stack_[size_ - 1] : nullptr;
    b.caller_ = caller;
    f.leaf_ = d.topInitial;
    f.mode_ = Mode::AtPseudo;
    f.transition_ = kNone;
    f.exiting_ = kNone;
    f.enterDepth_ = 0;
    f.main_ = Thread{};
    f.transitionDeadlineReported_ = false;
    if (d.hasDuring)
      for (int k = 0; k < d.maxDepth; ++k) f.during_[k] = Thread{};
    for (int s = 0; s < d.deadlineSlots; ++s) f.deadlines_[s] = 0;
    for (int c = 0; c < d.clockCount; ++c) f.clocks_[c] = 0;
    if (d.usesSinceEntry)
      for (int k = 0; k < d.maxDepth; ++k) f.entryClocks_[k] = 0;
    if constexpr (std::is_same_v<F, Behaviour>) asFrame(f, [](auto& g) { g.resetVariables(); });
    else f.resetVariables();
  }

  // Calls operation op (its parameters set by call()) from the top frame. The operation first
  // takes its transitions between pseudo-states at once, before it is on the stack: they are moves
  // of what would be the top frame, which the rules take next anyway (the frames below interrupt
  // only an operation that cannot move), and most operations return within them. True when it
  // has returned (the caller moves past the call); otherwise it is pushed as it stands and
  // settled, and the rules go on with it on top. Bounded: a loop of junctions is pushed and
  // reaches the caller's step count (a livelock report) as before.
  // Op is the operation's generated class when the caller knows it (a generated directStep),
  // else Behaviour.
  template <class Op>
  bool callOperation(Op& op, int caller) {
    if (!kCompiledRules || exchanging_ > 0 || size_ == kMaxFrames) {
      push(op, caller);  // (reports a nesting too deep)
      return false;
    }
    prepare(op, caller);
    for (int n = 0; n < kCalledMoves; ++n) {
      int r = 0;
      if constexpr (std::is_same_v<Op, Behaviour>)
        r = asFrame(op, [&](auto& g) {
          if constexpr (std::is_same_v<std::decay_t<decltype(g)>, Behaviour>) return 0;  // not a generated frame
          else return g.mode_ == Mode::AtPseudo ? g.stepTransition(g.enterDepth_) : 0;
        });
      else
        r = op.mode_ == Mode::AtPseudo ? op.stepTransition(op.enterDepth_) : 0;
      if (r == 0) break;
      if (r == 2) {
        if (op.mode_ == Mode::Terminating) return true;  // returned
        break;  // handed over inside a block: the rules go on from there
      }
    }
    stack_[size_++] = &op;
    settle();
    return false;
  }
  static constexpr int kCalledMoves = 64;



  template <class F>
  bool enabled(F& f, int t) {
    const DefInfo& d = def(f);
    const TransitionInfo& tr = d.transitions[t];
    if (tr.conditionElse) {
      const NodeInfo& src = d.nodes[tr.source];
      for (int i = 0; i < src.outgoingCount; ++i) {
        int u = d.outgoing[src.firstOutgoing + i];
        if (u == t || d.transitions[u].conditionElse) continue;
        if (enabled(f, u)) return false;
      }
      return true;
    }
    return !tr.hasCondition || f.guard(t);
  }

  // A transition without a trigger needs no communication (the generated trigger() says true).
  template <class F>
  bool takesTrigger(F& f, int t) {
    return def(f).transitions[t].trigger == Trigger::None || f.trigger(t);
  }

  template <class F>
  void becomeStable(F& f) { FrameRules::becomeStable(f); }

  template <class F>
  void enterTarget(F& f, int t) { FrameRules::enterTarget(f, t); }

  template <class F>
  void blockEnd(F& f) { FrameRules::blockEnd(f); }

  // Takes transition t of frame f, the top frame.
  template <class F>
  void fire(F& f, int t) {
    // A generated class has each transition compiled (fire_<t>): it runs the exit actions,
    // the transition's action and the target's entry as straight-line code and stops where
    // the rules below would stop (or hands over, at an instruction it does not compile); the
    // rules then go on from the position it set.
    if constexpr (kCompiledRules && !std::is_same_v<F, Behaviour>) {  // a generated class
      if (exchanging_ == 0) {
        if (!f.fireCompiled(t)) settle();
        return;
      }
    }
    fireInterpreted(f, t);
  }
  template <class F>
  [[gnu::noinline]] void fireInterpreted(F& f, int t) {
    FrameRules::beginFire(f, t);
    f.main_ = Thread{def(f).nodes[f.leaf_].exit, 0};
    settle();
  }

  // Runs one instruction that needs nobody else; false when it blocks (an assignment of a value
  // outside the variable's type, in exact mode): the model stops there, and so does the machine.
  template <class F>
  bool execSilent(F& f, Thread& thread) {
    const InstrInfo& in = def(f).code[thread.pc];
    switch (in.op) {
      case Op::Assign:
        if (!f.assign(thread.pc)) {
          reporter_.report(name_, "blocked: a value outside its variable's type (the model stops here)", where(f));
          failed_ = true;
          return false;
        }
        ++thread.pc;
        return true;
      case Op::JumpIfFalse:
        thread.pc = f.test(thread.pc) ? thread.pc + 1 : in.target;
        return true;
      case Op::Jump:
        thread.pc = in.target;
        return true;
      case Op::Reset:
        f.resetClock(in.slot);
        ++thread.pc;
        return true;
      case Op::DeadlineBegin:
        f.deadlines_[in.slot] = std::max<std::int64_t>(0, f.amount(thread.pc)) + 1;
        ++thread.pc;
        return true;
      case Op::DeadlineEnd:
        f.deadlines_[in.slot] = 0;
        ++thread.pc;
        return true;
      default:
        ++thread.pc;
        return true;
    }
  }

  // Runs every deterministic internal step of the top frame's main thread.
  void settle() {
    int steps = 0;
    while (steps < kSettleSteps)
      if (!onTop([&](auto& f) { return settleFrame(f, steps); })) return;
    reporter_.report(name_, "an action does not finish (more than 100000 internal steps)", where(top()));
    failed_ = true;
  }

  static constexpr int kSettleSteps = 100000;

  // settle() while f stays the top frame, one internal step per turn of the loop (at most
  // kSettleSteps in all); true when another frame is on top now (an operation returned) or the
  // steps ran out, false when settled.
  template <class F>
  bool settleFrame(F& f, int& steps) {
    const DefInfo& d = def(f);
    while (steps < kSettleSteps) {
      ++steps;
      switch (f.mode_) {
        case Mode::Stable:
          if (d.hasDuring) anyDuring(d.nodes[f.leaf_], d.maxDepth, [&](int k) { normalizeDuring(f, k); return false; });
          return false;
        case Mode::AtPseudo:
        case Mode::Done:
          return false;
        case Mode::Terminating:
          if (size_ > 1) {  // an operation returns to its caller
            int caller = static_cast<Behaviour&>(f).caller_;  // (an operation class has its own caller_)
            --size_;
            if (caller < 0) ++top().main_.pc;
            else ++top().during_[caller].pc;
            return true;
          }
          if (d.isOperation) f.mode_ = Mode::Done;
          return false;
        default:
          break;
      }
      if (f.main_.pc == kNone) {
        blockEnd(f);
        continue;
      }
      const InstrInfo& in = d.code[f.main_.pc];
      switch (in.op) {
        case Op::End:
          blockEnd(f);
          continue;
        case Op::Output:
        case Op::Input:
        case Op::CallUndefined:
          return false;
        case Op::Wait: {
          if (f.main_.wait > 0) return false;
          std::int64_t n = f.amount(f.main_.pc);
          if (n <= 0) {
            ++f.main_.pc;
            continue;
          }
          f.main_.wait = n;
          return false;
        }
        case Op::CallDefined:
          if (Behaviour* op = f.call(f.main_.pc))
            if (callOperation(*op, -1)) {
              ++f.main_.pc;  // it returned at once
              continue;
            }
          return false;
        default:
          if (!execSilent(f, f.main_)) return false;
          continue;
      }
    }
    return true;
  }

  // A peer completes a synchronous communication with this machine, from inside its own move.
  // While it does, this machine moves by the interpreted rules only (`exchanging_`): they stop
  // at the next communication, where compiled code would try it at once — and a communication
  // back to the peer, which is in the middle of its move, must wait for that move to end.
  bool syncMove(int conn, void* value, bool input, bool commit) {
    ++exchanging_;
    const bool moved = onTop([&](auto& f) { return syncMoveOf(f, conn, value, input, commit); });
    --exchanging_;
    return moved;
  }

  template <class F>
  bool syncMoveOf(F& f, int conn, void* value, bool input, bool commit) {
    const DefInfo& d = def(f);
    const Op op = input ? Op::Input : Op::Output;
    auto matches = [&](int pc) {
      return pc != kNone && d.code[pc].op == op && d.code[pc].event != kNone && d.eventSync[d.code[pc].event] == conn;
    };
    auto exchange = [&](int kind, int index) {
      if (input) f.deliver(kind, index, value);
      else f.outputValue(kind, index, value);
    };
    if ((f.mode_ == Mode::Entering || f.mode_ == Mode::Exiting || f.mode_ == Mode::Action) && matches(f.main_.pc)) {
      exchange(1, f.main_.pc);
      if (!commit) return true;
      ++f.main_.pc;
      settle();
      return true;
    }
    if (f.mode_ != Mode::Stable) return false;
    for (int n = f.leaf_; n != kNone; n = d.nodes[n].parent) {
      const NodeInfo& node = d.nodes[n];
      for (int i = 0; i < node.outgoingCount; ++i) {
        int t = d.outgoing[node.firstOutgoing + i];
        const TransitionInfo& tr = d.transitions[t];
        const bool kindOk = input ? (tr.trigger == Trigger::Input || tr.trigger == Trigger::Plain) : tr.trigger == Trigger::Output;
        if (!kindOk || tr.event == kNone || d.eventSync[tr.event] != conn || !enabled(f, t)) continue;
        exchange(0, t);
        if (!commit) return true;
        fire(f, t);
        return true;
      }
    }
    if (d.hasDuring)
      for (int k = 0; k < d.maxDepth; ++k)
        if (matches(f.during_[k].pc)) {
          exchange(1, f.during_[k].pc);
          if (!commit) return true;
          ++f.during_[k].pc;
          normalizeDuring(f, k);
          return true;
        }
    return false;
  }

  template <class F>
  bool mainMove(F& f) {
    if (f.main_.pc == kNone) return false;
    Op op = def(f).code[f.main_.pc].op;
    if (op != Op::Output && op != Op::Input && op != Op::CallUndefined) return false;
    if (!f.communicate(f.main_.pc)) return false;
    ++f.main_.pc;
    settle();
    return true;
  }

  template <class F>
  void normalizeDuring(F& f, int k) { FrameRules::normalizeDuring(f, k); }

  template <class F>
  bool duringMove(F& f, int k) {
    Thread& t = f.during_[k];
    if (t.pc == kNone) return false;
    const InstrInfo& in = def(f).code[t.pc];
    switch (in.op) {
      case Op::Output:
      case Op::Input:
      case Op::CallUndefined:
        if (!f.communicate(t.pc)) return false;
        ++t.pc;
        normalizeDuring(f, k);
        return true;
      case Op::CallDefined:
        if (Behaviour* op = f.call(t.pc)) duringCall(f, k, *op);
        return true;
      case Op::Wait:
      case Op::End:
        return false;
      default:
        if (!execSilent(f, t)) return false;
        normalizeDuring(f, k);
        return true;
    }
  }

  const char* name_;
  Instance& instance_;
  Reporter& reporter_;
  Behaviour* stack_[kMaxFrames] = {};
  int size_ = 0;
  bool failed_ = false;
  int exchanging_ = 0;  // inside syncMove (a peer's move)
};

}  // namespace robochart
