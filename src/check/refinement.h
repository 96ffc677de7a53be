// Refinement checking as FDR does it (semantics.md §11-§12): the specification is normalised
// (subset construction over τ-closures, normalise.h), then the pairs (normal node,
// implementation state) are explored breadth first from the initial pair, so a violation found
// has a shortest trace. docs/check-library.md ("Refinement") gives the exact clauses.
//
// The two systems have separate alphabets and are matched BY NAME: an implementation event the
// specification's alphabet lacks is never allowed by it; a specification event the
// implementation lacks is always refused by it. `tock` is each system's tockEvent() (or, when it
// reports none, its event called "tock").
#pragma once

#include <string_view>

#include "check/check_result.h"
#include "check/transition_system.h"

namespace rc::check {

enum class RefinementModel {
  Traces,               // [T=
  Failures,             // [F=  stable failures
  FailuresDivergences,  // [FD=
  TickTock,             // tick-tock (semantics.md §12): refusals before every tock and at the end
};

std::string_view refinementModelName(RefinementModel model);  // "traces", "failures", ...

// `spec ⊑M impl`. Holds, Fails (counter-example: a behaviour of `impl`, with its states, and
// `failure` saying which clause failed), or Error (a limit or a cancellation; the limits apply
// to the specification's states and to the pairs separately). Statistics count pairs; their
// memory includes the normal form.
CheckResult checkRefinement(TransitionSystem& spec, TransitionSystem& impl, RefinementModel model,
                            const CheckOptions& options = {});

// Both directions: `first ⊑M second` and `second ⊑M first`, in that order.
struct EquivalenceResult {
  enum class Failed {
    Neither,                  // equivalent (or an Error: see result)
    SecondDoesNotRefineFirst, // first ⊑ second fails: the counter-example is a behaviour of second
    FirstDoesNotRefineSecond, // second ⊑ first fails: the counter-example is a behaviour of first
  };
  CheckResult result;  // statistics of both checks added; message names the failed direction
  Failed failed = Failed::Neither;
};
EquivalenceResult checkEquivalence(TransitionSystem& first, TransitionSystem& second,
                                   RefinementModel model, const CheckOptions& options = {});

}  // namespace rc::check
