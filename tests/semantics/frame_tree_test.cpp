// Operations called from during actions run beside the rest of the machine (semantics.md §4.2:
// a composite's during action runs in parallel with its body, and a call is a process of its
// own): each thread runs its calls on a stack of its own, the frame tree of frame.h. The
// traces below are derived by hand from the language definition.
#include <gtest/gtest.h>

#include "semantics_util.h"

namespace rc::semantics::testing {
namespace {

using Set = std::set<std::string>;

// The operation called from A's during action outputs `a` twice; the inner transition B → D
// (trigger b) happens between the two outputs and the operation goes on: only a transition
// out of A (trigger c) abandons it.
TEST(FrameTree, OperationFromAnOuterDuringActionKeepsRunningAcrossAnInnerTransition) {
  auto b = build(R"(package P
interface E { event a event b event c }
interface I { op() }
operation op() {
  uses E
  initial i
  final f
  transition t { from i to f action a ; a }
}
controller C {
  uses E
  opref r = op
  stm S {
    uses E
    requires I
    initial i
    state A {
      during op()
      initial j
      state B {}
      state D {}
      transition u { from j to B }
      transition v { from B to D trigger b }
    }
    state F {}
    transition t0 { from i to A }
    transition w { from A to F trigger c }
  }
  connection C on b to S on b
  connection C on c to S on c
  connection S on a to C on a
}
)", "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 4);
  EXPECT_TRUE(t.count("P::C::a.out, P::C::b.in, P::C::a.out")) << "the inner transition leaves the call running";
  // Neither abandoned nor started again: the one call outputs `a` twice in all.
  EXPECT_FALSE(t.count("P::C::a.out, P::C::b.in, P::C::a.out, P::C::a.out"));
  EXPECT_TRUE(t.count("P::C::b.in, P::C::a.out, P::C::a.out"));
  EXPECT_TRUE(t.count("P::C::a.out, P::C::a.out, P::C::b.in"));
  EXPECT_TRUE(t.count("P::C::a.out, P::C::c.in"));
  EXPECT_FALSE(t.count("P::C::a.out, P::C::c.in, P::C::a.out")) << "leaving A abandons the call";
}

// clocks8's shape: the during action of A calls op1 and the action of the inner transition
// calls op2, both after one tock. Each resets its clock and waits for the other's to be zero,
// so they finish only if they run at the same instant; then the outer transition outputs
// `done`. One tock, then `done` (later ones too: the output is not urgent); never before it.
TEST(FrameTree, OperationsCalledFromADuringAndATransitionActionResetClocksAtTheSameInstant) {
  auto b = build(R"(package P
interface E { event done }
interface K { clock C1 clock C2 }
interface I { op1() op2() }
operation op1() {
  requires K
  initial i
  state s { entry #C1 }
  final f
  transition t0 { from i to s }
  transition t1 { from s to f condition since(C2) == 0 }
}
operation op2() {
  requires K
  initial i
  state s { entry #C2 }
  final f
  transition t0 { from i to s }
  transition t1 { from s to f condition since(C1) == 0 }
}
controller C {
  uses E
  opref r1 = op1
  opref r2 = op2
  stm S {
    uses E
    requires I
    var d1 : boolean = false , d2 : boolean = false
    clock C1
    clock C2
    initial i
    state A {
      during wait(1) ; op1() ; d1 = true
      initial j
      state B {}
      final g
      transition u { from j to B }
      transition v { from B to g action wait(1) ; op2() ; d2 = true }
    }
    final f
    transition t0 { from i to A }
    transition t1 { from A to f condition d1 /\ d2 action done }
  }
  connection S on done to C on done
}
)", "P::C", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  EXPECT_TRUE(t.count("tock, P::C::done.out")) << "both operations finish at time 1";
  EXPECT_TRUE(t.count("tock, tock, P::C::done.out"));
  EXPECT_FALSE(t.count("P::C::done.out"));
}

// An operation whose composite state runs two during actions at once: s3's outputs `a`, the
// inner state s5's calls op2, which outputs `b` twice. The three outputs interleave in every
// order that keeps op2's two `b`s in sequence.
TEST(FrameTree, AnOperationsCompositeStateRunsTwoDuringActionsAtOnce) {
  auto b = build(R"(package P
interface E { event a event b }
interface I { op2() }
interface J { op1() }
operation op2() {
  uses E
  initial i
  final f
  transition t { from i to f action b ; b }
}
operation op1() {
  uses E
  requires I
  initial i
  state s3 {
    during a
    initial j
    state s5 { during op2() }
    transition u { from j to s5 }
  }
  transition t0 { from i to s3 }
}
controller C {
  uses E
  opref r1 = op1
  opref r2 = op2
  stm S {
    uses E
    requires J
    initial i
    state s { entry op1() }
    transition t0 { from i to s }
  }
  connection S on a to C on a
  connection S on b to C on b
}
)", "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  EXPECT_TRUE(t.count("P::C::b.out, P::C::a.out, P::C::b.out")) << "s3's during action runs beside s5's call";
  EXPECT_TRUE(t.count("P::C::a.out, P::C::b.out, P::C::b.out"));
  EXPECT_TRUE(t.count("P::C::b.out, P::C::b.out, P::C::a.out"));
  EXPECT_FALSE(t.count("P::C::a.out, P::C::a.out")) << "a during action runs once";
}

// Two during threads call an operation each, in either order: the frame tree is stored in a
// canonical order, so both orders reach one state. By hand: i; j; B entered with both calls
// pending; then each of the two calls is pending, started (at its initial junction) or at its
// state s: 3 × 3 = 9 states — 11 in all. An encoding in call order would give 13.
TEST(FrameTree, CallsFromTwoDuringThreadsInEitherOrderReachOneState) {
  auto b = build(R"(package P
interface I { opA() opB() }
operation opA() { initial i state s {} transition t { from i to s } }
operation opB() { initial i state s {} transition t { from i to s } }
controller C {
  opref ra = opA
  opref rb = opB
  stm S {
    requires I
    initial i
    state A {
      during opA()
      initial j
      state B { during opB() }
      transition u { from j to B }
    }
    transition t0 { from i to A }
  }
}
)", "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(countStates(*b.system).first, 11u);
}

// A transition deadline counts from the transition becoming available (semantics.md §6.5):
// t1 is available from time 1 (its guard), so e must happen by time 3, not by time 2.
TEST(FrameTree, TransitionDeadlineCountsFromTheTransitionBecomingAvailable) {
  auto b = build(R"(package P
stm S {
  event e
  clock K
  initial i
  state s {}
  state s2 {}
  transition t0 { from i to s action #K }
  transition t1 { from s to s2 trigger e <{2} condition since(K) >= 1 }
}
)", "P::S", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 4);
  EXPECT_TRUE(t.count("tock, tock, tock, P::S::e.in"));
  EXPECT_FALSE(t.count("tock, tock, tock, tock"));
}

}  // namespace
}  // namespace rc::semantics::testing
