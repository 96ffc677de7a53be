// Timelock freedom (semantics.md §10.1): RUN({tock}) ||| CHAOS(Σ∖{tock}) ⊑F P. The
// specification's stable states accept tock and refuse anything else, and it never terminates,
// so P passes exactly when no reachable state is stable (no τ) without a tock transition, and
// no reachable state can do ✓ (a ✓ is a trace the specification lacks). Divergence does not
// matter in the stable-failures model. clocks8 (corpus) replaces termination by a timed STOP
// before this check, which is consistent with counting ✓ as a violation.
#include <fmt/format.h>

#include "check/checks.h"
#include "check/explorer.h"

namespace rc::check {

CheckResult checkTimelockFree(TransitionSystem& system, const CheckOptions& options) {
  const std::optional<EventId> tock = system.tockEvent();
  if (!tock) {
    CheckResult result;
    result.verdict = Verdict::Error;
    result.message = "timelock freedom needs a timed system, and this one has no tock event";
    return result;
  }
  Explorer explorer(system, options);
  StateId culprit = kNoState;
  std::optional<Successor> termination;
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor> successors) {
    bool stable = true, canTock = false;
    for (const Successor& successor : successors) {
      if (successor.label == kTick) {
        culprit = id;
        termination = successor;
        return true;
      }
      stable = stable && successor.label != kTau;
      canTock = canTock || successor.label == *tock;
    }
    if (stable && !canTock) {
      culprit = id;
      return true;
    }
    return false;
  });
  CheckResult result = explorer.finish(outcome);
  if (culprit == kNoState) return result;
  CounterExample example;
  example.path = explorer.pathTo(culprit);
  if (termination) {
    example.path.steps.push_back(
        Step{kTick, std::string(explorer.store().state(termination->target))});
    example.failure = "the process terminates (✓), which refuses tock for ever: timelock";
  } else {
    example.event = *tock;
    example.failure = "timelock: a stable state refuses tock";
  }
  result.counterExample = std::move(example);
  return result;
}

}  // namespace rc::check
