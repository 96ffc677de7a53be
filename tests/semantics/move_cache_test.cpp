// Memoised local moves (semantics/local_moves.h) on models made for the cases where the
// cached path merges tails: synchronisations whose two sides both write shared variables,
// termination after writes, a tock that ends a wait followed by a write, and buffers. Each
// system's whole state space is searched with and without the cache, in lockstep, and every
// state must have the same transitions in the same order; the traces checked by hand make
// sure the models do what they are meant to.
#include "semantics/lockstep.h"
#include "semantics/semantics_util.h"

namespace rc::semantics {
namespace {

using testing::build;
using testing::traces;

std::string compareWithInterpreter(const std::string& rct, const std::string& element, bool timed,
                                   bool* cached = nullptr) {
  auto withCache = build(rct, element, timed);
  if (!withCache.system) return withCache.errors;
  // The same model built again, the cache off.
  InstantiationRequest request;
  request.timed = timed;
  auto inst = instantiate(withCache.project->model, request, withCache.project->diags);
  SystemOptions options;
  options.timed = timed;
  options.cacheLocalMoves = false;
  auto plain = buildSystem(withCache.project->model, *testing::findElement(withCache.project->model, element), *inst,
                           options, withCache.project->diags);
  if (!plain) return "no plain system";
  const std::string difference = testing::compareInLockstep(*withCache.system, *plain);
  if (!difference.empty()) return difference;
  if (cached) *cached = withCache.system->cachesLocalMoves();
  return "";
}

// W outputs sig and then writes x; R takes sig and writes x in the same step's action: the
// synchronisation changes both machines' copies of x, then propagation runs; both end.
const char* kBothWrite = R"(package P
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
    transition t0 { from i to s action sig ; x = 1 }
    transition t1 { from s to f action x = 3 }
  }
  stm R {
    requires X
    event sig
    event seen : nat
    initial i
    state w {}
    state s {}
    final f
    transition t0 { from i to w }
    transition t2 { from w to s trigger sig action x = 2 }
    transition t1 { from s to f action seen!x }
  }
  connection W on sig to R on sig
  connection R on seen to C on seen
}
)";

TEST(MoveCache, SynchronisationsThatWriteOnBothSidesGiveTheInterpretersTransitions) {
  for (bool timed : {false, true}) {
    bool cached = false;
    EXPECT_EQ(compareWithInterpreter(kBothWrite, "P::C", timed, &cached), "") << (timed ? "timed" : "untimed");
    EXPECT_TRUE(cached) << "the shared-variable instances are keyed by the tail";
  }
  // By hand: R outputs the x its copy holds: its own 2, or W's 1 or 3 once propagated.
  auto b = build(kBothWrite, "P::C", false);
  ASSERT_TRUE(b.system) << b.errors;
  std::set<std::string> t = traces(*b.system, 1);
  EXPECT_TRUE(t.count("P::C::seen.out.2"));
  EXPECT_TRUE(t.count("P::C::seen.out.1"));
  EXPECT_TRUE(t.count("P::C::seen.out.3"));
  EXPECT_FALSE(t.count("P::C::seen.out.0")) << "R wrote 2 before it outputs";
}

// Timed: W waits one tock and then writes; the tock that ends the wait writes W's copy, which
// the tock successor's tail must carry.
TEST(MoveCache, ATockThatEndsAWaitAndWritesGivesTheInterpretersTransitions) {
  std::string m = kBothWrite;
  m.replace(m.find("action x = 3"), 12, "action wait(1) ; x = 3");
  bool cached = false;
  EXPECT_EQ(compareWithInterpreter(m, "P::C", true, &cached), "");
  EXPECT_TRUE(cached);
}

// Two independent counters and a one-place buffer between two controllers of a module.
TEST(MoveCache, BuffersAndIndependentMachinesGiveTheInterpretersTransitions) {
  const char* model = R"(package P
interface E { event a : nat event b }
controller Send {
  uses E
  stm S {
    uses E
    var n : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s condition n < 2 action a!n ; n = n + 1 }
  }
  stm T {
    uses E
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger b }
  }
  connection S on a to Send on a
  connection Send on b to T on b
}
controller Recv {
  uses E
  stm Q {
    uses E
    var m : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger a?m }
  }
  connection Recv on a to Q on a
}
robotic platform RP { uses E }
module M {
  rref rp = RP
  cref c1 = Send
  cref c2 = Recv
  connection c1 on a to c2 on a ( _async )
  connection rp on b to c1 on b ( _async )
}
)";
  for (bool timed : {false, true}) {
    bool cached = false;
    EXPECT_EQ(compareWithInterpreter(model, "P::M", timed, &cached), "") << (timed ? "timed" : "untimed");
    EXPECT_TRUE(cached);
  }
}

}  // namespace
}  // namespace rc::semantics
