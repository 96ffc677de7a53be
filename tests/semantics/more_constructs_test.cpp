// More constructs: operations with clocks, wait over a set, shared variables, reachability,
// clock initialisation, and the size of small LTSs derived by hand.
#include <gtest/gtest.h>

#include "check/checks.h"
#include "semantics_util.h"

namespace rc::semantics::testing {
namespace {

using Set = std::set<std::string>;

TEST(Timed, OperationClocksRunWhileTheCallerWaits) {
  // test5's shape: 3 tocks in the machine, then the operation resets its own clock and waits
  // for it: the output comes after 6 tocks, not before.
  auto b = build(R"(package P
interface I { op() }
operation op() {
  event o
  clock T1
  initial i
  state s {}
  final f
  transition t0 { from i to s action #T1 }
  transition t1 { from s to f condition since(T1) > 2 action o }
}
controller C {
  event o
  opref r = op
  stm S {
    event o
    requires I
    clock T
    initial i
    state s {}
    final f
    transition t0 { from i to s action #T }
    transition t1 { from s to f condition since(T) > 2 action op() }
  }
  connection S on o to C on o
}
)", "P::C", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 7);
  EXPECT_TRUE(t.count("tock, tock, tock, tock, tock, tock, P::C::o.out"));
  EXPECT_FALSE(t.count("tock, tock, tock, tock, tock, P::C::o.out"));
}

TEST(Timed, WaitOverASetIsAnInternalChoice) {
  auto b = build(R"(package P
stm S {
  event o
  initial i
  state s0 { entry wait({1, 2}) ; o }
  transition t0 { from i to s0 }
})", "P::S", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  EXPECT_TRUE(t.count("tock, P::S::o.out"));
  EXPECT_TRUE(t.count("tock, tock, P::S::o.out"));
  EXPECT_FALSE(t.count("P::S::o.out"));
  EXPECT_EQ(check::checkDeterministic(*b.system).verdict, check::Verdict::Fails);
}

TEST(Timed, TerminateIsNotUrgentButTickIs) {
  auto b = build(R"(package P
stm S { initial i final f transition t { from i to f } })", "P::S", true);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(traces(*b.system, 3),
            (Set{"", "P::S::terminate", "P::S::terminate, ✓", "tock", "tock, P::S::terminate",
                 "tock, P::S::terminate, ✓", "tock, tock", "tock, tock, P::S::terminate", "tock, tock, tock"}));
  EXPECT_EQ(check::checkTimedDeadlockFree(*b.system).verdict, check::Verdict::Holds);
  EXPECT_EQ(check::checkTimelockFree(*b.system).verdict, check::Verdict::Fails);  // it can terminate
}

TEST(Controller, SharedVariableIsOneCopy) {
  auto b = build(R"(package P
interface V { var x : nat }
controller C {
  requires V
  event seen : nat
  stm W {
    requires V
    event go
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger go action x = 2 }
  }
  stm R {
    requires V
    event seen : nat
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s action seen!x }
  }
  connection R on seen to C on seen
}
)", "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 1);
  // `go` is not connected: W writes x on its own (τ), before or after R reads it.
  EXPECT_TRUE(t.count("P::C::seen.out.0"));
  EXPECT_TRUE(t.count("P::C::seen.out.2"));
  Set t2 = traces(*b.system, 2);
  EXPECT_TRUE(t2.count("P::C::seen.out.0, P::C::seen.out.2"));
  EXPECT_FALSE(t2.count("P::C::seen.out.2, P::C::seen.out.0"));  // one copy: R sees W's write
}

TEST(Machine, ReachabilityAndSmallStateCounts) {
  auto b = build(R"(package P
stm S {
  event a
  initial i
  state s0 {}
  state s1 {}
  state never {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s1 trigger a }
  transition t2 { from s1 to s0 trigger a }
})", "P::S", false);
  ASSERT_TRUE(b.system) << b.errors;
  const auto& model = b.project->model;
  const ast::Decl* s1 = findElement(model, "P::S::s1");
  const ast::Decl* never = findElement(model, "P::S::never");
  ASSERT_TRUE(s1 && never);
  auto r1 = check::checkNoReachableState(*b.system, [&](std::string_view s) { return b.system->isEntered(s, s1); });
  EXPECT_EQ(r1.verdict, check::Verdict::Fails);  // s1 is reachable: the "no such state" check fails
  auto r2 = check::checkNoReachableState(*b.system, [&](std::string_view s) { return b.system->isEntered(s, never); });
  EXPECT_EQ(r2.verdict, check::Verdict::Holds);
  // i, s0, s1: three states (the initial junction, then each state idle).
  EXPECT_EQ(countStates(*b.system).first, 3u);
}

TEST(Machine, TwoIndependentMachinesMultiply) {
  // A controller of two counters with unconnected events: the product of 1 + 3 states each
  // (the initial junction, then x = 0, 1, 2), minus nothing: 16 states.
  auto b = build(R"(package P
controller C {
  stm A { event e var x : nat initial i state s {} transition t0 { from i to s }
          transition t1 { from s to s trigger e condition x < 2 action x = x + 1 } }
  stm B { event e var x : nat initial i state s {} transition t0 { from i to s }
          transition t1 { from s to s trigger e condition x < 2 action x = x + 1 } }
}
)", "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_EQ(countStates(*b.system).first, 16u);
}

}  // namespace
}  // namespace rc::semantics::testing

namespace rc::semantics::testing {
namespace {

TEST(Operation, ParametersComeFromWithClauses) {
  auto project = sema::checkBuffers({{"m.rct", R"(package P
operation op(x : nat) {
  event b : nat
  initial i
  final f
  transition t { from i to f action b!x }
}
)"},
                                     {"a.assertions", R"(import P::*
assertion A : op terminates with parameter x of op set to 2
)"}});
  ASSERT_FALSE(project->diags.hasErrors());
  const ast::AssertionDecl* assertion = nullptr;
  for (const auto& f : project->model.files)
    for (const auto& it : f->items)
      if (const auto* a = ast::as<ast::AssertionDecl>(it.get())) assertion = a;
  ASSERT_TRUE(assertion);
  InstantiationRequest req;
  req.with = &assertion->with;
  auto inst = instantiate(project->model, req, project->diags);
  ASSERT_TRUE(inst);
  auto system = buildSystem(project->model, *findElement(project->model, "P::op"), *inst, {}, project->diags);
  ASSERT_TRUE(system);
  // An operation ends with ✓, no `terminate` (semantics.md §4.5).
  EXPECT_EQ(traces(*system, 2), (std::set<std::string>{"", "P::OP_op::b.out.2", "P::OP_op::b.out.2, ✓"}));
}

}  // namespace
}  // namespace rc::semantics::testing
