// Divergence freedom: explore everything, record τ edges, and look for a τ-cycle with Tarjan's
// algorithm (internal_cycles.h). The counter-example is a lasso: a shortest path to the state
// on a τ-cycle discovered first, then a shortest τ-cycle through it.
#include "check/checks.h"
#include "check/explorer.h"
#include "check/internal_cycles.h"

namespace rc::check {

CheckResult checkDivergenceFree(TransitionSystem& system, const CheckOptions& options) {
  Explorer explorer(system, options);
  InternalCycles taus;
  std::vector<Successor> tauEdges;
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor> successors) {
    tauEdges.clear();
    for (const Successor& successor : successors)
      if (successor.label == kTau) tauEdges.push_back(successor);
    taus.addState(id, tauEdges);
    return false;
  });
  CheckResult result = explorer.finish(outcome);
  if (outcome != Explorer::Outcome::Exhausted) return result;
  if (auto lasso = taus.find()) {
    result.verdict = Verdict::Fails;
    result.counterExample =
        InternalCycles::counterExample(explorer, *lasso, "divergence: a τ-cycle is reachable");
  }
  return result;
}

}  // namespace rc::check
