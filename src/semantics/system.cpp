// The RoboChart semantics as an on-the-fly TransitionSystem: machine instances run by the
// MachineStepper, composed by the bindings of system_build (hidden synchronisation, one-place
// overwriting buffers, visible channels), with termination synchronised across instances and,
// in the timed semantics, `tock` only when no internal step is possible anywhere (maximal
// progress, semantics.md §6.1 and §9).
#include "semantics/system.h"

#include <set>
#include <unordered_map>

#include <algorithm>
#include <span>

#include "semantics/local_moves.h"
#include "semantics/machine_step.h"
#include "semantics/serialised_calls.h"
#include "semantics/system_build.h"

namespace rc::semantics {

namespace {

constexpr char kTerminatedState[] = "\xFF";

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
  bool cacheMoves_ = false;
  std::vector<LocalMoveTable> tables_;          // per instance
  std::vector<LocalEntry*> entries_;            // this state's, per instance
  std::vector<std::string_view> segments_;      // this state's segments, as stored
  std::vector<std::size_t> cachedEnds_;         // per instance: the end of its canonical segment in cachedBase_
  std::string cachedBase_;                      // the canonical segments of this state
  Config tail_;                                 // this state's tail, decoded
  std::string canonicalTail_, changedTail_, checkTail_;
  bool currentDecoded_ = false;                 // current_ holds this state
  std::vector<std::size_t> decodedEnds_;
  std::vector<const std::string*> chosen_;      // per instance: the segment of a successor
};

void System::buildNames() {
  names_.clear();
  for (const Channel& c : s_->channels) {
    if (c.dynamic) continue;  // named as its events occur (eventId)
    std::vector<const std::vector<Value>*> carriers;
    for (const sema::Type* t : c.components) carriers.push_back(inst_.domain().carrier(t, nullptr));
    std::size_t perDirection = 1;
    for (auto r : c.radix) perDirection *= std::max<std::size_t>(r, 1);
    for (int dir = 0; dir < (c.directional ? 2 : 1); ++dir)
      for (std::size_t k = 0; k < perDirection; ++k) {
        std::string name = c.name;
        if (c.directional) name += dir == 0 ? ".in" : ".out";
        std::size_t rest = k;
        std::vector<std::size_t> digits(c.radix.size());
        for (std::size_t i = c.radix.size(); i-- > 0;) {
          digits[i] = rest % std::max<std::size_t>(c.radix[i], 1);
          rest /= std::max<std::size_t>(c.radix[i], 1);
        }
        for (std::size_t i = 0; i < digits.size(); ++i)
          if (carriers[i] && digits[i] < carriers[i]->size()) {
            name += '.';
            name += toEventString((*carriers[i])[digits[i]], inst_.model());
          }
        names_.push_back(std::move(name));
      }
  }
}

// A value the model computed for an event outside the event's finite type: no event can carry
// it, so the machine cannot go on; the verdict says so instead of a silent stop.
std::uint32_t System::outsideCarrier(const Channel& c, const Value& v) const {
  if (!inst_.domain().wantsNote({})) return UINT32_MAX;
  std::string type;
  for (std::size_t k = 0; k < c.components.size(); ++k)
    type += (k ? " * " : "") + inst_.domain().boundDescription(c.components[k]);
  inst_.domain().noteOutOfBounds({}, "the value " + toSourceString(v) + " of event " + c.name + " is outside its type (" +
                                         type + "): the machine cannot communicate it and stops there");
  return UINT32_MAX;
}

std::uint32_t System::eventId(int channel, bool out, const Value& v) const {
  const Channel& c = s_->channels[channel];
  if (c.dynamic) {
    std::string name = c.name;
    if (c.directional) name += out ? ".out" : ".in";
    if (c.components.size() == 1) {
      const Value& single = v.kind == ValueKind::Tuple && v.elems.size() == 1 ? v.elems[0] : v;
      name += '.';
      name += toEventString(single, inst_.model());
    } else {
      for (const Value& e : v.elems) {
        name += '.';
        name += toEventString(e, inst_.model());
      }
    }
    auto [it, added] = dynamicIds_.emplace(name, static_cast<std::uint32_t>(names_.size()));
    if (added) names_.push_back(std::move(name));
    return it->second;
  }
  std::size_t perDirection = 1;
  for (auto r : c.radix) perDirection *= std::max<std::size_t>(r, 1);
  std::size_t index = 0;
  if (c.components.size() == 1) {
    // Calls carry their arguments as a tuple; a one-argument call is its argument.
    const Value& single = v.kind == ValueKind::Tuple && v.elems.size() == 1 ? v.elems[0] : v;
    std::int64_t i = inst_.domain().indexInCarrier(c.components[0], single);
    if (i < 0) return outsideCarrier(c, single);
    index = static_cast<std::size_t>(i);
  } else if (c.components.size() > 1) {
    if (v.kind != ValueKind::Tuple || v.elems.size() != c.components.size()) return UINT32_MAX;
    for (std::size_t k = 0; k < c.components.size(); ++k) {
      std::int64_t i = inst_.domain().indexInCarrier(c.components[k], v.elems[k]);
      if (i < 0) return outsideCarrier(c, v);
      index = index * c.radix[k] + static_cast<std::size_t>(i);
    }
  }
  return c.base + static_cast<std::uint32_t>((c.directional && out ? perDirection : 0) + index);
}

std::string System::canonicalEvent(std::string_view event) const {
  for (const Channel& c : s_->channels) {
    if (c.components.size() != 1) continue;
    const sema::TypeKind k = c.components[0]->kind;
    if (k != sema::TypeKind::Real && k != sema::TypeKind::Int && k != sema::TypeKind::Nat) continue;
    for (const char* direction : {".in.", ".out.", "."}) {
      if ((std::string_view(direction) == ".") == c.directional) continue;
      const std::string prefix = c.name + direction;
      if (event.size() <= prefix.size() || event.compare(0, prefix.size(), prefix) != 0) continue;
      auto v = parseEventValue(event.substr(prefix.size()), c.components[0], inst_.model(),
                               inst_.domain().kind() == DomainKind::Concrete);
      if (v) return prefix + toEventString(*v, inst_.model());
    }
  }
  return std::string(event);
}

std::optional<Value> System::replayValue(int channel) const {
  const Channel& c = s_->channels[channel];
  if (replay_.empty() || c.components.size() != 1) return std::nullopt;
  std::string prefix = c.name + (c.directional ? ".in." : ".");
  if (replay_.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  return parseEventValue(std::string_view(replay_).substr(prefix.size()), c.components[0], inst_.model(),
                         inst_.domain().kind() == DomainKind::Concrete);
}

const std::vector<Binding>* System::bindingsOf(int instance, const LocalMove& m) {
  CachedBindings& cached = bindingCache_[instance][eventBase_[m.def] + m.index];
  if (cached.resolved) return cached.bindings;
  const std::string& name = s_->defs[m.def]->events[m.index].name;
  const auto& events = s_->instances[instance].events;
  auto it = events.find(name);
  cached.bindings = it == events.end() ? nullptr : &it->second;
  cached.resolved = true;
  return cached.bindings;
}

int System::callChannel(int instance, const LocalMove& m) {
  const std::string& name = s_->defs[m.def]->calls[m.index].name;
  auto it = s_->instances[instance].calls.find(name);
  return it == s_->instances[instance].calls.end() ? kNone : it->second;
}

void System::forEachSuccessor(std::string_view state, check::SuccessorCallback callback) {
  if (state == kTerminatedState) return;
  if (cacheMoves_ && cachedSuccessors(state, callback)) return;
  decodeConfig(state, layout_, current_);
  const Config& c = current_;
  // The instances' segments re-encoded from the decoded configuration, not taken from
  // `state`: decoding is not always the inverse of encoding (decodeConfig reads records
  // without their field types), and successors must stay exactly what encodeConfig gives.
  baseSegments_.clear();
  segmentEnds_.clear();
  for (const auto& stack : c.instances) {
    encodeStack(stack, baseSegments_);
    segmentEnds_.push_back(baseSegments_.size());
  }
  stepper_.beginState(c);
  const int n = static_cast<int>(s_->instances.size());

  bool internal = false;
  auto emit = [&](check::Label label, const Config& next) {
    if (label == check::kTau) internal = true;
    const Config* out = &next;
    for (int i = 0; i < n; ++i)
      if (mayChase(next, i)) {
        if (out == &next) {
          chased_ = next;
          out = &chased_;
        }
        chase(chased_, i);
      }
    encodeConfig(*out, layout_, scratch_);
    callback(label, scratch_);
  };
  // The same for a successor that differs from `c` only in instance `i` and the tail (what
  // one instance's move changes): the other instances' segments are copied, encoded once.
  auto emitLocal = [&](check::Label label, int i, const Config& next) {
    if (label == check::kTau) internal = true;
    const std::size_t begin = i == 0 ? 0 : segmentEnds_[i - 1];
    scratch_.assign(baseSegments_.data(), begin);
    // The other instances are as in `c`, already chased; only instance i may need it.
    if (mayChase(next, i)) {
      chased_ = next;
      chase(chased_, i);
      encodeStack(chased_.instances[i], scratch_);
    } else {
      encodeStack(next.instances[i], scratch_);
    }
    scratch_.append(baseSegments_.data() + segmentEnds_[i], segmentEnds_[n - 1] - segmentEnds_[i]);
    encodeTail(next, layout_, scratch_);
    callback(label, scratch_);
  };
  // The state of instance `i` from `from`, everything else from `into` (shared variables a
  // move changed are taken from it too).
  auto merge = [&](Config& into, const Config& from, int i) {
    into.instances[i] = from.instances[i];
    for (std::size_t k = 0; k < into.shared.size(); ++k)
      if (from.shared[k] != c.shared[k]) into.shared[k] = from.shared[k];
    for (std::size_t k = 0; k < into.copies.size(); ++k)
      if (layout_.copies[k].second == i) into.copies[k] = from.copies[k];  // instance i's own copies
    into.clockResetSeen = into.clockResetSeen || from.clockResetSeen;
    into.clockReadBeforeReset = into.clockReadBeforeReset || from.clockReadBeforeReset;
  };
  // This state's stored moves of instance i.
  auto moves = [&](int i) { return std::span<const Pending>(moves_[i].data(), moveCount_[i]); };
  auto keep = [&](int i, const LocalMove& m, const Config& next) {
    auto& list = moves_[i];
    std::size_t& count = moveCount_[i];
    if (count == list.size()) {
      list.push_back({m, next});
    } else {  // copy-assign into an old entry: its vectors keep their capacity
      list[count].move = m;
      list[count].next = next;
    }
    ++count;
  };

  // A deferred input (concrete domain) of instance `i`: its value comes from the buffer it
  // reads, from the output of the instance it synchronises with (each pair once, from the
  // lower-numbered instance: here when that is the reader, in emitMove when it is the sender),
  // or from the event being replayed.
  // Where nothing gives the value (a hidden or unconnected input: the model chooses; a visible
  // input on a channel with enumerated events: the environment does) each value of the type is
  // taken, as when the input was not deferred; `channel` kNone: the move is τ.
  auto emitEachValue = [&](int i, const LocalMove& m, const Config& next, int channel) {
    const auto* values = stepper_.inputValues(m);
    if (!values) return;
    for (const Value& v : *values) {
      deferredNext_ = next;
      if (!stepper_.completeInput(deferredNext_, i, m, v)) continue;
      if (channel == kNone) {
        emitLocal(check::kTau, i, deferredNext_);
        continue;
      }
      const std::uint32_t id = eventId(channel, false, v);
      if (id != UINT32_MAX) emitLocal(id, i, deferredNext_);
    }
  };
  auto emitDeferred = [&](int i, const LocalMove& m, const Config& next) {
    const auto* bindings = bindingsOf(i, m);
    if (!bindings || bindings->empty()) {
      emitEachValue(i, m, next, kNone);
      return;
    }
    for (const Binding& b : *bindings) {
      std::optional<Value> value;
      switch (b.kind) {
        case Binding::Kind::Visible:
          if (!s_->channels[b.channel].dynamic) {
            emitEachValue(i, m, next, b.channel);
            break;
          }
          value = replayValue(b.channel);
          if (!value) {
            const Channel& ch = s_->channels[b.channel];
            skippedInputs_.insert(ch.name + (ch.directional ? ".in" : ""));
          }
          break;
        case Binding::Kind::AsyncReceive:
          if (c.buffers[b.buffer]) value = *c.buffers[b.buffer];
          break;
        case Binding::Kind::Sync: {
          if (b.peer <= i && b.peer != i) break;  // paired from the lower instance's side
          for (const Pending& q : moves(b.peer)) {
            if (q.move.kind != MoveKind::Event || !q.move.out || q.move.deferred != LocalMove::Deferred::No) continue;
            if (s_->defs[q.move.def]->events[q.move.index].name != b.peerEvent) continue;
            deferredNext_ = next;
            if (!stepper_.completeInput(deferredNext_, i, m, q.move.value)) continue;
            combined_ = deferredNext_;
            merge(combined_, q.next, b.peer);
            emit(check::kTau, combined_);
          }
          break;
        }
        case Binding::Kind::Hidden:
          emitEachValue(i, m, next, kNone);
          break;
        default: break;
      }
      if (!value) continue;
      deferredNext_ = next;
      if (!stepper_.completeInput(deferredNext_, i, m, *value)) continue;
      if (b.kind == Binding::Kind::AsyncReceive) {
        deferredNext_.buffers[b.buffer].reset();
        emitLocal(check::kTau, i, deferredNext_);
      } else {
        std::uint32_t id = eventId(b.channel, false, *value);
        if (id != UINT32_MAX) emitLocal(id, i, deferredNext_);
      }
    }
  };

  // The transitions one move of instance `i` gives, in binding order. `next` may be changed
  // temporarily (buffers) but is left as it was.
  auto emitMove = [&](int i, const LocalMove& m, Config& next) {
    switch (m.kind) {
      case MoveKind::Tau:
        emitLocal(check::kTau, i, next);
        break;
      case MoveKind::Terminate:
        break;
      case MoveKind::Entered: {
        const int ch = s_->enteredChannels.empty() ? kNone : s_->enteredChannels[i][m.index];
        if (ch != kNone) emitLocal(s_->channels[ch].base, i, next);
        else emitLocal(check::kTau, i, next);
        break;
      }
      case MoveKind::Set: {
        std::uint32_t id = eventId(s_->setChannels[m.index], false, m.value);
        if (id != UINT32_MAX) emitLocal(id, i, next);
        break;
      }
      case MoveKind::Call: {
        int ch = callChannel(i, m);
        if (ch == kNone) {
          emitLocal(check::kTau, i, next);
          break;
        }
        std::uint32_t id = eventId(ch, false, m.value);
        if (id != UINT32_MAX) emitLocal(id, i, next);
        break;
      }
      case MoveKind::Event: {
        if (m.deferred != LocalMove::Deferred::No) {
          emitDeferred(i, m, next);
          break;
        }
        const auto* bindings = bindingsOf(i, m);
        if (!bindings || bindings->empty()) {  // unconnected: the machine does it alone
          emitLocal(check::kTau, i, next);
          break;
        }
        for (const Binding& b : *bindings) {
          switch (b.kind) {
            case Binding::Kind::Visible: {
              std::uint32_t id = eventId(b.channel, m.out, m.value);
              if (id != UINT32_MAX) emitLocal(id, i, next);
              break;
            }
            case Binding::Kind::Hidden:
              emitLocal(check::kTau, i, next);
              break;
            case Binding::Kind::Sync: {
              if (b.peer <= i && b.peer != i) break;  // each pair once, from the lower instance
              for (const Pending& q : moves(b.peer)) {
                if (q.move.kind != MoveKind::Event || q.move.out == m.out) continue;
                const bool peerDeferred = q.move.deferred != LocalMove::Deferred::No;
                if (!peerDeferred && q.move.value != m.value) continue;
                if (s_->defs[q.move.def]->events[q.move.index].name != b.peerEvent) continue;
                combined_ = next;
                if (peerDeferred) {  // the peer takes this output's value
                  deferredNext_ = q.next;
                  if (!stepper_.completeInput(deferredNext_, b.peer, q.move, m.value)) continue;
                  merge(combined_, deferredNext_, b.peer);
                } else {
                  merge(combined_, q.next, b.peer);
                }
                emit(check::kTau, combined_);
              }
              break;
            }
            case Binding::Kind::AsyncSend: {
              if (!m.out) break;
              // One place, overwriting; the buffer is put back for the next binding.
              std::swap(next.buffers[b.buffer], bufferSave_);
              next.buffers[b.buffer] = m.value;
              emitLocal(check::kTau, i, next);
              std::swap(next.buffers[b.buffer], bufferSave_);
              break;
            }
            case Binding::Kind::Discard:
              if (m.out) emitLocal(check::kTau, i, next);
              break;
            case Binding::Kind::Blocked:
              break;
            case Binding::Kind::AsyncReceive: {
              if (m.out || !c.buffers[b.buffer] || *c.buffers[b.buffer] != m.value) break;
              std::swap(next.buffers[b.buffer], bufferSave_);
              next.buffers[b.buffer].reset();
              emitLocal(check::kTau, i, next);
              std::swap(next.buffers[b.buffer], bufferSave_);
              break;
            }
          }
        }
        break;
      }
    }
  };

  int terminating = 0;
  if (!hasSync_) {
    // No synchronisation between instances: every move is emitted as the stepper makes it,
    // from its scratch configuration, in the same order as below. Only `terminate` moves are
    // kept (termination synchronises all instances).
    for (int i = 0; i < n; ++i) {
      moveCount_[i] = 0;
      stepper_.moves(c, i, [&](const LocalMove& m, Config& next) {
        if (m.kind == MoveKind::Terminate && moveCount_[i] == 0) keep(i, m, next);
        emitMove(i, m, next);
      });
      if (moveCount_[i] > 0) ++terminating;
    }
  } else {
    // A synchronisation pairs a move of one instance with a move of a later one: gather all
    // moves first.
    for (int i = 0; i < n; ++i) {
      moveCount_[i] = 0;
      stepper_.moves(c, i, [&](const LocalMove& m, Config& next) { keep(i, m, next); });
    }
    for (int i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < moveCount_[i]; ++k) {
        Pending& p = moves_[i][k];
        emitMove(i, p.move, p.next);
      }
      for (const Pending& p : moves(i))
        if (p.move.kind == MoveKind::Terminate) {
          ++terminating;
          break;
        }
    }
  }

  // Propagation of shared variables (semantics.md §5): publishing a copy's write to the
  // memory marks every other copy of the slot stale; refreshing a stale copy (not holding its
  // own unpublished write) reads the memory. Internal steps: maximal progress completes them
  // before time passes.
  for (std::size_t k = 0; k < c.copies.size(); ++k) {
    const Config::Copy& copy = c.copies[k];
    if (!copy.unpublished && !copy.stale) continue;
    const int slot = layout_.copies[k].first;
    combined_ = c;
    if (copy.unpublished) {
      combined_.shared[slot] = copy.value;
      combined_.copies[k].unpublished = false;
      for (std::size_t j = 0; j < c.copies.size(); ++j)
        if (j != k && layout_.copies[j].first == slot) combined_.copies[j].stale = true;
      combined_.copies[k].stale = false;
    } else {
      combined_.copies[k].value = c.shared[slot];
      combined_.copies[k].stale = false;
    }
    emit(check::kTau, combined_);
  }

  // Termination: every instance synchronises on `terminate` (semantics.md §4.6).
  if (n > 0 && terminating == n) {
    combined_ = c;
    for (int i = 0; i < n; ++i)
      for (const Pending& p : moves(i))
        if (p.move.kind == MoveKind::Terminate) {
          merge(combined_, p.next, i);
          break;
        }
    if (s_->terminateChannel != kNone) emit(s_->channels[s_->terminateChannel].base, combined_);
    else emit(check::kTau, combined_);
  }

  bool allDone = n > 0;
  for (int i = 0; i < n; ++i) allDone = allDone && c.instances[i].size() == 1 && c.instances[i][0].mode == Mode::Done;
  if (allDone) {
    callback(check::kTick, kTerminatedState);
    return;
  }

  if (options_.timed && !internal) {
    bool can = true;
    for (int i = 0; i < n && can; ++i) can = stepper_.canTock(c, i);
    if (can) {
      combined_ = c;
      for (int i = 0; i < n; ++i) stepper_.tock(combined_, i);
      for (int i = 0; i < n; ++i) chase(combined_, i);  // a wait that ended goes on at once
      encodeConfig(combined_, layout_, scratch_);
      callback(s_->channels[s_->tockChannel].base, scratch_);
    }
  }
}

void System::chooseChaseable() {
  const std::size_t n = s_->instances.size();
  chaseable_.assign(n, options_.chaseLocalSteps && !options_.observedClock && !options_.replay);
  // An instance that uses a shared variable reads or writes the tail that other instances
  // change: its steps are not independent of theirs.
  for (const auto& users : s_->sharedUsers)
    for (int user : users) chaseable_[user] = false;
}

// Cheap test first: only a frame in the middle of a step (at a junction, in an entry, exit or
// transition action) can have a single internal move; stable states offer their triggers.
bool System::mayChase(const Config& c, int instance) const {
  if (!chaseable_[instance]) return false;
  const auto& stack = c.instances[instance];
  if (stack.empty()) return false;
  switch (stack.back().mode) {
    case Mode::AtPseudo:
    case Mode::Entering:
    case Mode::Exiting:
    case Mode::Action: return true;
    default: return false;
  }
}

// Takes the instance's internal step while it is its only move. The step touches nothing
// another instance reads or writes (chooseChaseable), so it commutes with every other move and
// stays enabled until taken: taking it at once keeps traces, failures and divergences (the
// configuration before it is unstable, so it refuses nothing). A cycle of such steps is left
// as a cycle of states after kMaxChaseSteps, so divergence is still found.
void System::chase(Config& c, int instance) {
  constexpr int kMaxChaseSteps = 256;
  for (int step = 0; step < kMaxChaseSteps && mayChase(c, instance); ++step) {
    int count = 0;
    bool silent = false;
    chaser_.moves(c, instance, [&](const LocalMove& m, Config& next) {
      if (++count > 1) return;
      const bool hiddenEntered = m.kind == MoveKind::Entered &&
                                 (s_->enteredChannels.empty() || s_->enteredChannels[instance][m.index] == kNone);
      silent = m.kind == MoveKind::Tau || hiddenEntered;
      if (silent) chaseStack_ = next.instances[instance];
    });
    if (count != 1 || !silent) return;
    chaseBefore_.clear();
    chaseAfter_.clear();
    encodeStack(c.instances[instance], chaseBefore_);
    encodeStack(chaseStack_, chaseAfter_);
    if (chaseBefore_ == chaseAfter_) return;  // a step to itself
    std::swap(c.instances[instance], chaseStack_);
  }
}

// The cache is used when no instance reads or writes what another can change: no shared
// variable has a user, nothing propagates, inputs are not deferred (replay) and no clock is
// observed. With one instance every segment is a whole state: nothing to share.
void System::chooseLocalMoveCache() {
  const std::size_t n = s_->instances.size();
  cacheMoves_ = options_.cacheLocalMoves && !options_.replay && !options_.observedClock && layout_.copies.empty() &&
                n >= 2;
  for (const auto& users : s_->sharedUsers) cacheMoves_ = cacheMoves_ && users.empty();
  if (!cacheMoves_) return;
  tables_ = std::vector<LocalMoveTable>(n);  // built in place: the tables are not copyable
  entries_.resize(n);
  segments_.resize(n);
  chosen_.resize(n);
}

void System::decodeCurrent(std::string_view state) {
  if (currentDecoded_) return;
  decodeConfig(state, layout_, current_, &decodedEnds_);
  stepper_.beginState(current_);
  currentDecoded_ = true;
}

// The moves of `instance` from its segment in `state`, from the table or computed now; null
// when the instance turns out not to be local after all (a move changed the tail), which turns
// the cache off for good: the interpreter then does every state, as without it.
LocalEntry* System::localEntry(std::string_view state, int i) {
  LocalMoveTable& table = tables_[i];
  if (const LocalEntry* found = table.find(segments_[i])) return const_cast<LocalEntry*>(found);
  decodeCurrent(state);
  // The segment found by skipping must be the one decoding reads.
  const std::size_t begin = static_cast<std::size_t>(segments_[i].data() - state.data());
  if (decodedEnds_[i] != begin + segments_[i].size()) {
    cacheMoves_ = false;
    return nullptr;
  }
  LocalEntry e;
  encodeStack(current_.instances[i], e.canonical);
  const auto& stack = current_.instances[i];
  e.done = stack.size() == 1 && stack[0].mode == Mode::Done;
  e.mayChase = mayChase(current_, i);
  checkTail_.clear();
  encodeTail(current_, layout_, checkTail_);
  bool local = true;
  stepper_.moves(current_, i, [&](const LocalMove& m, Config& next) {
    if (!local) return;
    if (m.deferred != LocalMove::Deferred::No) {
      local = false;
      return;
    }
    changedTail_.clear();
    encodeTail(next, layout_, changedTail_);
    if (changedTail_ != checkTail_) {
      local = false;
      return;
    }
    LocalEntry::Move move{m, {}};
    if (mayChase(next, i)) {
      chased_ = next;
      chase(chased_, i);
      encodeStack(chased_.instances[i], move.next);
    } else {
      encodeStack(next.instances[i], move.next);
    }
    if (m.kind == MoveKind::Terminate && e.firstTerminate < 0) e.firstTerminate = static_cast<int>(e.moves.size());
    e.moves.push_back(std::move(move));
  });
  if (!local) {
    cacheMoves_ = false;
    return nullptr;
  }
  return &table.add(segments_[i], std::move(e));
}

// The segment of an instance that a successor moving other instances has: as in `state`,
// chased where System::emit would chase it.
const std::string& System::chasedSegment(std::string_view state, int i) {
  LocalEntry& e = *entries_[i];
  if (!e.mayChase) return e.canonical;
  if (!e.chased) {
    decodeCurrent(state);
    chased_ = current_;
    chase(chased_, i);
    e.chased.emplace();
    encodeStack(chased_.instances[i], *e.chased);
  }
  return *e.chased;
}

// forEachSuccessor from the tables: the same transitions in the same order as the
// interpreter's path below, whose steps each part mirrors. False (before any callback) when
// the cache cannot serve this state.
bool System::cachedSuccessors(std::string_view state, check::SuccessorCallback& callback) {
  const int n = static_cast<int>(s_->instances.size());
  currentDecoded_ = false;
  std::size_t pos = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t length = skipStack(state.substr(pos), layout_, i);
    if (length == static_cast<std::size_t>(-1)) return false;
    segments_[i] = state.substr(pos, length);
    pos += length;
  }
  tail_.shared.clear();
  decodeTail(state.substr(pos), layout_, tail_);
  canonicalTail_.clear();
  encodeTail(tail_, layout_, canonicalTail_);
  for (int i = 0; i < n; ++i) {
    entries_[i] = localEntry(state, i);
    if (!entries_[i]) return false;
  }
  cachedBase_.clear();
  cachedEnds_.clear();
  for (int i = 0; i < n; ++i) {
    cachedBase_ += entries_[i]->canonical;
    cachedEnds_.push_back(cachedBase_.size());
  }

  bool internal = false;
  // A successor in which only instance i moved (and perhaps a buffer): System's emitLocal.
  auto emitLocal = [&](check::Label label, int i, const std::string& next, const std::string& tail) {
    if (label == check::kTau) internal = true;
    const std::size_t begin = i == 0 ? 0 : cachedEnds_[i - 1];
    scratch_.assign(cachedBase_.data(), begin);
    scratch_ += next;
    scratch_.append(cachedBase_.data() + cachedEnds_[i], cachedBase_.size() - cachedEnds_[i]);
    scratch_ += tail;
    callback(label, scratch_);
  };
  // A successor of chosen_ segments (null: the instance as in `state`, chased): System's emit.
  auto emitChosen = [&](check::Label label) {
    if (label == check::kTau) internal = true;
    scratch_.clear();
    for (int j = 0; j < n; ++j) scratch_ += chosen_[j] ? *chosen_[j] : chasedSegment(state, j);
    scratch_ += canonicalTail_;
    callback(label, scratch_);
  };
  // The tail with buffer b holding `value` (or empty).
  auto tailWithBuffer = [&](int b, const std::optional<Value>& value) -> const std::string& {
    std::swap(tail_.buffers[b], bufferSave_);
    tail_.buffers[b] = value;
    changedTail_.clear();
    encodeTail(tail_, layout_, changedTail_);
    std::swap(tail_.buffers[b], bufferSave_);
    return changedTail_;
  };

  for (int i = 0; i < n; ++i) {
    for (const LocalEntry::Move& move : entries_[i]->moves) {
      const LocalMove& m = move.move;
      switch (m.kind) {
        case MoveKind::Tau:
          emitLocal(check::kTau, i, move.next, canonicalTail_);
          break;
        case MoveKind::Terminate:
          break;
        case MoveKind::Entered: {
          const int ch = s_->enteredChannels.empty() ? kNone : s_->enteredChannels[i][m.index];
          emitLocal(ch != kNone ? s_->channels[ch].base : check::kTau, i, move.next, canonicalTail_);
          break;
        }
        case MoveKind::Set: {
          std::uint32_t id = eventId(s_->setChannels[m.index], false, m.value);
          if (id != UINT32_MAX) emitLocal(id, i, move.next, canonicalTail_);
          break;
        }
        case MoveKind::Call: {
          const int ch = callChannel(i, m);
          if (ch == kNone) {
            emitLocal(check::kTau, i, move.next, canonicalTail_);
            break;
          }
          std::uint32_t id = eventId(ch, false, m.value);
          if (id != UINT32_MAX) emitLocal(id, i, move.next, canonicalTail_);
          break;
        }
        case MoveKind::Event: {
          const auto* bindings = bindingsOf(i, m);
          if (!bindings || bindings->empty()) {
            emitLocal(check::kTau, i, move.next, canonicalTail_);
            break;
          }
          for (const Binding& b : *bindings) {
            switch (b.kind) {
              case Binding::Kind::Visible: {
                std::uint32_t id = eventId(b.channel, m.out, m.value);
                if (id != UINT32_MAX) emitLocal(id, i, move.next, canonicalTail_);
                break;
              }
              case Binding::Kind::Hidden:
                emitLocal(check::kTau, i, move.next, canonicalTail_);
                break;
              case Binding::Kind::Sync: {
                if (b.peer <= i && b.peer != i) break;  // each pair once, from the lower instance
                for (const LocalEntry::Move& q : entries_[b.peer]->moves) {
                  if (q.move.kind != MoveKind::Event || q.move.out == m.out || q.move.value != m.value) continue;
                  if (s_->defs[q.move.def]->events[q.move.index].name != b.peerEvent) continue;
                  std::fill(chosen_.begin(), chosen_.end(), nullptr);
                  chosen_[i] = &move.next;
                  chosen_[b.peer] = &q.next;
                  emitChosen(check::kTau);
                }
                break;
              }
              case Binding::Kind::AsyncSend:
                if (m.out) emitLocal(check::kTau, i, move.next, tailWithBuffer(b.buffer, m.value));
                break;
              case Binding::Kind::Discard:
                if (m.out) emitLocal(check::kTau, i, move.next, canonicalTail_);
                break;
              case Binding::Kind::Blocked:
                break;
              case Binding::Kind::AsyncReceive:
                if (m.out || !tail_.buffers[b.buffer] || *tail_.buffers[b.buffer] != m.value) break;
                emitLocal(check::kTau, i, move.next, tailWithBuffer(b.buffer, std::nullopt));
                break;
            }
          }
          break;
        }
      }
    }
  }

  // Termination: every instance synchronises on `terminate`.
  bool terminating = true;
  for (int i = 0; i < n; ++i) terminating = terminating && entries_[i]->firstTerminate >= 0;
  if (terminating) {
    for (int i = 0; i < n; ++i) chosen_[i] = &entries_[i]->moves[entries_[i]->firstTerminate].next;
    emitChosen(s_->terminateChannel != kNone ? s_->channels[s_->terminateChannel].base : check::kTau);
  }

  bool allDone = true;
  for (int i = 0; i < n; ++i) allDone = allDone && entries_[i]->done;
  if (allDone) {
    callback(check::kTick, kTerminatedState);
    return true;
  }

  if (options_.timed && !internal) {
    bool can = true;
    for (int i = 0; i < n && can; ++i) {
      LocalEntry& e = *entries_[i];
      if (e.tock == LocalEntry::Tock::Unknown) {
        decodeCurrent(state);
        e.tock = stepper_.canTock(current_, i) ? LocalEntry::Tock::Yes : LocalEntry::Tock::No;
        if (e.tock == LocalEntry::Tock::Yes) {
          combined_ = current_;
          stepper_.tock(combined_, i);
          chase(combined_, i);
          encodeStack(combined_.instances[i], e.afterTock);
        }
      }
      can = e.tock == LocalEntry::Tock::Yes;
    }
    if (can) {
      scratch_.clear();
      for (int i = 0; i < n; ++i) scratch_ += entries_[i]->afterTock;
      scratch_ += canonicalTail_;
      callback(s_->channels[s_->tockChannel].base, scratch_);
    }
  }
  return true;
}

std::vector<MachineConfiguration> System::configuration(std::string_view state) const {
  std::vector<MachineConfiguration> out;
  if (state == kTerminatedState) {
    MachineConfiguration mc;
    mc.name = s_->elementName;
    mc.activity = "terminated (✓)";
    out.push_back(mc);
    return out;
  }
  Config c = decode(state);
  for (std::size_t i = 0; i < s_->instances.size(); ++i)
    stepper_.describe(c, static_cast<int>(i), out, s_->instances[i].name);
  for (std::size_t k = 0; k < s_->bufferNames.size(); ++k) {
    MachineConfiguration mc;
    mc.name = "buffer " + s_->bufferNames[k];
    mc.activity = c.buffers[k] ? "full" : "empty";
    if (c.buffers[k]) mc.variables.emplace_back("value", toSourceString(*c.buffers[k]));
    out.push_back(mc);
  }
  return out;
}

std::string System::describeState(std::string_view state) const {
  std::string out;
  for (const auto& mc : configuration(state)) {
    out += mc.name + ": ";
    for (std::size_t i = 0; i < mc.activeStates.size(); ++i) out += (i ? " > " : "") + mc.activeStates[i];
    if (!mc.activity.empty()) out += " [" + mc.activity + "]";
    for (const auto& [k, v] : mc.variables) out += " " + k + "=" + v;
    for (const auto& [k, v] : mc.clocks) out += " clock " + k + "=" + v;
    out += "\n";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

bool System::isEntered(std::string_view state, const ast::Decl* node) const {
  if (state == kTerminatedState) return false;
  Config c = decode(state);
  for (std::size_t i = 0; i < s_->instances.size(); ++i)
    if (stepper_.isEntered(c, static_cast<int>(i), node)) return true;
  return false;
}

}  // namespace

std::unique_ptr<RoboChartSystem> buildSystem(const sema::Model& model, const ast::Decl& element,
                                             const Instantiation& instantiation,
                                             const SystemOptions& options, DiagnosticEngine& diags) {
  auto structure =
      buildStructure(model, element, instantiation, options.timed, diags, options.visibleStates, options.replay);
  if (!structure) return nullptr;
  // The replay system is conform's, which checks generated code: say where that code differs.
  if (options.replay) warnSerialisedDuringCalls(*structure, diags);
  return std::make_unique<System>(element, std::move(structure), instantiation, options);
}

}  // namespace rc::semantics
