// SystemOptions::chaseLocalSteps: a machine that shares nothing and whose only move is an
// internal step takes it at once. Each test builds the same model with and without the chase
// and compares what must not change (traces, verdicts) and what must (the state count, derived
// by hand).
#include <gtest/gtest.h>

#include "check/checks.h"
#include "semantics/semantics_util.h"

namespace {

using namespace rc::semantics::testing;

// Two counters modulo 2, each stepped by its own event. Without the chase a state is a pair
// of (before the initial transition, 0, 1) per counter: 3 × 3 = 9; with it the initial
// transitions are taken at once: 2 × 2 = 4.
const char* kCounters = R"(package p
controller C {
  event a
  event b
  stm A { event a var x : nat = 0 initial i0 state S { }
          transition t0 { from i0 to S } transition t1 { from S to S trigger a action x = (x + 1) % 2 } }
  stm B { event b var y : nat = 0 initial i0 state S { }
          transition t0 { from i0 to S } transition t1 { from S to S trigger b action y = (y + 1) % 2 } }
  connection C on a to A on a
  connection C on b to B on b
}
)";

TEST(Chase, IndependentInitialStepsAreTakenAtOnce) {
  const std::vector<std::pair<std::string, std::string>> sets{{"core_nat", "{0..2}"}};
  Built full = build(kCounters, "p::C", false, sets);
  Built chased = build(kCounters, "p::C", false, sets, false, true);
  ASSERT_TRUE(full.system && chased.system) << full.errors << chased.errors;
  EXPECT_EQ(countStates(*full.system).first, 9u);
  EXPECT_EQ(countStates(*chased.system).first, 4u);
  EXPECT_EQ(traces(*full.system, 4), traces(*chased.system, 4));
  EXPECT_EQ(rc::check::checkDeadlockFree(*chased.system).verdict, rc::check::Verdict::Holds);
}

// A machine whose triggerless transitions go round A → B → A forever diverges; chasing its
// steps must not hide that (nor loop forever).
const char* kDiverges = R"(package p
interface I { event e }
stm M { uses I initial i0 state A { } state B { }
        transition t0 { from i0 to A } transition t1 { from A to B } transition t2 { from B to A } }
)";

TEST(Chase, ACycleOfInternalStepsStillDiverges) {
  Built full = build(kDiverges, "p::M", false);
  Built chased = build(kDiverges, "p::M", false, {}, false, true);
  ASSERT_TRUE(full.system && chased.system) << full.errors << chased.errors;
  EXPECT_EQ(rc::check::checkDivergenceFree(*full.system).verdict, rc::check::Verdict::Fails);
  EXPECT_EQ(rc::check::checkDivergenceFree(*chased.system).verdict, rc::check::Verdict::Fails);
  EXPECT_EQ(rc::check::checkDeadlockFree(*chased.system).verdict, rc::check::Verdict::Fails);
}

// An internal choice (two triggerless transitions from one state) is never chased: the
// choice is observable (after it, only a or only b).
const char* kChoice = R"(package p
interface I { event a event b }
stm M { uses I initial i0 state S { } state T { } state U { }
        transition t0 { from i0 to S } transition t1 { from S to T } transition t2 { from S to U }
        transition t3 { from T to T trigger a } transition t4 { from U to U trigger b } }
)";

TEST(Chase, AnInternalChoiceIsKept) {
  Built full = build(kChoice, "p::M", false);
  Built chased = build(kChoice, "p::M", false, {}, false, true);
  ASSERT_TRUE(full.system && chased.system) << full.errors << chased.errors;
  EXPECT_EQ(traces(*full.system, 3), traces(*chased.system, 3));
  EXPECT_EQ(rc::check::checkDeterministic(*full.system).verdict, rc::check::Verdict::Fails);
  EXPECT_EQ(rc::check::checkDeterministic(*chased.system).verdict, rc::check::Verdict::Fails);
}

// Machines that use a shared variable are never chased: the one that writes it and the one
// that reads it in a guard race (w's write either comes before r's guard or after it).
const char* kShared = R"(package p
interface I { event ok event no }
interface V { var v : nat }
controller Ctl {
  requires V
  event ok
  event no
  stm W { requires V initial i0 state S { } transition t0 { from i0 to S action v = 1 } }
  stm R { requires V uses I initial i0 state S { } state T { }
          transition t0 { from i0 to S } transition t1 { from S to T condition v == 1 action ok }
          transition t2 { from S to T condition v == 0 action no } }
  connection R on ok to Ctl on ok
  connection R on no to Ctl on no
}
)";

TEST(Chase, MachinesUsingSharedVariablesAreNotChased) {
  const std::vector<std::pair<std::string, std::string>> sets{{"core_nat", "{0..1}"}};
  Built full = build(kShared, "p::Ctl", false, sets);
  Built chased = build(kShared, "p::Ctl", false, sets, false, true);
  ASSERT_TRUE(full.system && chased.system) << full.errors << chased.errors;
  const auto all = traces(*full.system, 3);
  EXPECT_EQ(all, traces(*chased.system, 3));
  // Both outcomes of the race are traces.
  bool ok = false, no = false;
  for (const auto& t : all) {
    ok = ok || t.find("::ok") != std::string::npos;
    no = no || t.find("::no") != std::string::npos;
  }
  EXPECT_TRUE(ok && no) << ::testing::PrintToString(all);
  EXPECT_EQ(countStates(*full.system).first, countStates(*chased.system).first);
}

// In the timed semantics a wait ends with a tock; the step after it is then chased too, and
// the timed traces are unchanged.
const char* kTimed = R"(package p
interface I { event e }
stm M { uses I initial i0 state S { } state T { }
        transition t0 { from i0 to S action wait(1) ; e } transition t1 { from S to T } }
)";

TEST(Chase, TimedTracesAreKept) {
  Built full = build(kTimed, "p::M", true);
  Built chased = build(kTimed, "p::M", true, {}, false, true);
  ASSERT_TRUE(full.system && chased.system) << full.errors << chased.errors;
  EXPECT_EQ(traces(*full.system, 4), traces(*chased.system, 4));
  EXPECT_LT(countStates(*chased.system).first, countStates(*full.system).first);
  EXPECT_EQ(rc::check::checkTimelockFree(*full.system).verdict, rc::check::checkTimelockFree(*chased.system).verdict);
}

}  // namespace
