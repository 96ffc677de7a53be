// Successors from memoised local moves (local_moves.h): each part mirrors a step of the
// interpreter's path in system.cpp, System::forEachSuccessor, and gives the same transitions
// in the same order (tests/corpus/move_cache_test.cpp compares the two on the corpus).
#include "semantics/system_impl.h"

namespace rc::semantics::detail {

// The cache is used unless inputs are deferred (replay) or a clock is observed (its flags
// are set by any instance). An instance that uses no shared variable is keyed by its segment
// alone; one that does (it reads the memory or its copies, which other instances' steps and
// the propagation change) by its segment and the tail. One instance without buffers has a
// segment that is the whole state: nothing to share.
void System::chooseLocalMoveCache() {
  const std::size_t n = s_->instances.size();
  cacheMoves_ = options_.cacheLocalMoves && !options_.replay && !options_.observedClock &&
                (n >= 2 || (n == 1 && !layout_.bufferTypes.empty()));
  if (!cacheMoves_) return;
  tables_ = std::vector<LocalMoveTable>(n);  // built in place: the tables are not copyable
  keyedByTail_.assign(n, false);
  for (const auto& users : s_->sharedUsers)
    for (int user : users) keyedByTail_[user] = true;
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
// when the state shows the cache cannot be trusted with this system (a segment decodes to
// another length than skipStack found, or an instance keyed by its segment alone changed the
// tail), which turns the cache off for good: the interpreter then does every state.
LocalEntry* System::localEntry(std::string_view state, int i) {
  LocalMoveTable& table = tables_[i];
  std::string_view key = segments_[i];
  if (keyedByTail_[i]) {
    key_.assign(segments_[i]);
    key_ += canonicalTail_;
    key = key_;
  }
  if (const LocalEntry* found = table.find(key)) return const_cast<LocalEntry*>(found);
  decodeCurrent(state);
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
  bool trusted = true;
  stepper_.moves(current_, i, [&](const LocalMove& m, Config& next) {
    if (!trusted) return;
    if (m.deferred != LocalMove::Deferred::No) {
      trusted = false;
      return;
    }
    LocalEntry::Move move{m, {}, false, {}};
    encodeTail(next, layout_, move.tail);
    move.changesTail = move.tail != canonicalTail_;
    if (!move.changesTail) move.tail.clear();
    if (move.changesTail && !keyedByTail_[i]) {
      trusted = false;
      return;
    }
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
  if (!trusted) {
    cacheMoves_ = false;
    return nullptr;
  }
  return &table.add(key, std::move(e));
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

// System::merge for the tail: `into` takes from `from` (the tail after a move of instance i)
// the shared variables that move changed and instance i's own copies.
void System::mergeTail(Config& into, const Config& from, int i) const {
  for (std::size_t k = 0; k < into.shared.size(); ++k)
    if (from.shared[k] != tail_.shared[k]) into.shared[k] = from.shared[k];
  for (std::size_t k = 0; k < into.copies.size(); ++k)
    if (layout_.copies[k].second == i) into.copies[k] = from.copies[k];
}

// The tail after several instances' moves (a synchronisation, termination, tock), each move's
// own tail (empty: unchanged) merged into this state's as System::merge does.
const std::string& System::mergedTail(std::span<const std::pair<int, const std::string*>> changes) {
  bool any = false;
  for (const auto& [i, tail] : changes) any = any || !tail->empty();
  if (!any) return canonicalTail_;
  mergedTail_ = tail_;
  for (const auto& [i, tail] : changes) {
    if (tail->empty()) continue;
    decodeTail(*tail, layout_, fromTail_);
    mergeTail(mergedTail_, fromTail_, i);
  }
  mergedTailBytes_.clear();
  encodeTail(mergedTail_, layout_, mergedTailBytes_);
  return mergedTailBytes_;
}

// forEachSuccessor from the tables: the same transitions in the same order as the
// interpreter's path in system.cpp, whose steps each part mirrors. False (before any callback)
// when the cache cannot serve this state.
bool System::cachedSuccessors(std::string_view state, check::SuccessorCallback& callback) {
  const int n = static_cast<int>(s_->instances.size());
  // A system whose instances' configurations rarely repeat gains nothing: after enough states,
  // if most look-ups missed, the interpreter does the rest.
  if (++cachedStates_ % 4096 == 0) {
    std::uint64_t hits = 0, misses = 0;
    for (const auto& t : tables_) {
      hits += t.hits();
      misses += t.misses();
    }
    if (hits < misses) {
      cacheMoves_ = false;
      return false;
    }
  }
  currentDecoded_ = false;
  std::size_t pos = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t length = skipStack(state.substr(pos), layout_, i);
    if (length == static_cast<std::size_t>(-1)) return false;
    segments_[i] = state.substr(pos, length);
    pos += length;
  }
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
  // A successor in which only instance i moved: System's emitLocal.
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
  auto emitChosen = [&](check::Label label, const std::string& tail) {
    if (label == check::kTau) internal = true;
    scratch_.clear();
    for (int j = 0; j < n; ++j) scratch_ += chosen_[j] ? *chosen_[j] : chasedSegment(state, j);
    scratch_ += tail;
    callback(label, scratch_);
  };
  auto tailAfter = [&](const LocalEntry::Move& move) -> const std::string& {
    return move.changesTail ? move.tail : canonicalTail_;
  };
  // The tail after `move` with buffer b holding `value` (or empty).
  auto tailWithBuffer = [&](const LocalEntry::Move& move, int b, const std::optional<Value>& value) -> const std::string& {
    if (move.changesTail) decodeTail(move.tail, layout_, fromTail_);
    else fromTail_ = tail_;
    fromTail_.buffers[b] = value;
    changedTail_.clear();
    encodeTail(fromTail_, layout_, changedTail_);
    return changedTail_;
  };

  // With persistent sets, a state that has an instance moving on its own expands that instance
  // alone (system_persistent.cpp): no other transition, synchronisation, propagation or
  // termination of this state is given.
  const int persistent = persistent_ ? persistentInstance() : -1;
  lastReduced_ = persistent >= 0 && !observed_.empty();
  const int first = persistent < 0 ? 0 : persistent;
  const int last = persistent < 0 ? n : persistent + 1;
  for (int i = first; i < last; ++i) {
    for (const LocalEntry::Move& move : entries_[i]->moves) {
      const LocalMove& m = move.move;
      switch (m.kind) {
        case MoveKind::Tau:
          emitLocal(check::kTau, i, move.next, tailAfter(move));
          break;
        case MoveKind::Terminate:
          break;
        case MoveKind::Entered: {
          const int ch = s_->enteredChannels.empty() ? kNone : s_->enteredChannels[i][m.index];
          emitLocal(ch != kNone ? s_->channels[ch].base : check::kTau, i, move.next, tailAfter(move));
          break;
        }
        case MoveKind::Set: {
          std::uint32_t id = eventId(s_->setChannels[m.index], false, m.value);
          if (id != UINT32_MAX) emitLocal(id, i, move.next, tailAfter(move));
          break;
        }
        case MoveKind::Call: {
          const int ch = callChannel(i, m);
          if (ch == kNone) {
            emitLocal(check::kTau, i, move.next, tailAfter(move));
            break;
          }
          std::uint32_t id = eventId(ch, false, m.value);
          if (id != UINT32_MAX) emitLocal(id, i, move.next, tailAfter(move));
          break;
        }
        case MoveKind::Event: {
          const auto* bindings = bindingsOf(i, m);
          if (!bindings || bindings->empty()) {
            emitLocal(check::kTau, i, move.next, tailAfter(move));
            break;
          }
          for (const Binding& b : *bindings) {
            switch (b.kind) {
              case Binding::Kind::Visible: {
                std::uint32_t id = eventId(b.channel, m.out, m.value);
                if (id != UINT32_MAX) emitLocal(id, i, move.next, tailAfter(move));
                break;
              }
              case Binding::Kind::Hidden:
                emitLocal(check::kTau, i, move.next, tailAfter(move));
                break;
              case Binding::Kind::Sync: {
                if (b.peer <= i && b.peer != i) break;  // each pair once, from the lower instance
                for (const LocalEntry::Move& q : entries_[b.peer]->moves) {
                  if (q.move.kind != MoveKind::Event || q.move.out == m.out || q.move.value != m.value) continue;
                  if (s_->defs[q.move.def]->events[q.move.index].name != b.peerEvent) continue;
                  std::fill(chosen_.begin(), chosen_.end(), nullptr);
                  chosen_[i] = &move.next;
                  chosen_[b.peer] = &q.next;
                  // System::emitMove: the tail of this move's `next`, merged with the peer's.
                  if (!move.changesTail && !q.changesTail) {
                    emitChosen(check::kTau, canonicalTail_);
                    continue;
                  }
                  if (move.changesTail) decodeTail(move.tail, layout_, mergedTail_);
                  else mergedTail_ = tail_;
                  if (q.changesTail) decodeTail(q.tail, layout_, fromTail_);
                  else fromTail_ = tail_;
                  mergeTail(mergedTail_, fromTail_, b.peer);
                  mergedTailBytes_.clear();
                  encodeTail(mergedTail_, layout_, mergedTailBytes_);
                  emitChosen(check::kTau, mergedTailBytes_);
                }
                break;
              }
              case Binding::Kind::AsyncSend:
                if (m.out) emitLocal(check::kTau, i, move.next, tailWithBuffer(move, b.buffer, m.value));
                break;
              case Binding::Kind::Discard:
                if (m.out) emitLocal(check::kTau, i, move.next, tailAfter(move));
                break;
              case Binding::Kind::Blocked:
                break;
              case Binding::Kind::AsyncReceive:
                if (m.out || !tail_.buffers[b.buffer] || *tail_.buffers[b.buffer] != m.value) break;
                emitLocal(check::kTau, i, move.next, tailWithBuffer(move, b.buffer, std::nullopt));
                break;
            }
          }
          break;
        }
      }
    }
  }

  if (persistent >= 0) return true;

  // Propagation of shared variables, as in System::forEachSuccessor: only the tail changes.
  std::fill(chosen_.begin(), chosen_.end(), nullptr);
  for (std::size_t k = 0; k < tail_.copies.size(); ++k) {
    const Config::Copy& copy = tail_.copies[k];
    if (!copy.unpublished && !copy.stale) continue;
    const int slot = layout_.copies[k].first;
    mergedTail_ = tail_;
    if (copy.unpublished) {
      mergedTail_.shared[slot] = copy.value;
      mergedTail_.copies[k].unpublished = false;
      for (std::size_t j = 0; j < tail_.copies.size(); ++j)
        if (j != k && layout_.copies[j].first == slot) mergedTail_.copies[j].stale = true;
      mergedTail_.copies[k].stale = false;
    } else {
      mergedTail_.copies[k].value = tail_.shared[slot];
      mergedTail_.copies[k].stale = false;
    }
    mergedTailBytes_.clear();
    encodeTail(mergedTail_, layout_, mergedTailBytes_);
    emitChosen(check::kTau, mergedTailBytes_);
  }

  // Termination: every instance synchronises on `terminate`.
  bool terminating = n > 0;
  for (int i = 0; i < n; ++i) terminating = terminating && entries_[i]->firstTerminate >= 0;
  if (terminating) {
    changes_.clear();
    for (int i = 0; i < n; ++i) {
      const LocalEntry::Move& move = entries_[i]->moves[entries_[i]->firstTerminate];
      chosen_[i] = &move.next;
      changes_.emplace_back(i, &move.tail);
    }
    const std::string& tail = mergedTail(changes_);
    emitChosen(s_->terminateChannel != kNone ? s_->channels[s_->terminateChannel].base : check::kTau, tail);
  }

  bool allDone = n > 0;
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
          encodeTail(combined_, layout_, e.afterTockTail);
          if (e.afterTockTail == canonicalTail_) e.afterTockTail.clear();
        }
      }
      can = e.tock == LocalEntry::Tock::Yes;
    }
    if (can) {
      changes_.clear();
      for (int i = 0; i < n; ++i) changes_.emplace_back(i, &entries_[i]->afterTockTail);
      const std::string& tail = mergedTail(changes_);
      scratch_.clear();
      for (int i = 0; i < n; ++i) scratch_ += entries_[i]->afterTock;
      scratch_ += tail;
      callback(s_->channels[s_->tockChannel].base, scratch_);
    }
  }
  return true;
}

}  // namespace rc::semantics::detail
