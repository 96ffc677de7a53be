// Timed deadlock freedom (semantics.md §10.1): RoboTool renames tock to {tock, tock'}, gives
// every other event (and τ, ✓) priority over tock, hides tock and checks divergence freedom.
// On the LTS that is: the hidden tock survives the priority only in a state whose transitions
// are all tock, and tock' keeps every timed behaviour reachable. So the check fails exactly when
// a cycle of "internal" transitions is reachable, where internal means τ, or tock taken from a
// state that offers tock and nothing else. Termination or a deadlock (no transitions) is not a
// cycle, so neither violates it.
#include "check/checks.h"
#include "check/explorer.h"
#include "check/internal_cycles.h"

namespace rc::check {

CheckResult checkTimedDeadlockFree(TransitionSystem& system, const CheckOptions& options) {
  const std::optional<EventId> tock = system.tockEvent();
  if (!tock) {
    CheckResult result;
    result.verdict = Verdict::Error;
    result.message = "timed deadlock freedom needs a timed system, and this one has no tock event";
    return result;
  }
  Explorer explorer(system, options);
  InternalCycles cycles;
  std::vector<Successor> internalEdges;
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor> successors) {
    bool onlyTock = !successors.empty();
    for (const Successor& successor : successors) onlyTock = onlyTock && successor.label == *tock;
    internalEdges.clear();
    for (const Successor& successor : successors)
      if (successor.label == kTau || onlyTock) internalEdges.push_back(successor);
    cycles.addState(id, internalEdges);
    return false;
  });
  CheckResult result = explorer.finish(outcome);
  if (outcome != Explorer::Outcome::Exhausted) return result;
  if (auto lasso = cycles.find()) {
    bool timePasses = false;
    for (const auto& step : lasso->loop) timePasses = timePasses || step.first == *tock;
    result.verdict = Verdict::Fails;
    result.counterExample = InternalCycles::counterExample(
        explorer, *lasso,
        timePasses ? "timed deadlock: from here time passes for ever and no other event is ever possible"
                   : "timed deadlock: a τ-cycle is reachable (time can never pass again)");
  }
  return result;
}

}  // namespace rc::check
