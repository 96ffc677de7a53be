// Persistent sets for deadlock searches (check::TransitionSystem::persistentSets; docs/
// semantics-library.md "Persistent sets").
//
// In the untimed semantics, an instance whose every move from its segment is its own — an
// internal step or an event no other instance takes part in, reading and writing no shared
// variable, not terminating — has moves that nothing else can enable, disable or change: other
// instances cannot touch its segment, and their moves commute with its moves. Its moves alone
// are then a persistent set (Valmari's stubborn sets for deadlocks): along any path of the
// full system one of them stays possible until taken, so every reachable state without
// transitions is still reached when each state expands only that instance. A controller of
// independent counters then has as many states as one counter's steps, not their product.
//
// Persistent sets alone may lose τ-cycles (a divergence of one instance is ignored while
// another loops on its own). The FD deadlock check needs them, so there the system reduces only
// where mayDivergeAlone() has shown that no τ-cycle can be reachable at all.
#include "semantics/system_impl.h"

namespace rc::semantics::detail {

bool System::persistentSets(bool on, bool keepDivergences) {
  persistent_ = false;
  if (!on) return false;
  // Time (tock synchronises every instance), replay and observed clocks are outside the
  // argument; a single instance has nothing to leave out.
  if (options_.timed || options_.replay || options_.observedClock || s_->instances.size() < 2 || !cacheMoves_)
    return false;
  if (keepDivergences && mayDivergeAlone()) return false;
  persistent_ = true;
  return true;
}

// Is instance i's entry a persistent set on its own: only moves of its own, at least one of
// which is a transition? Kept in the entry, which for such an instance depends on its segment
// alone.
bool System::isPersistent(int i) {
  LocalEntry& e = *entries_[i];
  if (e.persistent != LocalEntry::Persistent::Unknown) return e.persistent == LocalEntry::Persistent::Yes;
  auto decide = [&]() {
    if (keyedByTail_[i] || e.done || e.mayChase || e.firstTerminate >= 0) return false;
    bool transition = false;
    for (const LocalEntry::Move& move : e.moves) {
      const MoveNature nature = natureOf(i, move.move);
      if (!nature.own) return false;
      transition = transition || nature.transition;
    }
    return transition;
  };
  const bool yes = decide();
  e.persistent = yes ? LocalEntry::Persistent::Yes : LocalEntry::Persistent::No;
  return yes;
}

// The instance whose moves alone this state expands (the first that qualifies, so the choice is
// a function of the state), or -1 for all of them. An observed instance never qualifies: its
// moves may change what the reachability predicate sees.
int System::persistentInstance() {
  const int n = static_cast<int>(s_->instances.size());
  unsigned skip = persistentSkip_;
  for (int i = 0; i < n; ++i)
    if ((observed_.empty() || !observed_[i]) && isPersistent(i) && skip-- == 0) return i;
  return -1;
}

// Reachability (check/transition_system.h): with observed instances, a persistent set made of
// another instance's moves changes nothing the predicate reads (visibility), and the search's
// cycle proviso keeps the observed instances from being left behind forever (ignoring), so
// every reachable state the predicate accepts is still reached.
void System::persistentObserved(std::vector<std::uint32_t> parts) {
  observed_.assign(s_->instances.size(), false);
  for (std::uint32_t p : parts)
    if (p < observed_.size()) observed_[p] = true;
  if (parts.empty()) observed_.clear();
}

void System::forEachSuccessorSkipping(std::string_view state, unsigned skip, check::SuccessorCallback callback) {
  persistentSkip_ = skip;
  forEachSuccessor(state, callback);
  persistentSkip_ = 0;
}

// Could some instance's moves form a τ-cycle? A reachable τ-cycle of the system returns every
// instance that moves in it to its segment, through moves each of which is internal at system
// level (a τ, a hidden event, a synchronisation, a buffer's send or receive). Each instance's
// segments in reachable states are among those it reaches on its own, assuming every partner
// and buffer always ready — its moves depend on its segment alone when it uses no shared
// variable. So if no instance has a cycle of possibly-internal moves among the segments it
// reaches alone, the system has no reachable τ-cycle. Decided once per system; "yes" whenever
// the analysis cannot tell (shared variables, too many segments, an evaluation error).
bool System::mayDivergeAlone() {
  if (divergence_ != Divergence::Unknown) return divergence_ == Divergence::Possible;
  divergence_ = Divergence::Possible;
  for (std::size_t i = 0; i < keyedByTail_.size(); ++i)
    if (keyedByTail_[i]) return true;

  std::string initial;
  initialState(initial);
  std::vector<std::string_view> parts;
  if (!splitState(initial, parts) || parts.size() != s_->instances.size() + 1) return true;

  // The configurations met are ones a search may never reach: their values are not reported,
  // and a stepper of its own keeps any error from the search's.
  inst_.domain().muteNotes(true);
  MachineStepper analyser(makeSetup());
  // The analysis costs at most this much (a fraction of a second): beyond it, "may diverge".
  constexpr std::size_t kMaxSegments = std::size_t{1} << 15;
  constexpr std::size_t kMaxMoves = std::size_t{1} << 18;
  std::size_t segments = 0, movesSeen = 0;
  bool cycle = false, unknown = false;
  for (std::size_t k = 0; k < s_->instances.size() && !cycle && !unknown; ++k) {
    const int instance = static_cast<int>(k);
    const std::size_t begin = static_cast<std::size_t>(parts[k].data() - initial.data());
    const std::string prefix = initial.substr(0, begin);
    const std::string suffix = initial.substr(begin + parts[k].size());
    std::unordered_map<std::string, int> ids;
    std::vector<std::string> order;
    std::vector<std::vector<int>> internalEdges;
    auto idOf = [&](const std::string& segment) {
      auto [it, fresh] = ids.emplace(segment, static_cast<int>(order.size()));
      if (fresh) {
        order.push_back(segment);
        internalEdges.emplace_back();
      }
      return it->second;
    };
    idOf(std::string(parts[k]));
    Config c;
    std::string bytes, next;
    for (std::size_t at = 0; at < order.size(); ++at) {
      if (++segments > kMaxSegments) {
        unknown = true;
        break;
      }
      bytes = prefix + order[at] + suffix;
      decodeConfig(bytes, layout_, c);
      analyser.beginState(c);
      analyser.moves(c, instance, [&](const LocalMove& m, Config& after) {
        if (unknown) return;
        if (++movesSeen > kMaxMoves || order.size() > kMaxSegments) {
          unknown = true;
          return;
        }
        next.clear();
        encodeStack(after.instances[k], next);
        const int to = idOf(next);
        if (natureOf(instance, m).mayBeInternal) internalEdges[at].push_back(to);
      });
      if (unknown || analyser.error()) {
        unknown = true;
        break;
      }
    }
    if (unknown) break;
    // A cycle among the internal edges: depth-first, iteratively (0 new, 1 on the path, 2 done).
    std::vector<std::uint8_t> colour(order.size(), 0);
    std::vector<std::pair<int, std::size_t>> path;
    for (std::size_t root = 0; root < order.size() && !cycle; ++root) {
      if (colour[root] != 0) continue;
      path.emplace_back(static_cast<int>(root), 0);
      colour[root] = 1;
      while (!path.empty() && !cycle) {
        auto& [node, edge] = path.back();
        if (edge == internalEdges[node].size()) {
          colour[node] = 2;
          path.pop_back();
          continue;
        }
        const int to = internalEdges[node][edge++];
        if (colour[to] == 1) cycle = true;
        else if (colour[to] == 0) {
          colour[to] = 1;
          path.emplace_back(to, 0);
        }
      }
    }
  }
  inst_.domain().muteNotes(false);
  if (!cycle && !unknown) divergence_ = Divergence::Impossible;
  return divergence_ == Divergence::Possible;
}

// What a move of the instance is at system level, as both the persistent sets and the
// divergence analysis need it (the emission itself is cachedSuccessors' and forEachSuccessor's):
// `own` — no other instance or buffer takes part; `transition` — it can be a transition of the
// system on its own; `mayBeInternal` — it could be a τ, whatever the partners do.
System::MoveNature System::natureOf(int i, const LocalMove& m) {
  switch (m.kind) {
    case MoveKind::Tau: return {true, true, true};
    case MoveKind::Terminate: return {false, true, true};  // every instance terminates together
    case MoveKind::Entered: {
      const bool hidden = s_->enteredChannels.empty() || s_->enteredChannels[i][m.index] == kNone;
      return {true, true, hidden};
    }
    case MoveKind::Set: return {true, eventId(s_->setChannels[m.index], false, m.value) != UINT32_MAX, false};
    case MoveKind::Call: {
      const int ch = callChannel(i, m);
      return {true, ch == kNone || eventId(ch, false, m.value) != UINT32_MAX, ch == kNone};
    }
    case MoveKind::Event: {
      const auto* bindings = bindingsOf(i, m);
      if (!bindings || bindings->empty()) return {true, true, true};
      MoveNature nature{true, false, false};
      for (const Binding& b : *bindings) {
        switch (b.kind) {
          case Binding::Kind::Visible:
            nature.transition = nature.transition || eventId(b.channel, m.out, m.value) != UINT32_MAX;
            break;
          case Binding::Kind::Hidden:
            nature.transition = true;
            nature.mayBeInternal = true;
            break;
          case Binding::Kind::Discard:
            nature.transition = nature.transition || m.out;
            nature.mayBeInternal = true;
            break;
          case Binding::Kind::Blocked: break;  // never happens, whatever others do
          // A partner or a buffer decides whether these happen.
          case Binding::Kind::Sync:
          case Binding::Kind::AsyncSend:
          case Binding::Kind::AsyncReceive:
            nature.own = false;
            nature.mayBeInternal = true;
            break;
        }
      }
      return nature;
    }
  }
  return {false, true, true};
}

}  // namespace rc::semantics::detail
