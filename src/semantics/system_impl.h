// The RoboChart system's class, shared by the files that implement it: system.cpp (the
// interpreter's path and everything else) and system_cached.cpp (successors from memoised
// local moves). Private to the semantics library.
#pragma once

#include <set>
#include <unordered_map>

#include <algorithm>
#include <span>

#include "semantics/local_moves.h"
#include "semantics/machine_step.h"
#include "semantics/serialised_calls.h"
#include "semantics/system.h"
#include "semantics/system_build.h"

namespace rc::semantics::detail {

inline constexpr char kTerminatedState[] = "\xFF";

class System final : public RoboChartSystem {
 public:
  System(const ast::Decl& element, std::unique_ptr<Structure> s, const Instantiation& inst,
         const SystemOptions& options)
      : element_(element), s_(std::move(s)), inst_(inst), options_(options),
        stepper_(makeSetup()), chaser_(makeSetup()) {
    layout_.defs = &s_->defs;
    layout_.model = &inst.model();
    for (const auto& in : s_->instances) layout_.baseDefs.push_back(in.def);
    for (const auto* v : s_->shared) layout_.sharedTypes.push_back(inst.model().typeOf(*v));
    layout_.bufferTypes = s_->bufferTypes;
    for (std::size_t slot = 0; slot < s_->shared.size(); ++slot)
      if (propagates(static_cast<int>(slot)))
        for (int user : s_->sharedUsers[slot]) layout_.copies.emplace_back(static_cast<int>(slot), user);
    layout_.concreteReals = inst.domain().kind() == DomainKind::Concrete;
    layout_.trackClock = options.observedClock != nullptr;
    buildNames();
    int events = 0;
    for (const auto& d : s_->defs) {
      eventBase_.push_back(events);
      events += static_cast<int>(d->events.size());
    }
    bindingCache_.assign(s_->instances.size(), std::vector<CachedBindings>(events));
    moves_.resize(s_->instances.size());
    for (const auto& in : s_->instances)
      for (const auto& [name, bindings] : in.events)
        for (const Binding& b : bindings) hasSync_ = hasSync_ || b.kind == Binding::Kind::Sync;
    moveCount_.resize(s_->instances.size());
    chooseChaseable();
    chooseLocalMoveCache();
  }

  std::size_t eventCount() const override { return names_.size(); }
  std::string_view eventName(check::EventId e) const override { return names_[e]; }
  std::optional<check::EventId> tockEvent() const override {
    if (s_->tockChannel == kNone) return std::nullopt;
    return s_->channels[s_->tockChannel].base;
  }
  std::size_t stateWidth() const override { return 0; }
  // One part per instance's segment, then the tail (compact visited sets).
  bool splitState(std::string_view state, std::vector<std::string_view>& parts) const override {
    if (state == kTerminatedState) return false;
    std::size_t pos = 0;
    for (std::size_t i = 0; i < s_->instances.size(); ++i) {
      const std::size_t length = skipStack(state.substr(pos), layout_, static_cast<int>(i));
      if (length == static_cast<std::size_t>(-1)) return false;
      parts.push_back(state.substr(pos, length));
      pos += length;
    }
    parts.push_back(state.substr(pos));
    return true;
  }

  void initialState(std::string& out) override {
    Config c;
    c.instances.resize(s_->instances.size());
    c.shared.resize(s_->shared.size());
    for (std::size_t i = 0; i < s_->shared.size(); ++i) {
      c.shared[i] = inst_.domain().defaultValue(layout_.sharedTypes[i]);
    }
    // The platform's initial values are in the memory only: each user's copy starts at the
    // default and is refreshed by an internal step (test8: before the first tock a machine may
    // still read 0).
    std::vector<bool> initialised(s_->shared.size(), false);
    for (std::size_t i = 0; i < s_->shared.size(); ++i) {
      const ast::Expr* init = i < s_->platformInit.size() ? s_->platformInit[i] : nullptr;
      if (!init) continue;
      struct NoVariables final : Environment {
        bool lookup(const ast::Decl*, Value&) override { return false; }
        std::int64_t since(const ast::Decl*) override { return 0; }
        std::int64_t sinceEntry(const ast::Decl*) override { return 0; }
      } none;
      ExpressionEvaluator evaluator(inst_);
      Value v;
      if (evaluator.evaluate(*init, none, v) == EvalStatus::Ok) {
        c.shared[i] = inst_.domain().coerce(layout_.sharedTypes[i], v);
        initialised[i] = true;
      }
    }
    c.copies.resize(layout_.copies.size());
    for (std::size_t k = 0; k < layout_.copies.size(); ++k) {
      const int slot = layout_.copies[k].first;
      c.copies[k].value = inst_.domain().defaultValue(layout_.sharedTypes[slot]);
      c.copies[k].stale = initialised[slot];
    }
    c.buffers.resize(s_->bufferTypes.size());
    for (std::size_t i = 0; i < s_->instances.size(); ++i) {
      // An operation checked on its own takes its parameters from `with parameter` clauses.
      std::vector<Value> params;
      for (const auto* p : s_->defs[s_->instances[i].def]->params) {
        auto v = inst_.parameter(p);
        params.push_back(v ? *v : inst_.domain().defaultValue(inst_.model().typeOf(*p)));
      }
      stepper_.start(c, static_cast<int>(i), s_->instances[i].def, std::move(params));
    }
    for (std::size_t i = 0; i < s_->instances.size(); ++i) chase(c, static_cast<int>(i));
    encodeConfig(c, layout_, out);
  }

  void forEachSuccessor(std::string_view state, check::SuccessorCallback callback) override;

  std::string describeState(std::string_view state) const override;
  std::vector<MachineConfiguration> configuration(std::string_view state) const override;
  bool isEntered(std::string_view state, const ast::Decl* node) const override;
  bool clockResetSeen(std::string_view state) const override {
    if (state == kTerminatedState) return false;
    Config c = decode(state);
    return c.clockResetSeen;
  }
  bool clockReadBeforeReset(std::string_view state) const override {
    if (state == kTerminatedState) return false;
    Config c = decode(state);
    return c.clockReadBeforeReset;
  }
  void clearRuntimeError() override {
    stepper_.clearError();
    chaser_.clearError();
  }
  const std::optional<std::string>& runtimeError() const override {
    return stepper_.error() ? stepper_.error() : chaser_.error();
  }
  void setReplayEvent(std::string_view event) override { replay_.assign(event); }
  std::string canonicalEvent(std::string_view event) const override;
  std::vector<std::string> takeSkippedInputs() override {
    std::vector<std::string> out(skippedInputs_.begin(), skippedInputs_.end());
    skippedInputs_.clear();
    return out;
  }
  std::vector<std::string> channelNames() const override {
    std::vector<std::string> out;
    for (const Channel& c : s_->channels) out.push_back(c.name);
    return out;
  }
  bool cachesLocalMoves() const override { return cacheMoves_; }
  bool persistentSets(bool on, bool keepDivergences) override;  // system_persistent.cpp
  void persistentObserved(std::vector<std::uint32_t> parts) override;
  bool reducedLastExpansion() const override { return lastReduced_; }
  void forEachSuccessorSkipping(std::string_view state, unsigned skip, check::SuccessorCallback callback) override;
  std::vector<std::uint32_t> instancesWith(const ast::Decl* node) const override;
  const ast::Decl& element() const override { return element_; }
  const std::string& elementName() const override { return s_->elementName; }

 private:
  struct Pending {
    LocalMove move;
    Config next;
  };

  StepperSetup makeSetup() {
    StepperSetup setup;
    setup.defs = &s_->defs;
    setup.instantiation = &inst_;
    setup.timed = options_.timed;
    setup.sharedSlots = s_->sharedSlots;
    setup.visibleStates = options_.visibleStates;
    setup.deferInputs = options_.replay;
    // Left empty when no write is visible: the stepper then skips the check on every assignment.
    if (std::any_of(s_->setChannels.begin(), s_->setChannels.end(), [](int ch) { return ch != kNone; }))
      for (int ch : s_->setChannels) setup.visibleSlots.push_back(ch != kNone);
    setup.copyIndex.assign(s_->instances.size(), std::vector<int>(s_->shared.size(), -1));
    for (std::size_t slot = 0; slot < s_->shared.size(); ++slot)
      setup.latchOutputs = setup.latchOutputs || propagates(static_cast<int>(slot));
    int copies = 0;  // the order of layout_.copies
    for (std::size_t slot = 0; slot < s_->shared.size(); ++slot)
      if (propagates(static_cast<int>(slot)))
        for (int user : s_->sharedUsers[slot]) setup.copyIndex[user][slot] = copies++;
    setup.observedClock = options_.observedClock;
    setup.constantAliases = s_->constantAliases;
    for (const auto& in : s_->instances) setup.instanceReferences.push_back(in.reference);
    return setup;
  }

  // Does a shared slot propagate between copies (several users, or a platform initial value)?
  bool propagates(int slot) const {
    return s_->sharedUsers.size() > static_cast<std::size_t>(slot) &&
           (s_->sharedUsers[slot].size() > 1 ||
            (s_->platformInit.size() > static_cast<std::size_t>(slot) && s_->platformInit[slot]));
  }

  Config decode(std::string_view state) const {
    Config c;
    decodeConfig(state, layout_, c);
    return c;
  }

  void buildNames();
  // SystemOptions::chaseLocalSteps: which instances may be chased (chaseable_), and the chase.
  void chooseChaseable();
  bool mayChase(const Config& c, int instance) const;
  void chase(Config& c, int instance);
  std::uint32_t eventId(int channel, bool out, const Value& v) const;
  std::uint32_t outsideCarrier(const Channel& c, const Value& v) const;
  const std::vector<Binding>* bindingsOf(int instance, const LocalMove& m);
  int callChannel(int instance, const LocalMove& m);

  const ast::Decl& element_;
  std::unique_ptr<Structure> s_;
  const Instantiation& inst_;
  SystemOptions options_;
  MachineStepper stepper_;
  // Its own stepper: a chase runs while stepper_ is inside moves() (whose sink must not call
  // back into it).
  MachineStepper chaser_;
  std::vector<bool> chaseable_;  // per instance
  Config chased_;                 // a successor being chased (scratch, keeps its capacity)
  std::vector<Frame> chaseStack_;
  std::string chaseBefore_, chaseAfter_;
  Layout layout_;
  // Event names by id; in the concrete domain they grow as events of dynamic channels occur.
  mutable std::vector<std::string> names_;
  mutable std::unordered_map<std::string, std::uint32_t> dynamicIds_;
  std::string replay_;  // setReplayEvent
  std::set<std::string> skippedInputs_;  // takeSkippedInputs
  // A deferred input completed with `value` into a copy of `next` (combined_ is left alone).
  Config deferredNext_;
  // The value the replayed event gives a deferred visible input on `channel`, if it is one.
  std::optional<Value> replayValue(int channel) const;
  // Per instance, indexed by eventBase_[def] + event index: the bindings, resolved by name
  // on first use (a vector index per move instead of a map lookup).
  struct CachedBindings {
    bool resolved = false;
    const std::vector<Binding>* bindings = nullptr;
  };
  std::vector<int> eventBase_;
  std::vector<std::vector<CachedBindings>> bindingCache_;
  std::string scratch_;
  // Reused across calls of forEachSuccessor so that their vectors keep their capacity: the
  // decoded state, the moves of each instance (the first moveCount_[i] entries of moves_[i]
  // are this state's), and a configuration combined from several moves.
  Config current_;
  std::vector<std::vector<Pending>> moves_;
  std::vector<std::size_t> moveCount_;
  Config combined_;
  std::string baseSegments_;              // current_'s instances, encoded
  std::vector<std::size_t> segmentEnds_;  // per instance: the end of its segment there
  std::optional<Value> bufferSave_;
  bool hasSync_ = false;  // some binding synchronises two instances

  // SystemOptions::cacheLocalMoves (local_moves.h): successors assembled from the memoised
  // moves of each instance, when every instance's moves depend on its own segment only.
  void chooseLocalMoveCache();
  bool cachedSuccessors(std::string_view state, check::SuccessorCallback& callback);
  LocalEntry* localEntry(std::string_view state, int instance);
  void decodeCurrent(std::string_view state);
  const std::string& chasedSegment(std::string_view state, int instance);
  void mergeTail(Config& into, const Config& from, int instance) const;
  const std::string& mergedTail(std::span<const std::pair<int, const std::string*>> changes);
  bool cacheMoves_ = false;
  std::vector<bool> keyedByTail_;               // per instance: uses shared variables
  std::string key_;                             // segment + tail, for those
  std::uint64_t cachedStates_ = 0;
  Config mergedTail_, fromTail_;                // scratch tails
  std::string mergedTailBytes_;
  std::vector<std::pair<int, const std::string*>> changes_;
  std::vector<LocalMoveTable> tables_;          // per instance
  std::vector<LocalEntry*> entries_;            // this state's, per instance
  std::vector<std::string_view> segments_;      // this state's segments, as stored
  std::vector<std::size_t> cachedEnds_;         // per instance: the end of its canonical segment in cachedBase_
  std::string cachedBase_;                      // the canonical segments of this state
  Config tail_;                                 // this state's tail, decoded
  std::string canonicalTail_, changedTail_;
  bool currentDecoded_ = false;                 // current_ holds this state
  std::vector<std::size_t> decodedEnds_;
  std::vector<const std::string*> chosen_;      // per instance: the segment of a successor

  // Persistent sets (system_persistent.cpp): on while a deadlock search asks for them; only the
  // cached path reduces (the interpreter's path gives every transition, which is always sound).
  bool persistent_ = false;
  std::vector<bool> observed_;  // per instance: a reachability predicate reads its segment
  bool lastReduced_ = false;    // the last expansion gave a persistent set, with observed_ set
  unsigned persistentSkip_ = 0; // forEachSuccessorSkipping: qualifying instances passed over
  enum class Divergence : std::uint8_t { Unknown, Impossible, Possible } divergence_ = Divergence::Unknown;
  bool isPersistent(int instance);
  int persistentInstance();
  bool mayDivergeAlone();
  struct MoveNature {
    bool own;            // no other instance or buffer takes part
    bool transition;     // it can be a transition of the system
    bool mayBeInternal;  // it could be a τ of the system
  };
  MoveNature natureOf(int instance, const LocalMove& m);
};

}  // namespace rc::semantics::detail
