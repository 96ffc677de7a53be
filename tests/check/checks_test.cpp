// Every check on tiny hand-made systems. Each test says how its expected answer follows from the
// definitions (semantics.md §10-§11, decisions.md §5); state numbers are LTS indices, and BFS
// visits states in the order written in the comments.
#include "check/checks.h"

#include <gtest/gtest.h>

#include "check/hand_made_systems.h"

namespace rc::check {
namespace {

using testing::makeLts;
using testing::pathStates;
using testing::stepLabels;
using testing::traceNames;
using Names = std::vector<std::string>;
using Indices = std::vector<ExplicitLts::StateIndex>;

// STOP: one state, no transitions.
ExplicitLts stop() { return makeLts(1, {}, {}); }
// SKIP: 0 -✓-> 1 (the terminated state Ω has no transitions).
ExplicitLts skip() { return makeLts(2, {}, {{0, kTick, 1}}); }
// a -> STOP.
ExplicitLts aStop() { return makeLts(2, {"a"}, {{0, 0, 1}}); }
// DIV: a τ self-loop.
ExplicitLts div() { return makeLts(1, {}, {{0, kTau, 0}}); }
// RUN({a}).
ExplicitLts runA() { return makeLts(1, {"a"}, {{0, 0, 0}}); }
// (a -> STOP) |~| (b -> STOP): 0 -τ-> 1 -a-> 3, 0 -τ-> 2 -b-> 4.
ExplicitLts internalChoice() {
  return makeLts(5, {"a", "b"}, {{0, kTau, 1}, {0, kTau, 2}, {1, 0, 3}, {2, 1, 4}});
}
// A deadlock after exactly three steps: 0 -a-> 1 -τ-> 2 -b-> 3, plus a loop 1 -c-> 1 that
// never leads elsewhere.
ExplicitLts deadlockAfterThree() {
  return makeLts(4, {"a", "b", "c"}, {{0, 0, 1}, {1, 2, 1}, {1, kTau, 2}, {2, 1, 3}});
}
// The dead state 3 is reachable by <a, b, c> (listed first, so a depth-first search would find
// it) and by <d> (shorter): 0 -a-> 1 -b-> 2 -c-> 3 and 0 -d-> 3.
ExplicitLts deadlockTwoWays() {
  return makeLts(4, {"a", "b", "c", "d"}, {{0, 0, 1}, {1, 1, 2}, {2, 2, 3}, {0, 3, 3}});
}

// ---------------------------------------------------------------------------------- deadlock

TEST(DeadlockFree, StopDeadlocksAtOnce) {
  ExplicitLts lts = stop();
  const CheckResult result = checkDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  ASSERT_TRUE(result.counterExample);
  EXPECT_TRUE(result.counterExample->path.steps.empty());
  EXPECT_EQ(result.counterExample->failure, "deadlock: the state refuses every event");
  EXPECT_EQ(result.stats.states, 1u);
}

TEST(DeadlockFree, SkipCountsAsDeadlock) {
  // FDR's check counts ✓ as deadlock: after ✓ nothing happens. Counter-example <✓>.
  ExplicitLts lts = skip();
  const CheckResult result = checkDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(lts, result.counterExample->path), (Names{"✓"}));
  EXPECT_NE(result.counterExample->failure.find("counts successful termination as a deadlock"),
            std::string::npos);
}

TEST(DeadlockFree, PrefixThenStopDeadlocksAfterA) {
  ExplicitLts lts = aStop();
  const CheckResult result = checkDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(lts, result.counterExample->path), (Names{"a"}));
  EXPECT_EQ(pathStates(result.counterExample->path), (Indices{0, 1}));
}

TEST(DeadlockFree, RunNeverDeadlocks) {
  ExplicitLts lts = runA();
  const CheckResult result = checkDeadlockFree(lts);
  EXPECT_EQ(result.verdict, Verdict::Holds);
  EXPECT_FALSE(result.counterExample);
  EXPECT_EQ(result.stats.states, 1u);
  EXPECT_EQ(result.stats.transitions, 1u);
}

TEST(DeadlockFree, CounterExampleIsTheShortestTraceOfThreeSteps) {
  // BFS: level 0 {0}, level 1 {1}, level 2 {2} (1 -c-> 1 is old), level 3 {3} dead.
  ExplicitLts lts = deadlockAfterThree();
  const CheckResult result = checkDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  const CounterExample& example = *result.counterExample;
  EXPECT_EQ(stepLabels(lts, example.path.steps), (Names{"a", "τ", "b"}));
  EXPECT_EQ(traceNames(lts, example.path), (Names{"a", "b"}));
  EXPECT_EQ(pathStates(example.path), (Indices{0, 1, 2, 3}));
  EXPECT_EQ(formatTrace(lts, example.path.visibleTrace()), "<a, b>");
}

TEST(DeadlockFree, BreadthFirstFindsTheShorterOfTwoPaths) {
  // 3 is discovered from 0 by d at level 1, before 2 -c-> 3 at level 3.
  ExplicitLts lts = deadlockTwoWays();
  const CheckResult result = checkDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(lts, result.counterExample->path), (Names{"d"}));
  EXPECT_EQ(pathStates(result.counterExample->path), (Indices{0, 3}));
}

TEST(DeadlockFree, DivergenceFailsInFailuresDivergencesOnly) {
  // DIV has no deadlock (its only state has a τ), but diverges: FD fails, F holds.
  ExplicitLts lts = div();
  EXPECT_EQ(checkDeadlockFree(lts, {}, Model::Failures).verdict, Verdict::Holds);
  const CheckResult fd = checkDeadlockFree(lts);
  ASSERT_EQ(fd.verdict, Verdict::Fails);
  EXPECT_NE(fd.counterExample->failure.find("divergence"), std::string::npos);
  EXPECT_EQ(stepLabels(lts, fd.counterExample->loop), (Names{"τ"}));
}

TEST(DeadlockFree, InternalChoiceDeadlocksOnTheShorterBranchFirst) {
  // Level 2 holds 3 (via τ, a) then 4 (via τ, b); 3 is discovered first.
  ExplicitLts lts = internalChoice();
  const CheckResult result = checkDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(stepLabels(lts, result.counterExample->path.steps), (Names{"τ", "a"}));
}

// -------------------------------------------------------------------------------- divergence

TEST(DivergenceFree, TauSelfLoopDiverges) {
  ExplicitLts lts = div();
  const CheckResult result = checkDivergenceFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  const CounterExample& example = *result.counterExample;
  EXPECT_TRUE(example.path.steps.empty());
  ASSERT_EQ(example.loop.size(), 1u);
  EXPECT_EQ(ExplicitLts::decode(example.loop[0].state), 0u);
  EXPECT_EQ(example.failure, "divergence: a τ-cycle is reachable");
}

TEST(DivergenceFree, LassoAfterAVisibleStem) {
  // 0 -a-> 1 -τ-> 2 -τ-> 1, and 1 -b-> 3: stem <a> to 1, loop τ to 2 and τ back to 1.
  ExplicitLts lts = makeLts(4, {"a", "b"}, {{0, 0, 1}, {1, kTau, 2}, {2, kTau, 1}, {1, 1, 3}});
  const CheckResult result = checkDivergenceFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  const CounterExample& example = *result.counterExample;
  EXPECT_EQ(pathStates(example.path), (Indices{0, 1}));
  EXPECT_EQ(stepLabels(lts, example.loop), (Names{"τ", "τ"}));
  ASSERT_EQ(example.loop.size(), 2u);
  EXPECT_EQ(ExplicitLts::decode(example.loop[0].state), 2u);
  EXPECT_EQ(ExplicitLts::decode(example.loop[1].state), 1u);
}

TEST(DivergenceFree, VisibleCyclesAndFiniteTauChainsDoNotDiverge) {
  // RUN has a visible loop; the internal choice has τs but no τ-cycle; 0 -τ-> 1 -a-> 0 has a
  // cycle through a visible event.
  ExplicitLts run = runA(), choice = internalChoice();
  ExplicitLts mixed = makeLts(2, {"a"}, {{0, kTau, 1}, {1, 0, 0}});
  EXPECT_EQ(checkDivergenceFree(run).verdict, Verdict::Holds);
  EXPECT_EQ(checkDivergenceFree(choice).verdict, Verdict::Holds);
  EXPECT_EQ(checkDivergenceFree(mixed).verdict, Verdict::Holds);
}

TEST(DivergenceFree, CyclesAmongStatesWithoutInternalEdgesAreFoundFromTheEarliestEntry) {
  // Only states with τ-edges are recorded (InternalCycles), so τ-edges into states without any
  // (3, 6) and states without them between the cycle's members must not change the answer.
  // BFS ids equal the indices: 0 -a-> 1, 0 -b-> 2; 1 -τ-> 3 (3 -c-> 3); the cycle 2 -τ-> 4 -τ->
  // 5 -τ-> 2 with 4 -τ-> 6 (a dead end); 5 -d-> 7 and a τ self-loop at 7, found later.
  // The earliest state on a cycle is 2 (stem <b>); the loop is 4, 5, back to 2.
  ExplicitLts lts = makeLts(8, {"a", "b", "c", "d"},
                            {{0, 0, 1}, {0, 1, 2}, {1, kTau, 3}, {3, 2, 3}, {2, kTau, 4}, {4, kTau, 5}, {4, kTau, 6},
                             {5, kTau, 2}, {5, 3, 7}, {7, kTau, 7}});
  const CheckResult result = checkDivergenceFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  const CounterExample& example = *result.counterExample;
  EXPECT_EQ(pathStates(example.path), (Indices{0, 2}));
  ASSERT_EQ(example.loop.size(), 3u);
  EXPECT_EQ(ExplicitLts::decode(example.loop[0].state), 4u);
  EXPECT_EQ(ExplicitLts::decode(example.loop[1].state), 5u);
  EXPECT_EQ(ExplicitLts::decode(example.loop[2].state), 2u);
}

TEST(DivergenceFree, UnreachableTauCycleIsIgnored) {
  ExplicitLts lts = makeLts(3, {"a"}, {{0, 0, 0}, {1, kTau, 2}, {2, kTau, 1}});
  EXPECT_EQ(checkDivergenceFree(lts).verdict, Verdict::Holds);
}

// ------------------------------------------------------------------------------- determinism

TEST(Deterministic, InternalChoiceBetweenDifferentEventsIsNondeterministic) {
  // After <>, a is a trace (via 1), and stable state 2 refuses a: pair (1, 2) is reached from
  // (0, 0) by τ on each side. Pairs in BFS order: (0,0); (1,0) (2,0) (0,1) (0,2); then (1,1)
  // (1,2) ...: (1,0) is not a violation (0 is unstable), (2,0) neither, (0,1)/(0,2): 0 accepts
  // no visible event; (1,1) no; (1,2): 1 accepts a, 2 stable without a: violation.
  ExplicitLts lts = internalChoice();
  const CheckResult result = checkDeterministic(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  const CounterExample& example = *result.counterExample;
  EXPECT_EQ(example.event, Label{0});
  EXPECT_EQ(pathStates(example.path), (Indices{0, 2}));
  ASSERT_TRUE(example.other);
  EXPECT_EQ(pathStates(*example.other), (Indices{0, 1, 3}));
  EXPECT_EQ(stepLabels(lts, example.other->steps), (Names{"τ", "a"}));
  EXPECT_EQ(example.failure,
            "not deterministic: after <> the process can do a but can also refuse it: "
            "it is stable and offers only {b}");
}

TEST(Deterministic, InternalChoiceBetweenEqualBehavioursIsDeterministic) {
  // (a -> STOP) |~| (a -> STOP): after <> both stable states accept a; after <a> both refuse
  // everything and accept nothing.
  ExplicitLts lts = makeLts(5, {"a"}, {{0, kTau, 1}, {0, kTau, 2}, {1, 0, 3}, {2, 0, 4}});
  EXPECT_EQ(checkDeterministic(lts).verdict, Verdict::Holds);
}

TEST(Deterministic, SimpleProcessesAreDeterministic) {
  ExplicitLts s = stop(), k = skip(), p = aStop(), r = runA();
  EXPECT_EQ(checkDeterministic(s).verdict, Verdict::Holds);
  EXPECT_EQ(checkDeterministic(k).verdict, Verdict::Holds);
  EXPECT_EQ(checkDeterministic(p).verdict, Verdict::Holds);
  EXPECT_EQ(checkDeterministic(r).verdict, Verdict::Holds);
}

TEST(Deterministic, TwoTargetsOnOneEventAreNondeterministic) {
  // 0 -a-> 1 -b-> 3, 0 -a-> 2: after <a>, b is a trace but 2 refuses it.
  ExplicitLts lts = makeLts(4, {"a", "b"}, {{0, 0, 1}, {0, 0, 2}, {1, 1, 3}});
  const CheckResult result = checkDeterministic(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(lts, result.counterExample->path), (Names{"a"}));
  EXPECT_EQ(result.counterExample->event, Label{1});
}

TEST(Deterministic, DivergenceIsNondeterminism) {
  ExplicitLts lts = div();
  const CheckResult result = checkDeterministic(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(result.counterExample->failure, "not deterministic: divergence: a τ-cycle is reachable");
}

TEST(Deterministic, ChoiceWithSkipIsNondeterministic) {
  // (a -> STOP) [] SKIP: 0 -a-> 1, 0 -✓-> 2. A state that can do ✓ can refuse every ordinary
  // event (Roscoe's treatment of ✓), so (<>, {a}) is a failure while <a> is a trace.
  ExplicitLts lts = makeLts(3, {"a"}, {{0, 0, 1}, {0, kTick, 2}});
  const CheckResult result = checkDeterministic(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_NE(result.counterExample->failure.find("it can terminate"), std::string::npos);
}

TEST(Deterministic, SkipOrStopIsNondeterministicOnTick) {
  // SKIP |~| STOP: 0 -τ-> 1 -✓-> 3, 0 -τ-> 2. After <>, ✓ is possible and stable 2 refuses it.
  ExplicitLts lts = makeLts(4, {}, {{0, kTau, 1}, {0, kTau, 2}, {1, kTick, 3}});
  const CheckResult result = checkDeterministic(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(result.counterExample->event, kTick);
  EXPECT_EQ(stepLabels(lts, result.counterExample->other->steps), (Names{"τ", "✓"}));
}

// ------------------------------------------------------------------------------- termination

TEST(Terminates, SkipTerminatesAndStopDoesNot) {
  ExplicitLts k = skip(), s = stop();
  EXPECT_EQ(checkTerminates(k).verdict, Verdict::Holds);
  const CheckResult result = checkTerminates(s);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_NE(result.counterExample->failure.find("deadlock"), std::string::npos);
}

TEST(Terminates, PrefixThenSkipTerminates) {
  // a -> b -> SKIP: the last real state only offers ✓, which P;RUN turns into τ to RUN.
  ExplicitLts lts = makeLts(4, {"a", "b"}, {{0, 0, 1}, {1, 1, 2}, {2, kTick, 3}});
  EXPECT_EQ(checkTerminates(lts).verdict, Verdict::Holds);
}

TEST(Terminates, SkipOrStopDoesNotTerminate) {
  // SKIP |~| STOP can stop without terminating (state 2 after <τ>): P;RUN deadlocks.
  ExplicitLts lts = makeLts(4, {}, {{0, kTau, 1}, {0, kTau, 2}, {1, kTick, 3}});
  const CheckResult result = checkTerminates(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(pathStates(result.counterExample->path), (Indices{0, 2}));
}

TEST(Terminates, RunNeverStopsButNeverTerminates) {
  // RUN({a}): P;RUN is deadlock free, but P is deadlock free as well (never ✓): fails.
  ExplicitLts lts = runA();
  const CheckResult result = checkTerminates(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_FALSE(result.counterExample);
  EXPECT_EQ(result.message, "no behaviour terminates: ✓ is not reachable");
}

TEST(Terminates, DivergenceBeforeTerminationFails) {
  // 0 -τ-> 0, 0 -✓-> 1: can terminate, but also diverges, and FD deadlock checks fail on it.
  ExplicitLts lts = makeLts(2, {}, {{0, kTau, 0}, {0, kTick, 1}});
  const CheckResult result = checkTerminates(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_NE(result.counterExample->failure.find("τ-cycle"), std::string::npos);
}

TEST(DoesNotTerminate, FindsTheShortestTraceToTick) {
  ExplicitLts s = stop(), r = runA();
  EXPECT_EQ(checkDoesNotTerminate(s).verdict, Verdict::Holds);
  EXPECT_EQ(checkDoesNotTerminate(r).verdict, Verdict::Holds);
  // a -> SKIP [] b -> c -> SKIP: the shortest is <a, ✓>.
  ExplicitLts lts = makeLts(5, {"a", "b", "c"}, {{0, 1, 2}, {2, 2, 3}, {3, kTick, 4}, {0, 0, 1}, {1, kTick, 4}});
  const CheckResult result = checkDoesNotTerminate(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(lts, result.counterExample->path), (Names{"a", "✓"}));
  EXPECT_EQ(result.counterExample->failure, "the process can terminate (✓ is reachable)");
}

// ------------------------------------------------------------------------------ reachability

TEST(Reachability, StatePredicateFoundByTheShortestPath) {
  ExplicitLts lts = deadlockAfterThree();
  const CheckResult result = checkNoReachableState(
      lts, [](std::string_view state) { return ExplicitLts::decode(state) == 3; });
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(pathStates(result.counterExample->path), (Indices{0, 1, 2, 3}));
  const CheckResult none = checkNoReachableState(
      lts, [](std::string_view state) { return ExplicitLts::decode(state) == 7; });
  EXPECT_EQ(none.verdict, Verdict::Holds);
  EXPECT_EQ(none.stats.states, 4u);
  EXPECT_EQ(none.stats.transitions, 4u);
  EXPECT_EQ(none.stats.plies, 4u);
}

TEST(Reachability, EventFoundWithTheTransitionThatDoesIt) {
  ExplicitLts lts = deadlockAfterThree();
  const CheckResult result = checkNoReachableEvent(lts, [](Label label) { return label == 1; });
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(stepLabels(lts, result.counterExample->path.steps), (Names{"a", "τ", "b"}));
  EXPECT_EQ(result.counterExample->failure, "b is reachable");
}

// --------------------------------------------------------------------------------- timelocks

// Timed systems below use event 0 as tock.
ExplicitLts timed(ExplicitLts lts) {
  lts.setTock(0);
  return lts;
}

TEST(TimelockFree, TimedStopLetsTimePass) {
  // tock -> tock -> ... : every state stable with tock.
  ExplicitLts lts = timed(makeLts(1, {"tock"}, {{0, 0, 0}}));
  EXPECT_EQ(checkTimelockFree(lts).verdict, Verdict::Holds);
}

TEST(TimelockFree, StableStateWithoutTockIsATimelock) {
  // 0 -tock-> 1 -tock-> 2, and 2 only offers a (back to 0): after <tock, tock> the stable state
  // 2 refuses tock.
  ExplicitLts lts = timed(makeLts(3, {"tock", "a"}, {{0, 0, 1}, {1, 0, 2}, {2, 1, 0}}));
  const CheckResult result = checkTimelockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(lts, result.counterExample->path), (Names{"tock", "tock"}));
  EXPECT_EQ(result.counterExample->failure, "timelock: a stable state refuses tock");
}

TEST(TimelockFree, UnstableStatesMayRefuseTock) {
  // 0 -τ-> 1 -tock-> 1: 0 has no tock but is unstable (maximal progress), so no timelock.
  ExplicitLts lts = timed(makeLts(2, {"tock"}, {{0, kTau, 1}, {1, 0, 1}}));
  EXPECT_EQ(checkTimelockFree(lts).verdict, Verdict::Holds);
}

TEST(TimelockFree, TerminationViolatesIt) {
  // tock-loop with a way out by ✓: the spec RUN({tock}) ||| CHAOS never terminates.
  ExplicitLts lts = timed(makeLts(2, {"tock"}, {{0, 0, 0}, {0, kTick, 1}}));
  const CheckResult result = checkTimelockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(traceNames(lts, result.counterExample->path), (Names{"✓"}));
}

TEST(TimelockFree, NeedsATimedSystem) {
  ExplicitLts lts = stop();
  const CheckResult result = checkTimelockFree(lts);
  EXPECT_EQ(result.verdict, Verdict::Error);
  EXPECT_NE(result.message.find("no tock event"), std::string::npos);
}

TEST(TimedDeadlockFree, StuckWithOnlyTockIsATimedDeadlock) {
  // Like clocks1: 0 -tock-> 1 -tock-> 1 (nothing else ever). States offering only tock let time
  // pass unobserved for ever: entry 1 (0 is not on the cycle), stem <tock>, loop <tock>.
  ExplicitLts lts = timed(makeLts(2, {"tock"}, {{0, 0, 1}, {1, 0, 1}}));
  const CheckResult result = checkTimedDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_EQ(pathStates(result.counterExample->path), (Indices{0, 1}));
  EXPECT_EQ(stepLabels(lts, result.counterExample->loop), (Names{"tock"}));
  EXPECT_NE(result.counterExample->failure.find("time passes for ever"), std::string::npos);
}

TEST(TimedDeadlockFree, TerminationAndDeadlockDoNotCount) {
  // Like clocks5: tock-loop offering terminate, then ✓: 0 -tock-> 0, 0 -terminate-> 1 -✓-> 2.
  // 0 offers terminate besides tock, so its tock has lower priority: no cycle. A plain deadlock
  // (STOP) is no cycle either.
  ExplicitLts lts = timed(makeLts(3, {"tock", "terminate"}, {{0, 0, 0}, {0, 1, 1}, {1, kTick, 2}}));
  EXPECT_EQ(checkTimedDeadlockFree(lts).verdict, Verdict::Holds);
  ExplicitLts dead = timed(makeLts(1, {"tock"}, {}));
  EXPECT_EQ(checkTimedDeadlockFree(dead).verdict, Verdict::Holds);
  // The same system fails the untimed deadlock check (✓) and passes `terminates`.
  EXPECT_EQ(checkDeadlockFree(lts).verdict, Verdict::Fails);
  EXPECT_EQ(checkTerminates(lts).verdict, Verdict::Holds);
}

TEST(TimedDeadlockFree, ZenoTauCycleIsATimedDeadlock) {
  ExplicitLts lts = timed(makeLts(2, {"tock"}, {{0, 0, 1}, {1, kTau, 1}}));
  const CheckResult result = checkTimedDeadlockFree(lts);
  ASSERT_EQ(result.verdict, Verdict::Fails);
  EXPECT_NE(result.counterExample->failure.find("τ-cycle"), std::string::npos);
}

TEST(TimedDeadlockFree, TimeCycleThroughAnOfferIsFine) {
  // 0 -tock-> 1 -tock-> 0 but 1 also offers a: the hidden tock of 1 is pre-empted by a.
  ExplicitLts lts = timed(makeLts(3, {"tock", "a"}, {{0, 0, 1}, {1, 0, 0}, {1, 1, 2}, {2, 0, 2}, {2, 1, 0}}));
  EXPECT_EQ(checkTimedDeadlockFree(lts).verdict, Verdict::Holds);
}

// ------------------------------------------------------------------------- limits and output

TEST(Limits, CancellationStopsWithAnError) {
  std::atomic<bool> cancel{true};
  CheckOptions options;
  options.cancel = &cancel;
  ExplicitLts lts = runA();
  const CheckResult result = checkDeadlockFree(lts, options);
  EXPECT_EQ(result.verdict, Verdict::Error);
  EXPECT_EQ(result.message, "the check was cancelled");
}

TEST(Limits, MemoryLimitStopsWithAnError) {
  CheckOptions options;
  options.maxMemoryBytes = 16;
  ExplicitLts lts = deadlockAfterThree();
  const CheckResult result = checkDivergenceFree(lts, options);
  EXPECT_EQ(result.verdict, Verdict::Error);
  EXPECT_NE(result.message.find("--max-memory"), std::string::npos);
}

TEST(Output, CounterExampleRendering) {
  ExplicitLts lts = makeLts(4, {"a", "b"}, {{0, 0, 1}, {1, kTau, 2}, {2, kTau, 1}, {1, 1, 3}});
  const CheckResult result = checkDivergenceFree(lts);
  ASSERT_TRUE(result.counterExample);
  EXPECT_EQ(formatCounterExample(lts, *result.counterExample),
            "trace <a>\n"
            "  start  s0\n"
            "  a  s1\n"
            "then forever:\n"
            "  τ  s2\n"
            "  τ  s1\n"
            "divergence: a τ-cycle is reachable\n");
  EXPECT_EQ(verdictName(result.verdict), "fails");
}

}  // namespace
}  // namespace rc::check
