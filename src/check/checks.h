// The checks of RoboChart assertions that need no specification process (semantics.md §10-§11,
// decisions.md §5), each a breadth-first search over any TransitionSystem. Every check returns
// Holds or Fails (with a counter-example whose trace is a shortest one) or Error (a limit, a
// cancellation, or a check that does not apply, e.g. a timed check on an untimed system).
// docs/check-library.md explains each method.
#pragma once

#include <string_view>

#include "check/check_result.h"
#include "check/transition_system.h"

namespace rc::check {

// Semantic model of a check, as in FDR's `[F]` / `[FD]` annotations.
enum class Model { Failures, FailuresDivergences };

using StatePredicate = FunctionRef<bool(std::string_view)>;
using LabelPredicate = FunctionRef<bool(Label)>;

// Holds when no reachable state satisfies `bad`; fails with a shortest path to one. ("S is
// reachable in M" is this check's negation, with the counter-example as witness.)
CheckResult checkNoReachableState(TransitionSystem& system, StatePredicate bad,
                                  const CheckOptions& options = {});

// The same, on persistent sets first (CheckOptions::persistentSets) when `bad` reads only the
// components `observed` of a state (splitState's parts; TransitionSystem::persistentObserved):
// an unreachable predicate is decided on the reduced system; a reachable one is searched again
// in full for a shortest path.
CheckResult checkNoReachableStateObserving(TransitionSystem& system, StatePredicate bad,
                                           std::vector<std::uint32_t> observed, const CheckOptions& options);

// Holds when no reachable transition has a label satisfying `bad`; fails with a shortest path
// ending in such a transition.
CheckResult checkNoReachableEvent(TransitionSystem& system, LabelPredicate bad,
                                  const CheckOptions& options = {});

// FDR's `P :[deadlock free [M]]`: no reachable state without transitions. A state reached by ✓
// has none, so successful termination counts as deadlock (semantics.md §10.2). In the FD model
// (FDR's default) a reachable τ-cycle fails the check too.
CheckResult checkDeadlockFree(TransitionSystem& system, const CheckOptions& options = {},
                              Model model = Model::FailuresDivergences);

// FDR's `P :[divergence free]`: no reachable τ-cycle. Counter-example: a lasso.
CheckResult checkDivergenceFree(TransitionSystem& system, const CheckOptions& options = {});

// FDR's `P :[deterministic [FD]]`: divergence free, and no trace s and event a (✓ included)
// with s^<a> a trace and (s, {a}) a stable failure. Searched on pairs of states reached by the
// same trace (no normalisation).
CheckResult checkDeterministic(TransitionSystem& system, const CheckOptions& options = {});

// `terminates` (decisions.md §5): P;RUN({r}) is deadlock free in FD (P never stops except by
// terminating, and does not diverge) and P can terminate.
CheckResult checkTerminates(TransitionSystem& system, const CheckOptions& options = {});

// `does not terminate`: no reachable ✓.
CheckResult checkDoesNotTerminate(TransitionSystem& system, const CheckOptions& options = {});

// Timelock freedom (semantics.md §10.1): RUN({tock}) ||| CHAOS(Σ∖{tock}) ⊑F P — no reachable
// stable state refuses tock, and P never terminates. Error on an untimed system.
CheckResult checkTimelockFree(TransitionSystem& system, const CheckOptions& options = {});

// Timed deadlock freedom (semantics.md §10.1, the slow-abstraction check): no reachable state
// from which time can pass forever (through states offering tock and nothing else) or τ can
// run forever. Termination and untimed deadlock do not violate it. Error on an untimed system.
CheckResult checkTimedDeadlockFree(TransitionSystem& system, const CheckOptions& options = {});

}  // namespace rc::check
