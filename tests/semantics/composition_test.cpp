// Controllers, modules, connections, buffers and defined operations (semantics.md §4.5, §7, §8).
#include <gtest/gtest.h>

#include "check/checks.h"
#include "semantics_util.h"

namespace rc::semantics::testing {
namespace {

using Set = std::set<std::string>;

const char* kTwoMachines = R"(package P
interface E { event go event done }
controller C {
  uses E
  stm A {
    event go
    event ping : nat
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger go action ping!1 }
  }
  stm B {
    event pong : nat
    event done
    var v : nat
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger pong?v action done }
  }
  connection C on go to A on go
  connection A on ping to B on pong
  connection B on done to C on done
}
)";

TEST(Controller, SynchronousConnectionIsHidden) {
  auto b = build(kTwoMachines, "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  EXPECT_TRUE(t.count("P::C::go.in, P::C::done.out"));
  EXPECT_TRUE(t.count("P::C::go.in, P::C::done.out, P::C::go.in"));
  EXPECT_FALSE(t.count("P::C::done.out"));
  for (const auto& tr : t) EXPECT_EQ(tr.find("ping"), std::string::npos) << tr;
  EXPECT_EQ(check::checkDeadlockFree(*b.system).verdict, check::Verdict::Holds);
}

TEST(Controller, DefinedOperationRunsInline) {
  // test3: the controller defines `op`, so its call is replaced by the operation's behaviour.
  auto b = build(R"(package P
operation op(x : nat) {
  event a : nat
  event b : nat
  var y : nat
  initial i
  state s {}
  final f
  transition t1 { from i to s }
  transition t2 { from s to f trigger a?y action b!(x + y) }
}
interface I { op(x : nat) }
controller C {
  event e : nat
  event f : nat
  opref r = op
  stm S {
    event a : nat
    event b : nat
    requires I
    initial i
    final f
    transition t { from i to f action op(1) }
  }
  connection C on e to S on a
  connection S on b to C on f
}
)", "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 4);
  EXPECT_TRUE(t.count("P::C::e.in.0, P::C::f.out.1, P::C::terminate, ✓"));
  EXPECT_TRUE(t.count("P::C::e.in.1, P::C::f.out.2"));
  EXPECT_TRUE(t.count("P::C::e.in.2, P::C::f.out.1"));  // Plus(1, 2) leaves core_nat: stays 1
}

TEST(Controller, AnOperationDefinedWithoutNodesIsCalledAsAnUndefinedOne) {
  // docs/decisions.md 11 (Harvester's CHTBA): the definition only names the signature, as a
  // function without a body does, so its call is the visible event opCall.x and returns at once.
  auto b = build(R"(package P
operation op(x : nat) { }
interface I { op(x : nat) }
controller C {
  event f : nat
  opref r = op
  stm S {
    event b : nat
    requires I
    initial i
    final f
    transition t { from i to f action op(1) ; b!2 }
  }
  connection S on b to C on f
}
)", "P::C", false, {{"core_nat", "{0..2}"}});
  ASSERT_TRUE(b.system) << b.errors;
  const Set t = traces(*b.system, 4);
  EXPECT_EQ(t, (Set{"", "P::C::opCall.1", "P::C::opCall.1, P::C::f.out.2", "P::C::opCall.1, P::C::f.out.2, P::C::terminate",
                     "P::C::opCall.1, P::C::f.out.2, P::C::terminate, ✓"}));
}

TEST(Module, AsynchronousBufferOverwrites) {
  auto b = build(R"(package P
interface E { event x : nat event y : nat }
robotic platform RP { uses E }
controller C1 {
  uses E
  stm M {
    uses E
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger x?v action y!v }
    var v : nat
  }
  connection C1 on x to M on x
  connection M on y to C1 on y
}
controller C2 {
  event y : nat
  event z : nat
  stm N {
    event y : nat
    event z : nat
    var w : nat
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger y?w action z!w }
  }
  connection C2 on y to N on y
  connection N on z to C2 on z
}
module Mod {
  rref rp = RP
  cref c1 = C1
  cref c2 = C2
  connection rp on x to c1 on x ( _async )
  connection c1 on y to c2 on y ( _async )
}
)", "P::Mod", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  EXPECT_TRUE(t.count("P::Mod::x.in.1, P::Mod::x.in.2"));
  for (const auto& tr : t) {
    EXPECT_EQ(tr.find("::y"), std::string::npos) << tr;
    EXPECT_EQ(tr.find("::z"), std::string::npos) << tr;  // z is not connected to the platform
  }
  EXPECT_EQ(check::checkDivergenceFree(*b.system).verdict, check::Verdict::Holds);
}

TEST(Controller, TerminationNeedsEveryMachine) {
  auto b = build(R"(package P
controller C {
  stm A { initial i final f transition t { from i to f } }
  stm B { event a initial i state s {} final f transition t0 { from i to s } transition t1 { from s to f trigger a } }
}
)", "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  // B's `a` is not connected: hidden, so B may finish on its own; termination is joint.
  EXPECT_EQ(traces(*b.system, 2), (Set{"", "P::C::terminate", "P::C::terminate, ✓"}));
}

TEST(Timed, MaximalProgressAcrossMachines) {
  auto b = build(kTwoMachines, "P::C", true);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 3);
  // The hidden ping/pong is urgent; `done` (visible) may wait.
  EXPECT_TRUE(t.count("P::C::go.in, tock, P::C::done.out"));
  EXPECT_TRUE(t.count("tock, P::C::go.in, P::C::done.out"));
  EXPECT_EQ(check::checkTimedDeadlockFree(*b.system).verdict, check::Verdict::Holds);
}

// W writes the shared x and then tells R, which outputs the x it sees. Untimed, the write may
// not have reached R's copy yet (0 or 1); timed, a tock between the write and the signal
// guarantees it (semantics.md §5; the corpus tests test8 and rp-var-visible).
const char* kSharedVariable = R"(package P
interface X { var x : nat }
interface E { event seen : nat }
controller C {
  uses X
  uses E
  stm W {
    requires X
    event sig
    initial i
    state s {}
    final f
    transition t0 { from i to s action x = 1 ; WAIT_HERE sig }
    transition t1 { from s to f }
  }
  stm R {
    requires X
    event sig
    event seen : nat
    initial i
    state s {}
    final f
    transition t0 { from i to s }
    transition t1 { from s to f trigger sig action seen!x }
  }
  connection W on sig to R on sig
  connection R on seen to C on seen
}
)";

std::string withWait(const std::string& wait) {
  std::string m = kSharedVariable;
  m.replace(m.find("WAIT_HERE"), 9, wait);
  return m;
}

TEST(SharedVariables, AWriteReachesTheOtherMachinesCopyBeforeTimePasses) {
  auto untimed = build(withWait(""), "P::C", false);
  ASSERT_TRUE(untimed.system) << untimed.errors;
  Set t = traces(*untimed.system, 1);
  EXPECT_TRUE(t.count("P::C::seen.out.0")) << "not yet propagated";
  EXPECT_TRUE(t.count("P::C::seen.out.1")) << "propagated";
  auto timed = build(withWait("wait(1) ;"), "P::C", true);
  ASSERT_TRUE(timed.system) << timed.errors;
  Set u = traces(*timed.system, 2);
  EXPECT_TRUE(u.count("tock, P::C::seen.out.1"));
  EXPECT_FALSE(u.count("tock, P::C::seen.out.0"));
}

// A variable the module's platform provides: every write by the software is a visible
// `M::set_v.value`, at once; a platform's own initialiser reaches the machines' copies by an
// internal step (before that they read the default).
TEST(SharedVariables, PlatformVariablesAreSetVisiblyAndInitialisedByThePlatform) {
  auto b = build(R"(package P
interface PV { var v : nat }
interface I { var y : nat }
interface E { event out : nat }
robotic platform RP { provides PV var y : nat = 2 uses E }
controller C {
  requires PV
  requires I
  uses E
  stm S {
    requires PV
    requires I
    event out : nat
    initial i
    state s {}
    transition t0 { from i to s action v = 1 ; out!y }
  }
  connection S on out to C on out
}
module M {
  rref rp = RP
  cref c = C
  connection c on out to rp on out ( _async )
}
)", "P::M", false);
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 2);
  EXPECT_TRUE(t.count("P::M::set_v.1, P::M::out.out.2")) << "the platform's y = 2 propagated";
  EXPECT_TRUE(t.count("P::M::set_v.1, P::M::out.out.0")) << "not yet propagated";
  EXPECT_FALSE(t.count("P::M::out.out.2")) << "the write comes first";
}

// A defined operation called from the during action of a composite state runs beside the
// inner states in the checker (frame_tree_test.cpp), so the checker's build says nothing; the
// generated code still serialises it, so the replay build (conform's) warns at the call. A
// simple state's during action is fine in both.
TEST(Limits, OperationCalledFromACompositeDuringActionIsWarnedOnlyForGeneratedCode) {
  auto warnings = [](const std::string& stateBody, bool replay) {
    auto b = build(R"(package P
interface I { op() }
operation op() { initial i final f transition t { from i to f action wait(1) } }
controller C {
  opref o = op
  stm S {
    requires I
    initial i
    state A {
      during op()
      )" + stateBody + R"(
    }
    transition t0 { from i to A }
  }
}
)", "P::C", true, {}, replay);
    EXPECT_TRUE(b.system) << b.errors;
    int n = 0;
    for (const auto& d : b.project->diags.all()) {
      if (d.code == "GENDURINGOP") ++n;
      EXPECT_NE(d.code, "SEMDURINGOP");
    }
    return n;
  };
  EXPECT_EQ(warnings("initial j state B { } transition u { from j to B }", false), 0);
  EXPECT_EQ(warnings("initial j state B { } transition u { from j to B }", true), 1);
  EXPECT_EQ(warnings("", true), 0);
}

}  // namespace
}  // namespace rc::semantics::testing
