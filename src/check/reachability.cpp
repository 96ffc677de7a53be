// Reachability of a state predicate or of a transition label, by BFS: the first state expanded
// that satisfies the predicate (or has such a transition) has a shortest path, because states
// are expanded in discovery order.
#include <fmt/format.h>

#include "check/checks.h"
#include "check/explorer.h"
#include "check/persistent_search.h"

namespace rc::check {

CheckResult checkNoReachableState(TransitionSystem& system, StatePredicate bad,
                                  const CheckOptions& options) {
  Explorer explorer(system, options);
  StateId found = kNoState;
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor>) {
    if (!bad(explorer.store().state(id))) return false;
    found = id;
    return true;
  });
  CheckResult result = explorer.finish(outcome);
  if (found != kNoState) {
    CounterExample example;
    example.path = explorer.pathTo(found);
    example.failure = "a state satisfying the predicate is reachable";
    result.counterExample = std::move(example);
  }
  return result;
}

CheckResult checkNoReachableStateObserving(TransitionSystem& system, StatePredicate bad,
                                           std::vector<std::uint32_t> observed, const CheckOptions& options) {
  system.persistentObserved(std::move(observed));
  CheckResult result = searchPersistentFirst(system, options, /*keepDivergences=*/false,
                                             [&](bool) { return checkNoReachableState(system, bad, options); });
  system.persistentObserved({});
  return result;
}

CheckResult checkNoReachableEvent(TransitionSystem& system, LabelPredicate bad,
                                  const CheckOptions& options) {
  Explorer explorer(system, options);
  StateId source = kNoState;
  Successor offending{};
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor> successors) {
    for (const Successor& successor : successors) {
      if (!bad(successor.label)) continue;
      source = id;
      offending = successor;
      return true;
    }
    return false;
  });
  CheckResult result = explorer.finish(outcome);
  if (source != kNoState) {
    CounterExample example;
    example.path = explorer.pathTo(source);
    example.path.steps.push_back(
        Step{offending.label, std::string(explorer.store().state(offending.target))});
    example.event = offending.label;
    example.failure = fmt::format("{} is reachable", labelName(system, offending.label));
    result.counterExample = std::move(example);
  }
  return result;
}

CheckResult checkDoesNotTerminate(TransitionSystem& system, const CheckOptions& options) {
  // ✓ leads to the state after termination, which has no transitions: persistent sets keep it.
  CheckResult result = searchPersistentFirst(system, options, /*keepDivergences=*/false, [&](bool) {
    return checkNoReachableEvent(system, [](Label label) { return label == kTick; }, options);
  });
  if (result.counterExample)
    result.counterExample->failure = "the process can terminate (✓ is reachable)";
  return result;
}

}  // namespace rc::check
