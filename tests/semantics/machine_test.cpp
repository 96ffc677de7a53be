// Exact behaviours of small state machines, untimed and timed, as semantics.md describes them.
#include <gtest/gtest.h>

#include "check/checks.h"
#include "semantics_util.h"

namespace rc::semantics::testing {
namespace {

using Set = std::set<std::string>;

TEST(Machine, TriggerThenOutputThenTerminate) {
  auto b = build(R"(package P
stm S {
  event a
  event c
  initial i
  state s0 {}
  final f
  transition t0 { from i to s0 }
  transition t1 { from s0 to f trigger a action c }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(traces(*b.system, 5),
            (Set{"", "P::S::a.in", "P::S::a.in, P::S::c.out", "P::S::a.in, P::S::c.out, P::S::terminate",
                 "P::S::a.in, P::S::c.out, P::S::terminate, ✓"}));
}

TEST(Machine, InputOffersEveryValueAndStoresIt) {
  auto b = build(R"(package P
stm S {
  event e : nat
  event o : nat
  var x : nat
  initial i
  state s0 {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s0 trigger e?x action o!x }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 2);
  EXPECT_TRUE(t.count("P::S::e.in.0, P::S::o.out.0"));
  EXPECT_TRUE(t.count("P::S::e.in.2, P::S::o.out.2"));
  EXPECT_FALSE(t.count("P::S::e.in.2, P::S::o.out.1"));
  EXPECT_FALSE(t.count("P::S::o.out.0"));
}

// A condition that reads the trigger's input variable restricts the values accepted (RoboTool
// puts it in the input's set comprehension); one that does not is evaluated before the input.
TEST(Machine, ConditionOnTheReceivedValueRestrictsTheInput) {
  auto b = build(R"(package P
stm S {
  event e : nat
  event o : nat
  var x : nat
  initial i
  state s0 {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s0 trigger e?x condition x >= 1 action o!x }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 1);
  EXPECT_EQ(t, (Set{"", "P::S::e.in.1", "P::S::e.in.2"}));
  // Not the old value (0, which would disable the transition) but the received one.
  auto c = build(R"(package P
stm S {
  event e : nat
  var x : nat
  var y : nat = 0
  initial i
  state s0 {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s0 trigger e?x condition y == 0 action y = 1 }
})", "P::S", false);
  ASSERT_TRUE(c.system) << c.errors;
  EXPECT_EQ(traces(*c.system, 2), (Set{"", "P::S::e.in.0", "P::S::e.in.1", "P::S::e.in.2"}));
}

TEST(Machine, SaturatingArithmeticRefusesToMove) {
  // core_nat = {0..2}: x + 1 at 2 stays 2 (semantics.md §3).
  auto b = build(R"(package P
stm S {
  event o : nat
  var x : nat = 1
  initial i
  state s0 {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s0 action x = x + 1 ; o!x }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  EXPECT_TRUE(t.count("P::S::o.out.2, P::S::o.out.2, P::S::o.out.2"));
  EXPECT_EQ(t.size(), 4u);
}

TEST(Machine, EntryExitOrderOfCompositeStates) {
  auto b = build(R"(package P
stm S {
  event o : nat
  event go
  initial i
  state C {
    entry o!1
    exit o!2
    initial j
    state s {
      entry o!3
      exit o!4
    }
    transition u { from j to s }
  }
  state D { entry o!0 }
  transition t0 { from i to C }
  transition t1 { from C to D trigger go }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 6);
  EXPECT_TRUE(t.count("P::S::o.out.1, P::S::o.out.3, P::S::go.in, P::S::o.out.4, P::S::o.out.2, P::S::o.out.0"));
  // Entry actions are atomic: `go` cannot interrupt them.
  EXPECT_FALSE(t.count("P::S::o.out.1, P::S::go.in"));
  EXPECT_FALSE(t.count("P::S::go.in"));
}

TEST(Machine, JunctionChoiceIsInternal) {
  auto b = build(R"(package P
stm S {
  event a : nat
  initial i
  junction j
  state s1 {}
  state s2 {}
  transition t0 { from i to j }
  transition t1 { from j to s1 action a!1 }
  transition t2 { from j to s2 action a!2 }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(traces(*b.system, 2), (Set{"", "P::S::a.out.1", "P::S::a.out.2"}));
  auto r = check::checkDeterministic(*b.system);
  EXPECT_EQ(r.verdict, check::Verdict::Fails);
}

TEST(Machine, GuardsReadCurrentValues) {
  auto b = build(R"(package P
stm S {
  event a
  event b
  var x : nat
  initial i
  state s0 {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s0 trigger a condition x == 0 action x = 1 }
  transition t2 { from s0 to s0 trigger b condition x == 1 action x = 0 }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(traces(*b.system, 3), (Set{"", "P::S::a.in", "P::S::a.in, P::S::b.in", "P::S::a.in, P::S::b.in, P::S::a.in"}));
  EXPECT_EQ(check::checkDeadlockFree(*b.system).verdict, check::Verdict::Holds);
  EXPECT_EQ(check::checkDeterministic(*b.system).verdict, check::Verdict::Holds);
}

TEST(Machine, DuringActionIsInterruptible) {
  auto b = build(R"(package P
stm S {
  event o : nat
  event go
  initial i
  state s { during o!1 ; o!2 }
  state d {}
  transition t0 { from i to s }
  transition t1 { from s to d trigger go }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(traces(*b.system, 3),
            (Set{"", "P::S::go.in", "P::S::o.out.1", "P::S::o.out.1, P::S::go.in", "P::S::o.out.1, P::S::o.out.2",
                 "P::S::o.out.1, P::S::o.out.2, P::S::go.in"}));
}

TEST(Machine, FinalStateInsideCompositeDoesNotComplete) {
  // test4: reaching an inner final state does not by itself leave the composite.
  auto b = build(R"(package P
stm S {
  event a
  event b
  initial i
  state C {
    initial j
    final g
    transition u { from j to g }
  }
  final f
  transition t0 { from i to C }
  transition t1 { from C to f trigger b }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(traces(*b.system, 3), (Set{"", "P::S::b.in", "P::S::b.in, P::S::terminate", "P::S::b.in, P::S::terminate, ✓"}));
}

TEST(Machine, UndefinedOperationIsAVisibleCall) {
  auto b = build(R"(package P
interface I { op(x : nat) }
stm S {
  requires I
  initial i
  final f
  transition t0 { from i to f action op(1) }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(traces(*b.system, 3), (Set{"", "P::S::opCall.1", "P::S::opCall.1, P::S::terminate", "P::S::opCall.1, P::S::terminate, ✓"}));
}

TEST(Machine, DeadlockAndTermination) {
  auto b = build(R"(package P
stm S {
  event a
  initial i
  state s0 {}
  final f
  transition t0 { from i to s0 }
  transition t1 { from s0 to f trigger a }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  // FDR's deadlock freedom counts termination as deadlock; `terminates` holds.
  EXPECT_EQ(check::checkDeadlockFree(*b.system).verdict, check::Verdict::Fails);
  EXPECT_EQ(check::checkTerminates(*b.system).verdict, check::Verdict::Holds);
  EXPECT_EQ(check::checkDivergenceFree(*b.system).verdict, check::Verdict::Holds);
}

// --- timed ----------------------------------------------------------------------------------

TEST(Timed, WaitTakesExactlyThatManyTocks) {
  auto b = build(R"(package P
stm S {
  event o
  initial i
  state s0 { entry wait(2) ; o }
  transition t0 { from i to s0 }
})", "P::S", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 4);
  EXPECT_TRUE(t.count("tock, tock, P::S::o.out"));
  EXPECT_FALSE(t.count("tock, P::S::o.out"));
  EXPECT_FALSE(t.count("P::S::o.out"));
  // Outputs are not urgent: the environment may delay them.
  EXPECT_TRUE(t.count("tock, tock, tock, P::S::o.out"));
}

TEST(Timed, TriggerlessClockGuardFiresAtOnce) {
  // test1's shape: `a` is offered while since(T) < 2; at 2 the triggerless transition fires.
  auto b = build(R"(package P
stm S {
  event a
  event c
  clock T
  initial i
  state s0 {}
  state s1 {}
  final f
  transition t0 { from i to s0 action #T }
  transition t1 { from s0 to s1 trigger a condition since(T) < 2 }
  transition t2 { from s0 to f condition since(T) >= 2 action c }
})", "P::S", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 5);
  EXPECT_TRUE(t.count("P::S::a.in"));
  EXPECT_TRUE(t.count("tock, P::S::a.in"));
  EXPECT_FALSE(t.count("tock, tock, P::S::a.in"));
  EXPECT_TRUE(t.count("tock, tock, P::S::c.out"));
  EXPECT_TRUE(t.count("tock, tock, P::S::c.out, P::S::terminate"));
  EXPECT_TRUE(t.count("tock, tock, P::S::c.out, tock, P::S::terminate"));
}

TEST(Timed, StatementDeadlineExpiryIsATimelock) {
  auto b = build(R"(package P
stm S {
  event o
  initial i
  state s0 { entry o <{1} }
  transition t0 { from i to s0 }
})", "P::S", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  EXPECT_TRUE(t.count("tock, P::S::o.out"));
  EXPECT_FALSE(t.count("tock, tock"));
  EXPECT_EQ(check::checkTimelockFree(*b.system).verdict, check::Verdict::Fails);
}

TEST(Timed, UntimedClockConditionIsWeakenedToTrue) {
  // semantics.md §6.6 and clocks0: without time, a condition on clocks is ignored.
  auto b = build(R"(package P
stm S {
  event a
  clock C
  initial i
  state s0 {}
  final f
  transition t0 { from i to s0 }
  transition t1 { from s0 to f trigger a condition since(C) >= 2 }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_TRUE(traces(*b.system, 1).count("P::S::a.in"));
  EXPECT_EQ(check::checkTerminates(*b.system).verdict, check::Verdict::Holds);
}

TEST(Timed, SinceEntryCountsFromTheEndOfTheEntryAction) {
  // clocks5: entry wait(2), then sinceEntry(s0) >= 2: 4 tocks in all.
  auto b = build(R"(package P
stm S {
  event o
  initial i
  state s0 { entry wait(2) }
  final f
  transition t0 { from i to s0 }
  transition t1 { from s0 to f condition sinceEntry(s0) >= 2 action o }
})", "P::S", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 5);
  EXPECT_TRUE(t.count("tock, tock, tock, tock, P::S::o.out"));
  EXPECT_FALSE(t.count("tock, tock, tock, P::S::o.out"));
}

}  // namespace
}  // namespace rc::semantics::testing
