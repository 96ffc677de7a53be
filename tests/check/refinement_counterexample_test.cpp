// Refinement counter-examples and bookkeeping: shortest traces, the implementation's path with
// its states, the same answer twice, pair counts, both directions of an equivalence, limits.
#include <gtest/gtest.h>

#include "check/hand_made_systems.h"
#include "check/refinement.h"

namespace rc::check {
namespace {

using testing::followsTransitions;
using testing::makeLts;
using testing::pathStates;
using testing::stepLabels;
using testing::traceNames;
using Names = std::vector<std::string>;
using Indices = std::vector<ExplicitLts::StateIndex>;
using M = RefinementModel;

// RUN({a, b, c}) with d in its alphabet but never allowed.
ExplicitLts runABC() { return makeLts(1, {"a", "b", "c", "d"}, {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}}); }

// d is reachable by <a, b, d> (listed first), by <c, τ, d> and by <c, d> (listed last), the
// shortest: 0 -a-> 1 -b-> 2 -d-> 3, 0 -c-> 4 -τ-> 5 -d-> 3, 4 -d-> 3.
ExplicitLts dThreeWays() {
  return makeLts(6, {"a", "b", "c", "d"},
                 {{0, 0, 1}, {1, 1, 2}, {2, 3, 3}, {0, 2, 4}, {4, kTau, 5}, {5, 3, 3}, {4, 3, 3}});
}

TEST(RefinementCounterExample, IsAShortestTraceWithTheImplementationsStates) {
  ExplicitLts spec = runABC(), impl = dThreeWays();
  const CheckResult result = checkRefinement(spec, impl, M::Traces);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  const CounterExample& example = *result.counterExample;
  EXPECT_EQ(stepLabels(impl, example.path.steps), (Names{"c", "d"}));
  EXPECT_EQ(pathStates(example.path), (Indices{0, 4, 3}));
  EXPECT_TRUE(followsTransitions(impl, 0, example.path.steps));
  EXPECT_EQ(example.event, std::optional<Label>(3));
  EXPECT_EQ(example.failure, "the specification does not allow event d after <c>");
}

TEST(RefinementCounterExample, KeepsTauSteps) {
  // a -> STOP ⊓ STOP against a -> STOP: the refusal is reached by one τ.
  ExplicitLts spec = makeLts(2, {"a"}, {{0, 0, 1}});
  ExplicitLts impl = makeLts(4, {"a"}, {{0, kTau, 1}, {1, 0, 2}, {0, kTau, 3}});
  const CheckResult result = checkRefinement(spec, impl, M::Failures);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(stepLabels(impl, result.counterExample->path.steps), (Names{"τ"}));
  EXPECT_EQ(pathStates(result.counterExample->path), (Indices{0, 3}));
  EXPECT_FALSE(result.counterExample->event);
}

TEST(RefinementCounterExample, TheSameCheckTwiceGivesTheSameAnswer) {
  ExplicitLts spec = runABC(), impl = dThreeWays();
  for (M model : {M::Traces, M::Failures, M::FailuresDivergences, M::TickTock}) {
    const CheckResult first = checkRefinement(spec, impl, model);
    const CheckResult second = checkRefinement(spec, impl, model);
    ASSERT_TRUE(first.counterExample && second.counterExample);
    EXPECT_EQ(first.counterExample->failure, second.counterExample->failure);
    EXPECT_EQ(pathStates(first.counterExample->path), pathStates(second.counterExample->path));
    EXPECT_EQ(stepLabels(impl, first.counterExample->path.steps), stepLabels(impl, second.counterExample->path.steps));
    EXPECT_EQ(first.stats.states, second.stats.states);
  }
}

TEST(RefinementCounterExample, ShorterDivergenceWinsInFailuresDivergences) {
  // Against RUN({a}): 0 -τ-> 1 with a τ loop at 1 (divergence after <>), and 0 -a-> 2 -a-> 3
  // -z-> 4 (z never allowed). F reports z; FD reports the divergence, whose stem is shorter.
  ExplicitLts spec = makeLts(1, {"a", "z"}, {{0, 0, 0}});
  ExplicitLts impl = makeLts(5, {"a", "z"}, {{0, kTau, 1}, {1, kTau, 1}, {0, 0, 2}, {2, 0, 3}, {3, 1, 4}});
  const CheckResult failures = checkRefinement(spec, impl, M::Failures);
  ASSERT_EQ(failures.verdict, Verdict::Fails);
  EXPECT_EQ(failures.counterExample->failure, "the specification does not allow event z after <a, a>");
  const CheckResult fd = checkRefinement(spec, impl, M::FailuresDivergences);
  ASSERT_EQ(fd.verdict, Verdict::Fails);
  EXPECT_EQ(pathStates(fd.counterExample->path), (Indices{0, 1}));
  EXPECT_EQ(pathStates(Path{ExplicitLts::encode(1), fd.counterExample->loop}), (Indices{1, 1}));
  EXPECT_EQ(fd.counterExample->failure.rfind("divergence after <> not allowed", 0), 0u);
}

TEST(RefinementCounterExample, DivergenceAfterATrace) {
  // a -> DIV against a -> STOP: divergence after <a>, a lasso of two τ steps.
  ExplicitLts spec = makeLts(2, {"a"}, {{0, 0, 1}});
  ExplicitLts impl = makeLts(3, {"a"}, {{0, 0, 1}, {1, kTau, 2}, {2, kTau, 1}});
  const CheckResult result = checkRefinement(spec, impl, M::FailuresDivergences);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(impl, result.counterExample->path), (Names{"a"}));
  EXPECT_EQ(stepLabels(impl, result.counterExample->loop), (Names{"τ", "τ"}));
  EXPECT_EQ(result.counterExample->failure.rfind("divergence after <a> not allowed", 0), 0u);
}

TEST(RefinementStatistics, CountPairs) {
  // a-cycle of length 2 against one of length 3: the pairs (i mod 2, i mod 3) for i < 6.
  ExplicitLts spec = makeLts(2, {"a"}, {{0, 0, 1}, {1, 0, 0}});
  ExplicitLts impl = makeLts(3, {"a"}, {{0, 0, 1}, {1, 0, 2}, {2, 0, 0}});
  const CheckResult result = checkRefinement(spec, impl, M::Failures);
  EXPECT_EQ(result.verdict, Verdict::Holds);
  EXPECT_EQ(result.stats.states, 6u);
  EXPECT_EQ(result.stats.transitions, 6u);
  EXPECT_GT(result.stats.memoryBytes, 0u);
}

TEST(Equivalence, ReportsTheDirectionThatFailed) {
  // a -> (b [] c) and (a -> b) [] (a -> c): trace equivalent, not failures equivalent; the
  // deterministic one refines the other, not conversely.
  ExplicitLts deterministic = makeLts(4, {"a", "b", "c"}, {{0, 0, 1}, {1, 1, 2}, {1, 2, 3}});
  ExplicitLts branching = makeLts(5, {"a", "b", "c"}, {{0, 0, 1}, {0, 0, 2}, {1, 1, 3}, {2, 2, 4}});
  const EquivalenceResult traces = checkEquivalence(deterministic, branching, M::Traces);
  EXPECT_EQ(traces.result.verdict, Verdict::Holds);
  EXPECT_EQ(traces.failed, EquivalenceResult::Failed::Neither);
  // Pairs: forward (N0,0) (N<a>,1) (N<a>,2) (N<a,b>,3) (N<a,c>,4); backward (N0,0)
  // (N{1,2},1) (N{3},2) (N{4},3).
  EXPECT_EQ(traces.result.stats.states, 9u);
  const EquivalenceResult forward = checkEquivalence(deterministic, branching, M::Failures);
  ASSERT_EQ(forward.result.verdict, Verdict::Fails);
  EXPECT_EQ(forward.failed, EquivalenceResult::Failed::SecondDoesNotRefineFirst);
  EXPECT_NE(forward.result.message.find("first ⊑ second fails"), std::string::npos);
  const EquivalenceResult backward = checkEquivalence(branching, deterministic, M::Failures);
  ASSERT_EQ(backward.result.verdict, Verdict::Fails);
  EXPECT_EQ(backward.failed, EquivalenceResult::Failed::FirstDoesNotRefineSecond);
  // The counter-example is a behaviour of the first system (branching): <a> to state 1.
  EXPECT_EQ(pathStates(backward.result.counterExample->path), (Indices{0, 1}));
}

TEST(RefinementLimits, StopWithAnErrorNamingTheOption) {
  ExplicitLts spec = makeLts(1, {"a"}, {{0, 0, 0}});
  ExplicitLts impl = makeLts(10, {"a"}, {});
  for (ExplicitLts::StateIndex i = 0; i < 10; ++i) impl.addTransition(i, 0, (i + 1) % 10);
  CheckOptions options;
  options.maxStates = 3;
  const CheckResult pairs = checkRefinement(spec, impl, M::Failures, options);
  EXPECT_EQ(pairs.verdict, Verdict::Error);
  EXPECT_NE(pairs.message.find("--max-states"), std::string::npos);
  const CheckResult specLimit = checkRefinement(impl, spec, M::Failures, options);
  EXPECT_EQ(specLimit.verdict, Verdict::Error);
  EXPECT_EQ(specLimit.message.rfind("specification: ", 0), 0u);
  std::atomic<bool> cancel{true};
  CheckOptions cancelled;
  cancelled.cancel = &cancel;
  EXPECT_EQ(checkRefinement(spec, impl, M::Traces, cancelled).verdict, Verdict::Error);
}

}  // namespace
}  // namespace rc::check
