// Successors from memoised local moves (local_moves.h): each part mirrors a step of the
// interpreter's path in system.cpp, System::forEachSuccessor, and gives the same transitions
// in the same order (tests/corpus/move_cache_test.cpp compares the two on the corpus).
#include "semantics/system_impl.h"

namespace rc::semantics::detail {

// The cache is used when no instance reads or writes what another can change: no shared
// variable has a user, nothing propagates, inputs are not deferred (replay) and no clock is
// observed. One instance without buffers has a segment that is the whole state: nothing to
// share (with buffers, the same configuration meets many buffer contents).
void System::chooseLocalMoveCache() {
  const std::size_t n = s_->instances.size();
  cacheMoves_ = options_.cacheLocalMoves && !options_.replay && !options_.observedClock && layout_.copies.empty() &&
                (n >= 2 || (n == 1 && !layout_.bufferTypes.empty()));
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

}  // namespace rc::semantics::detail
