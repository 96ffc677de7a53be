// RoboTool's machine parts named in csp blocks (verify/machine_parts.h): the memory channels
// `…::get_x` / `…::set_x`, the memory `…::varMemory(id__)` and its cells, the state clocks
// `…::Clock_CLID_S(id__, x)` with `…::get_CLID_S`. Each verdict below is derived by hand from
// the definitions RoboTool generates (navigation csp-gen, `defs/*.csp`):
//   Memory_x(v) = get_x!v -> Memory_x(v) [] set_x?y -> Memory_x(y) [] terminate -> SKIP
//   varMemory(id__) = Memory_x(default of x's type)          (one cell here)
//   Clock_CLID_S(id__, t) = TimeOut_1(S::entered -> Clock(0) [] get_CLID_S!t -> Clock(t)
//                                     [] terminate -> SKIP, Clock(t + 1))
// and D__/O__ hide every memory and clock event.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sema/driver.h"
#include "verify/assertions.h"
#include "verify/checks.h"

namespace {

using namespace rc::verify;

// x : nat, default 0; core_nat is {0..2} (no literals beyond the default range).
const char* kModel = R"(package p
interface I { event e : nat }
stm S {
  var x : nat
  uses I
  initial i0
  state A { }
  transition t0 { from i0 to A }
  transition t1 { from A to A trigger e?x }
}
interface J { var y : nat }
stm T { requires J initial i0 state B { } transition t0 { from i0 to B } }
)";

const char* kAssertions = R"(import p::*
untimed csp U csp-begin
-- 1: the memory starts at the default 0, reads back what it was given, and ends on terminate.
assert p::S::varMemory(0) :[has trace]: <p::S::get_x.0, p::S::set_x.2, p::S::get_x.2, p::S::terminate>
-- 2: before any write it cannot read 1.
assert not p::S::varMemory(0) :[has trace]: <p::S::get_x.1>
-- 3: a cell started elsewhere reads its own value.
assert p::S::Memory_x(1) :[has trace]: <p::S::get_x.1, p::S::get_x.1>
-- 4, 5: the machine hides its memory: it never does set_x, though it does e.in.1.
assert not p::S::O__(0) :[has trace]: <p::S::set_x.1>
assert p::S::O__(0) :[has trace]: <p::S::e.in.1>
-- 6: Events holds the memory channels: hiding every other event leaves get_x visible.
assert not STOP [T= p::S::varMemory(0) \ diff(Events, {| p::S::get_x |})
-- 7: {| p::S::set_x |} has one event per value of nat, {0..2}: Count can terminate only so.
Count = if card({| p::S::set_x |}) == 3 and member(p::S::set_x.2, Events) then SKIP else STOP
assert Count [T= SKIP
-- 8: RoboTool's processes with the memory traffic visible are not produced: error.
assert p::S::Behaviour(0) :[deadlock free]
-- 9: the memory hidden on getsetLocalChannels, as Stateful hides it, leaves only terminate.
assert p::S::terminate -> SKIP [T= p::S::varMemory(0) \ p::S::getsetLocalChannels
-- 10: no shared variable: no external writes.
Empty = if empty(p::S::shared_variable_events) and card(p::S::getsetLocalChannels) == 6 then SKIP else STOP
assert Empty [T= SKIP
-- 11, 12: T's y is shared (required): its cell also takes the other machines' writes, set_EXT_y,
-- which are T's shared_variable_events and not among its local channels.
assert p::T::varMemory(0) :[has trace]: <p::T::set_EXT_y.2, p::T::get_y.2, p::T::set_y.1, p::T::get_y.1>
Shared = if member(p::T::set_EXT_y.1, p::T::shared_variable_events) and empty(p::T::getsetLocalChannels) then SKIP else STOP
assert Shared [T= SKIP
csp-end
timed csp T csp-begin
Timed(OneStep) {
-- T#1: the state clock counts tocks, and entering A restarts it.
assert p::S::Clock_CLID_A(0, 0) :[has trace]: <p::S::get_CLID_A.0, tock, tock, p::S::get_CLID_A.2, p::S::A::entered, p::S::get_CLID_A.0>
-- T#2: after one tock it cannot read 0.
assert not p::S::Clock_CLID_A(0, 0) :[has trace]: <tock, p::S::get_CLID_A.0>
-- T#3: StateClocks is A's clock (the only state); stateClockSync holds its reads and A::entered.
assert p::S::StateClocks(0) :[has trace]: <tock, p::S::get_CLID_A.1>
Sync = if member(p::S::A::entered, p::S::stateClockSync) and member(p::S::get_CLID_A.3, p::S::stateClockSync) then SKIP else STOP
assert Sync [T= SKIP
}
csp-end
)";

std::map<std::string, AssertionResult> verifyAll() {
  auto project = rc::sema::checkBuffers({{"m.rct", kModel}, {"m.assertions", kAssertions}});
  EXPECT_TRUE(project);
  std::map<std::string, AssertionResult> out;
  if (!project) return out;
  VerifySettings settings;
  for (const auto& e : collectAssertions(project->model, {})) out.emplace(e.name, verifyAssertion(*project, e, settings));
  return out;
}

TEST(MachineParts, MemoryAndClockProcessesMeanWhatTheyMeanUnderFdr) {
  auto r = verifyAll();
  ASSERT_EQ(r.size(), 16u);
  for (const char* name : {"U#1", "U#2", "U#3", "U#4", "U#5", "U#6", "U#7", "U#9", "U#10", "U#11", "U#12", "T#1", "T#2", "T#3", "T#4"})
    EXPECT_EQ(r.at(name).verdict, AssertionVerdict::Holds) << name << ": " << r.at(name).message;
  EXPECT_EQ(r.at("U#8").verdict, AssertionVerdict::Error);
  EXPECT_NE(r.at("U#8").message.find("memory or clock events visible"), std::string::npos) << r.at("U#8").message;
}

}  // namespace
