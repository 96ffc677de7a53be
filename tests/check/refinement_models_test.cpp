// Refinement in each model on tiny hand-made processes: for every model a pair that separates
// it from the next weaker one, refinement of processes by themselves, specifications that
// need the subset construction, and Roscoe's treatment of ✓. Each test derives its verdict from
// the definitions (semantics.md §11-§12, docs/check-library.md "Refinement"). State numbers are
// LTS indices; "τ" and "✓" are the special labels.
#include "check/refinement.h"

#include <gtest/gtest.h>

#include "check/hand_made_systems.h"

namespace rc::check {
namespace {

using testing::traceNames;
using Names = std::vector<std::string>;
using M = RefinementModel;

struct NamedEdge {
  ExplicitLts::StateIndex from;
  const char* label;  // an event name, "τ" or "✓"
  ExplicitLts::StateIndex to;
};

// An LTS with `states` states (0 initial); events are added in order of first use, so two
// systems built from the same names usually get different ids, which the by-name matching
// must not mind. An event called "tock" is the system's tock.
ExplicitLts lts(std::size_t states, std::initializer_list<NamedEdge> edges) {
  ExplicitLts result;
  for (std::size_t i = 0; i < states; ++i) result.addState();
  for (const NamedEdge& edge : edges) {
    const std::string name = edge.label;
    Label label;
    if (name == "τ") {
      label = kTau;
    } else if (name == "✓") {
      label = kTick;
    } else if (auto found = result.findEvent(name)) {
      label = *found;
    } else {
      label = result.addEvent(name);
      if (name == "tock") result.setTock(label);
    }
    result.addTransition(edge.from, label, edge.to);
  }
  return result;
}

Verdict refines(ExplicitLts spec, ExplicitLts impl, M model) {
  return checkRefinement(spec, impl, model).verdict;
}

// ------------------------------------------------------------------------------ processes

ExplicitLts stop() { return lts(1, {}); }
ExplicitLts skip() { return lts(2, {{0, "✓", 1}}); }
ExplicitLts div() { return lts(1, {{0, "τ", 0}}); }
ExplicitLts aStop() { return lts(2, {{0, "a", 1}}); }
// a -> STOP |~| STOP
ExplicitLts aStopOrStop() { return lts(4, {{0, "τ", 1}, {0, "τ", 2}, {1, "a", 3}}); }
// a -> STOP |~| DIV
ExplicitLts aStopOrDiv() { return lts(4, {{0, "τ", 1}, {0, "τ", 3}, {1, "a", 2}, {3, "τ", 3}}); }
// a -> (b -> STOP [] c -> STOP)
ExplicitLts aThenBOrC() { return lts(4, {{0, "a", 1}, {1, "b", 2}, {1, "c", 3}}); }
// a -> b -> STOP [] a -> c -> STOP: after <a> the spec is in {1} or {2}.
ExplicitLts aThenBOrAThenC() { return lts(5, {{0, "a", 1}, {0, "a", 2}, {1, "b", 3}, {2, "c", 4}}); }
// RUN({a, b}) and a two-state process alternating a and b.
ExplicitLts runAB() { return lts(1, {{0, "a", 0}, {0, "b", 0}}); }
ExplicitLts alternateAB() { return lts(2, {{0, "a", 1}, {1, "b", 0}}); }
// a -> STOP [] SKIP, and a -> STOP |~| SKIP.
ExplicitLts aStopChoiceSkip() { return lts(3, {{0, "a", 1}, {0, "✓", 2}}); }
ExplicitLts aStopOrSkip() { return lts(5, {{0, "τ", 1}, {0, "τ", 2}, {1, "a", 3}, {2, "✓", 4}}); }

std::vector<ExplicitLts (*)()> allProcesses() {
  return {stop, skip, div, aStop, aStopOrStop, aStopOrDiv, aThenBOrC, aThenBOrAThenC, runAB,
          alternateAB, aStopChoiceSkip, aStopOrSkip};
}

// ------------------------------------------------------------------------- self refinement

TEST(Refinement, EveryProcessRefinesItselfInEveryModel) {
  for (auto make : allProcesses())
    for (M model : {M::Traces, M::Failures, M::FailuresDivergences, M::TickTock}) {
      ExplicitLts spec = make(), impl = make();
      const CheckResult result = checkRefinement(spec, impl, model);
      EXPECT_EQ(result.verdict, Verdict::Holds) << refinementModelName(model) << "\n"
                                                << (result.counterExample ? result.counterExample->failure : "");
    }
}

// ------------------------------------------------------------- separating the models

TEST(Refinement, TracesButNotFailures) {
  // a -> STOP ⊑T a -> STOP ⊓ STOP (same traces), but the impl can refuse a at once: its
  // stable state 2 offers nothing, and the spec's only acceptance after <> is {a}.
  EXPECT_EQ(refines(aStop(), aStopOrStop(), M::Traces), Verdict::Holds);
  ExplicitLts spec = aStop(), impl = aStopOrStop();
  const CheckResult result = checkRefinement(spec, impl, M::Failures);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(result.counterExample->failure,
            "refusal {a} after <> is not allowed: the specification must accept one of {a}");
  EXPECT_EQ(testing::pathStates(result.counterExample->path), (std::vector<ExplicitLts::StateIndex>{0, 2}));
  EXPECT_EQ(refines(aStop(), aStopOrStop(), M::FailuresDivergences), Verdict::Fails);
  // The converse holds everywhere: a -> STOP is more deterministic.
  for (M model : {M::Traces, M::Failures, M::FailuresDivergences, M::TickTock})
    EXPECT_EQ(refines(aStopOrStop(), aStop(), model), Verdict::Holds);
}

TEST(Refinement, FailuresButNotFailuresDivergences) {
  // a -> STOP ⊓ DIV: same traces as a -> STOP, and its stable states (1: {a}, 2: {}) are the
  // spec's; F ignores the τ-loop at 3, FD does not: divergence after <>.
  EXPECT_EQ(refines(aStop(), aStopOrDiv(), M::Traces), Verdict::Holds);
  EXPECT_EQ(refines(aStop(), aStopOrDiv(), M::Failures), Verdict::Holds);
  ExplicitLts spec = aStop(), impl = aStopOrDiv();
  const CheckResult result = checkRefinement(spec, impl, M::FailuresDivergences);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(result.counterExample->failure.rfind("divergence after <> not allowed", 0), 0u);
  EXPECT_EQ(testing::pathStates(result.counterExample->path), (std::vector<ExplicitLts::StateIndex>{0, 3}));
  EXPECT_EQ(testing::stepLabels(impl, result.counterExample->loop), (Names{"τ"}));
}

TEST(Refinement, DivergentSpecificationAllowsEverythingBelowItInFailuresDivergences) {
  // DIV is the bottom of FD: it is refined by anything. In F it is refined only by processes
  // with its traces and no stable state (DIV has no stable failures).
  for (auto make : allProcesses()) EXPECT_EQ(refines(div(), make(), M::FailuresDivergences), Verdict::Holds);
  EXPECT_EQ(refines(div(), aStop(), M::Failures), Verdict::Fails);
  EXPECT_EQ(refines(div(), stop(), M::Traces), Verdict::Holds);
  ExplicitLts spec = div(), impl = stop();
  const CheckResult result = checkRefinement(spec, impl, M::Failures);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_NE(result.counterExample->failure.find("the specification has no stable state after that trace"),
            std::string::npos);
  // a -> DIV: after <a> nothing is checked, so a -> (b -> STOP ⊓ DIV) refines it in FD only.
  ExplicitLts aDiv = lts(2, {{0, "a", 1}, {1, "τ", 1}});
  ExplicitLts anything = lts(4, {{0, "a", 1}, {1, "τ", 2}, {1, "τ", 3}, {2, "b", 2}, {3, "τ", 3}});
  EXPECT_EQ(checkRefinement(aDiv, anything, M::FailuresDivergences).verdict, Verdict::Holds);
  EXPECT_EQ(checkRefinement(aDiv, anything, M::Traces).verdict, Verdict::Fails);
}

// The tick-tock separation. Spec: 0 -τ-> 1 and 0 -τ-> 2; 1 -tock-> 3 (a timelocked STOP);
// 2 -a-> 4, 2 -tock-> 5 -b-> 6. "If a was refused during the first time unit, nothing more
// happens." Impl: tock -> b -> STOP. Traces agree (<tock, b> via 2); the stable failures agree
// (after <> the spec can accept just {tock} at 1; after <tock> the spec node {3, 5} accepts {}
// or {b}); no divergence. But the impl refused a before its tock, and the only spec state
// that refuses a and can tock is 1, after whose tock b is impossible.
ExplicitLts refusalMattersSpec() {
  return lts(7, {{0, "τ", 1}, {0, "τ", 2}, {1, "tock", 3}, {2, "a", 4}, {2, "tock", 5}, {5, "b", 6}});
}
ExplicitLts tockThenB() { return lts(3, {{0, "tock", 1}, {1, "b", 2}}); }

TEST(Refinement, FailuresDivergencesButNotTickTock) {
  EXPECT_EQ(refines(refusalMattersSpec(), tockThenB(), M::Traces), Verdict::Holds);
  EXPECT_EQ(refines(refusalMattersSpec(), tockThenB(), M::Failures), Verdict::Holds);
  EXPECT_EQ(refines(refusalMattersSpec(), tockThenB(), M::FailuresDivergences), Verdict::Holds);
  ExplicitLts spec = refusalMattersSpec(), impl = tockThenB();
  const CheckResult result = checkRefinement(spec, impl, M::TickTock);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(impl, result.counterExample->path), (Names{"tock", "b"}));
  EXPECT_EQ(result.counterExample->failure, "the specification does not allow event b after <tock>");
  // An impl that offers a while time passes is fine: its refusal before tock is {}.
  ExplicitLts patient = lts(4, {{0, "a", 3}, {0, "tock", 1}, {1, "b", 2}});
  EXPECT_EQ(checkRefinement(spec, patient, M::TickTock).verdict, Verdict::Holds);
}

TEST(Refinement, RefusalBeforeTockThatNoSpecificationStateMakes) {
  // Spec: 0 -τ-> 1 (timelocked: refuses everything, tock included) and 0 -τ-> 2 offering
  // {a, tock}, 2 -tock-> 0. Impl: RUN({tock}). F holds (the spec can be stable refusing
  // everything, at 1); in tick-tock the impl's refusal {a} before tock is one only 1 makes,
  // and 1 cannot tock.
  ExplicitLts spec = lts(4, {{0, "τ", 1}, {0, "τ", 2}, {2, "a", 3}, {2, "tock", 0}});
  ExplicitLts impl = lts(1, {{0, "tock", 0}});
  EXPECT_EQ(checkRefinement(spec, impl, M::Failures).verdict, Verdict::Holds);
  const CheckResult result = checkRefinement(spec, impl, M::TickTock);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(impl, result.counterExample->path), (Names{"tock"}));
  EXPECT_EQ(result.counterExample->event, std::optional<Label>(0));
  EXPECT_EQ(result.counterExample->failure.rfind("refusal {a} before tock after <> is not allowed", 0), 0u)
      << result.counterExample->failure;
}

TEST(Refinement, TickTockChecksTheFinalRefusalToo) {
  // RUN({tock}) cannot refuse tock; STOP (a timelock) does: failures and tick-tock fail,
  // traces holds.
  ExplicitLts runTock = lts(1, {{0, "tock", 0}});
  EXPECT_EQ(refines(runTock, stop(), M::Traces), Verdict::Holds);
  EXPECT_EQ(refines(runTock, stop(), M::Failures), Verdict::Fails);
  ExplicitLts spec = runTock, impl = stop();
  const CheckResult result = checkRefinement(spec, impl, M::TickTock);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(result.counterExample->failure,
            "refusal {tock} after <> is not allowed: the specification must accept one of {tock}");
}

// ------------------------------------------------------------- the subset construction

TEST(Refinement, NondeterministicSpecificationIsNormalised) {
  // Both have traces {<>, <a>, <a,b>, <a,c>}. After <a> the nondeterministic one may accept
  // only {b} or only {c}; the deterministic one accepts {b, c}.
  EXPECT_EQ(refines(aThenBOrAThenC(), aThenBOrC(), M::Traces), Verdict::Holds);
  EXPECT_EQ(refines(aThenBOrC(), aThenBOrAThenC(), M::Traces), Verdict::Holds);
  EXPECT_EQ(refines(aThenBOrAThenC(), aThenBOrC(), M::Failures), Verdict::Holds);
  ExplicitLts spec = aThenBOrC(), impl = aThenBOrAThenC();
  const CheckResult result = checkRefinement(spec, impl, M::Failures);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  // BFS reaches impl state 1 (offering b) first, so the refusal is {c}.
  EXPECT_EQ(result.counterExample->failure,
            "refusal {c} after <a> is not allowed: the specification must accept one of {b, c}");
  // A spec whose normal node after <a> merges two states still allows both continuations.
  ExplicitLts aThenC = lts(3, {{0, "a", 1}, {1, "c", 2}});
  EXPECT_EQ(refines(aThenBOrAThenC(), aThenC, M::Failures), Verdict::Holds);
}

TEST(Refinement, EventsAreMatchedByName) {
  // The spec knows x, a, b in that order; the impl only a and b, added the other way round.
  ExplicitLts spec = lts(3, {{0, "x", 0}, {0, "a", 1}, {1, "b", 2}});
  ExplicitLts impl = lts(3, {{1, "b", 2}, {0, "a", 1}});
  EXPECT_EQ(checkRefinement(spec, impl, M::Traces).verdict, Verdict::Holds);
  // An event outside the spec's alphabet is never allowed.
  ExplicitLts foreign = lts(2, {{0, "z", 1}});
  const CheckResult result = checkRefinement(spec, foreign, M::Traces);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(result.counterExample->failure, "the specification does not allow event z after <>");
  // A spec event the impl lacks is refused by it: the spec's initial state accepts {x, a}.
  const CheckResult refusal = checkRefinement(spec, impl, M::Failures);
  ASSERT_EQ(refusal.verdict, Verdict::Fails);
  EXPECT_EQ(refusal.counterExample->failure,
            "refusal {x} after <> is not allowed: the specification must accept one of {x, a}");
}

// ------------------------------------------------------------------------------------ ✓

TEST(Refinement, TerminationFollowsRoscoe) {
  // SKIP cannot refuse ✓, STOP can: STOP ⊑T-refines SKIP's traces but not its failures.
  EXPECT_EQ(refines(skip(), stop(), M::Traces), Verdict::Holds);
  ExplicitLts spec = skip(), impl = stop();
  const CheckResult result = checkRefinement(spec, impl, M::Failures);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(result.counterExample->failure,
            "refusal {✓} after <> is not allowed: the specification must accept one of {✓}");
  // SKIP terminates where STOP does not.
  ExplicitLts stopSpec = stop(), skipImpl = skip();
  const CheckResult tick = checkRefinement(stopSpec, skipImpl, M::Traces);
  ASSERT_EQ(tick.verdict, Verdict::Fails);
  EXPECT_EQ(tick.counterExample->failure, "the specification does not allow event ✓ after <>");
  // A state that can do ✓ may refuse every ordinary event: SKIP refines a -> STOP [] SKIP in
  // every model, and a -> STOP [] SKIP refines a -> STOP |~| SKIP.
  for (M model : {M::Traces, M::Failures, M::FailuresDivergences, M::TickTock}) {
    EXPECT_EQ(refines(aStopChoiceSkip(), skip(), model), Verdict::Holds) << refinementModelName(model);
    EXPECT_EQ(refines(aStopOrSkip(), aStopChoiceSkip(), model), Verdict::Holds) << refinementModelName(model);
  }
  // But a -> STOP |~| SKIP can refuse ✓ (stable at 1 offering a), which [] SKIP cannot.
  ExplicitLts choice = aStopChoiceSkip(), orSkip = aStopOrSkip();
  const CheckResult refusal = checkRefinement(choice, orSkip, M::Failures);
  ASSERT_EQ(refusal.verdict, Verdict::Fails);
  EXPECT_EQ(refusal.counterExample->failure,
            "refusal {✓} after <> is not allowed: the specification must accept one of {✓}");
  // Nothing is checked after ✓: the terminated state refuses everything, which is allowed.
  EXPECT_EQ(refines(skip(), skip(), M::Failures), Verdict::Holds);
}

TEST(Refinement, TraceModelIgnoresRefusalsAndDivergence) {
  EXPECT_EQ(refines(runAB(), alternateAB(), M::Traces), Verdict::Holds);
  EXPECT_EQ(refines(runAB(), alternateAB(), M::Failures), Verdict::Fails);
  EXPECT_EQ(refines(alternateAB(), runAB(), M::Traces), Verdict::Fails);
  EXPECT_EQ(refines(stop(), div(), M::Traces), Verdict::Holds);
  EXPECT_EQ(refines(stop(), div(), M::Failures), Verdict::Holds);  // DIV has no stable failure
  EXPECT_EQ(refines(stop(), div(), M::FailuresDivergences), Verdict::Fails);
}

}  // namespace
}  // namespace rc::check
