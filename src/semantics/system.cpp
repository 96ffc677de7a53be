// The RoboChart semantics as an on-the-fly TransitionSystem: machine instances run by the
// MachineStepper, composed by the bindings of system_build (hidden synchronisation, one-place
// overwriting buffers, visible channels), with termination synchronised across instances and,
// in the timed semantics, `tock` only when no internal step is possible anywhere (maximal
// progress, semantics.md §6.1 and §9).
#include "semantics/system.h"

#include "semantics/system_impl.h"

namespace rc::semantics {

namespace detail {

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
  lastReduced_ = false;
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

std::vector<std::uint32_t> System::instancesWith(const ast::Decl* node) const {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < s_->instances.size(); ++i)
    if (s_->defs[s_->instances[i].def]->nodeIndex.count(node) != 0) out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

bool System::isEntered(std::string_view state, const ast::Decl* node) const {
  if (state == kTerminatedState) return false;
  Config c = decode(state);
  for (std::size_t i = 0; i < s_->instances.size(); ++i)
    if (stepper_.isEntered(c, static_cast<int>(i), node)) return true;
  return false;
}

}  // namespace detail

using detail::System;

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
