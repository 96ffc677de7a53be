// The system conform replays traces on (SystemOptions::replay): inputs are completed with the
// value that is there instead of being offered value by value, and channels too large to
// enumerate name their events as they occur. Its traces must be the checker's.
#include <gtest/gtest.h>

#include <algorithm>

#include "semantics/replay.h"
#include "semantics_util.h"

namespace rc::semantics::testing {
namespace {

using Set = std::set<std::string>;

// Seq(Seq(nat * nat * nat)) at core_nat = {0..2}, sequences of at most 2 elements:
// 27 triples, 1 + 27 + 27² = 757 inner sequences, 1 + 757 + 757² = 573,807 outer ones — more
// than the 65,536 values a carrier may have.
const char* kInternalHuge = R"(package P
controller C {
  event ok
  event bad
  stm Sender {
    event x : Seq(Seq(nat * nat * nat))
    initial i
    state s {}
    transition t0 { from i to s action x!< <(|1, 2, 0|)> > }
  }
  stm Receiver {
    event x : Seq(Seq(nat * nat * nat))
    event ok
    event bad
    var v : Seq(Seq(nat * nat * nat))
    initial i
    state s {}
    state a {}
    state b {}
    transition t0 { from i to s }
    transition t1 { from s to a trigger x?v }
    transition t2 { from a to b condition v == < <(|1, 2, 0|)> > action ok }
    transition t3 { from a to b condition v != < <(|1, 2, 0|)> > action bad }
  }
  connection Sender on x to Receiver on x
  connection Receiver on ok to C on ok
  connection Receiver on bad to C on bad
}
)";

TEST(Replay, InternalSynchronisationOfAHugeTypeTakesTheSentValue) {
  auto b = build(kInternalHuge, "P::C", true, {}, true);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_TRUE(replayTrace(*b.system, {"P::C::ok.out"}).conforms);
  EXPECT_TRUE(replayTrace(*b.system, {"P::C::ok.out", "tock", "tock"}).conforms);
  auto r = replayTrace(*b.system, {"P::C::bad.out"});
  EXPECT_FALSE(r.conforms);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(std::count(r.allowed.begin(), r.allowed.end(), "P::C::ok.out"));
  EXPECT_FALSE(std::count(r.allowed.begin(), r.allowed.end(), "P::C::bad.out"));
  // Two instances, each a few positions: the start's τ-closure is tiny (it was one successor
  // per value of the type, each a copy of the whole configuration).
  ReplayOptions small;
  small.maxStates = 20;
  EXPECT_TRUE(replayTrace(*b.system, {"P::C::ok.out"}, small).conforms);

  // The checker offers the input value by value, which it cannot here: an error, no verdict.
  auto checked = build(kInternalHuge, "P::C", true);
  ASSERT_TRUE(checked.system) << checked.errors;
  countStates(*checked.system, 1000);
  ASSERT_TRUE(checked.system->runtimeError());
  EXPECT_NE(checked.system->runtimeError()->find("cannot enumerate"), std::string::npos);
}

const char* kVisibleHuge = R"(package P
stm M {
  event img : Seq(Seq(nat * nat * nat))
  event ok
  event bad
  var v : Seq(Seq(nat * nat * nat))
  initial i
  state s {}
  state a {}
  transition t0 { from i to s }
  transition t1 { from s to a trigger img?v }
  transition t2 { from a to s condition v == < <(|1, 2, 0|)> > action ok }
  transition t3 { from a to s condition v != < <(|1, 2, 0|)> > action bad }
}
)";

TEST(Replay, VisibleInputOfAHugeTypeTakesTheRecordedValue) {
  auto b = build(kVisibleHuge, "P::M", true, {}, true);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_TRUE(replayTrace(*b.system, {"P::M::img.in.<<(1, 2, 0)>>", "P::M::ok.out"}).conforms);
  EXPECT_TRUE(replayTrace(*b.system, {"P::M::img.in.<<(1, 2, 0)>, <>>", "P::M::bad.out", "tock",
                                      "P::M::img.in.<>", "P::M::bad.out"})
                  .conforms);
  EXPECT_FALSE(replayTrace(*b.system, {"P::M::img.in.<<(1, 2, 0)>>", "P::M::bad.out"}).conforms);
  // Values outside the bounded type are not inputs the model takes: 3 is not in core_nat, and
  // three elements are more than a sequence holds.
  auto outside = replayTrace(*b.system, {"P::M::img.in.<<(3, 0, 0)>>"});
  EXPECT_FALSE(outside.conforms);
  EXPECT_TRUE(outside.error.empty()) << outside.error;
  EXPECT_FALSE(replayTrace(*b.system, {"P::M::img.in.<<>, <>, <>>"}).conforms);
  EXPECT_FALSE(replayTrace(*b.system, {"P::M::img.in.<<(1, 2)>>"}).conforms);

  // The checker needs every event of the alphabet: it refuses to build the system.
  auto checked = build(kVisibleHuge, "P::M", true);
  EXPECT_FALSE(checked.system);
  EXPECT_NE(checked.errors.find("more than 65536"), std::string::npos) << checked.errors;
}

// Inputs of relation and function types are read as the engine prints them: sets of pairs (here
// types too large to enumerate at core_nat = {0..2}, 2^27 and 3^27 values, so that the replay
// reads the recorded value instead of matching it among the alphabet's events).
const char* kRelationInput = R"(package P
stm M {
  event rel : (nat * nat) <-> nat
  event fun : (nat * nat * nat) -> boolean
  event ok
  event bad
  var v : (nat * nat) <-> nat
  var w : (nat * nat * nat) -> boolean
  initial i
  state s {}
  state a {}
  state b {}
  transition t0 { from i to s }
  transition t1 { from s to a trigger rel?v }
  transition t2 { from a to b condition v == {(| (| 1, 1 |), 2 |), (| (| 1, 1 |), 0 |)} action ok }
  transition t3 { from a to b condition v != {(| (| 1, 1 |), 2 |), (| (| 1, 1 |), 0 |)} action bad }
  transition t4 { from b to s trigger fun?w condition w == {(| (| 0, 1, 2 |), true |)} action ok }
}
)";

TEST(Replay, InputsOfRelationAndFunctionTypesReadAsSetsOfPairs) {
  auto b = build(kRelationInput, "P::M", true, {}, true);
  ASSERT_TRUE(b.system) << b.errors;
  EXPECT_TRUE(replayTrace(*b.system, {"P::M::rel.in.{((1, 1), 0), ((1, 1), 2)}", "P::M::ok.out",
                                      "P::M::fun.in.{((0, 1, 2), true)}", "P::M::ok.out"})
                  .conforms);
  EXPECT_TRUE(replayTrace(*b.system, {"P::M::rel.in.{}", "P::M::bad.out"}).conforms);
  EXPECT_FALSE(replayTrace(*b.system, {"P::M::rel.in.{((1, 1), 0), ((1, 1), 2)}", "P::M::bad.out"}).conforms);
  // Not a function: 0 has two images.
  auto notFunction = replayTrace(*b.system, {"P::M::rel.in.{((1, 1), 2), ((1, 1), 0)}", "P::M::ok.out",
                                             "P::M::fun.in.{((0, 1, 2), true), ((0, 1, 2), false)}"});
  EXPECT_FALSE(notFunction.conforms);
  // The checker needs every event of the alphabet: it refuses to build the system.
  EXPECT_FALSE(build(kRelationInput, "P::M", true).system);
}

TEST(Replay, AnInputNoOneSendsOfAHugeTypeCannotBeDecided) {
  // `x` is connected to nothing: the machine takes any value, a choice over 573,807 values
  // that the replay must follow and cannot enumerate.
  auto b = build(R"(package P
controller C {
  event ok
  stm R {
    event x : Seq(Seq(nat * nat * nat))
    event ok
    var v : Seq(Seq(nat * nat * nat))
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger x?v action ok }
  }
  connection R on ok to C on ok
}
)", "P::C", true, {}, true);
  ASSERT_TRUE(b.system) << b.errors;
  auto r = replayTrace(*b.system, {"P::C::ok.out"});
  EXPECT_FALSE(r.conforms);
  EXPECT_NE(r.error.find("cannot decide: the model chooses a value of"), std::string::npos) << r.error;
}

// Visible, hidden, unconnected, synchronised and buffered inputs, on transitions, in entry and
// during actions, with conditions on the value: the replay system has the checker's traces.
const char* kInputs = R"(package P
interface I { event a : nat event d : boolean event seen : nat }
robotic platform RP { uses I }
controller C1 {
  uses I
  event out1 : nat
  stm S {
    uses I
    event p : nat
    event q : nat
    event h : boolean
    var v : nat
    var w : boolean
    initial i
    state s { entry d?w during p!v }
    state u {}
    transition t0 { from i to s }
    transition t1 { from s to u trigger a?v condition v > 0 }
    transition t2 { from u to s trigger h?w condition w action q!v }
    transition t3 { from u to s trigger d?w condition not w }
  }
  stm R {
    event p : nat
    event q : nat
    event out1 : nat
    var x : nat
    initial i
    state s { during p?x }
    state t {}
    transition t0 { from i to s }
    transition t1 { from s to t trigger q?x condition x != 1 action out1!x }
    transition t2 { from t to s }
  }
  connection C1 on a to S on a
  connection C1 on d to S on d
  connection S on p to R on p
  connection S on q to R on q
  connection R on out1 to C1 on out1
}
controller C2 {
  event in2 : nat
  event seen : nat
  stm T {
    event in2 : nat
    event seen : nat
    var y : nat
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger in2?y condition y < 2 action seen!y }
  }
  connection C2 on in2 to T on in2
  connection T on seen to C2 on seen
}
module Mod {
  rref rp = RP
  cref c1 = C1
  cref c2 = C2
  connection rp on a to c1 on a ( _async )
  connection rp on d to c1 on d ( _async )
  connection c1 on out1 to c2 on in2 ( _async )
  connection c2 on seen to rp on seen ( _async )
}
)";

TEST(Replay, TheReplaySystemHasTheCheckersTraces) {
  for (bool timed : {false, true}) {
    auto checked = build(kInputs, "P::Mod", timed);
    auto replayed = build(kInputs, "P::Mod", timed, {}, true);
    ASSERT_TRUE(checked.system) << checked.errors;
    ASSERT_TRUE(replayed.system) << replayed.errors;
    const Set expected = traces(*checked.system, 5);
    EXPECT_GT(expected.size(), 50u);  // the model does something worth comparing
    EXPECT_EQ(traces(*replayed.system, 5), expected) << (timed ? "timed" : "untimed");
    EXPECT_FALSE(replayed.system->runtimeError());
  }
}

// A module connection to a controller none of whose machines uses the event: RoboTool's module
// synchronises the whole channel with the buffer (or the other controller), which never moves,
// so the other side's machines are blocked on it; an output into a buffer goes through.
std::string unusedPeer(const std::string& connection) {
  return R"(package P
interface Out { event done event got : nat }
robotic platform RP { uses Out }
controller Idle {
  event e : nat
  stm Nothing { initial i state s {} transition t0 { from i to s } }
}
controller Busy {
  event ein : nat
  event eout : nat
  uses Out
  stm B {
    event ein : nat
    event eout : nat
    uses Out
    var v : nat
    initial i
    state s {}
    state r {}
    transition t0 { from i to s }
    transition t1 { from s to r trigger ein?v action got!v }
    transition t2 { from s to r action eout!1 ; done }
  }
  connection Busy on ein to B on ein
  connection B on eout to Busy on eout
  connection B on done to Busy on done
  connection B on got to Busy on got
}
module Mod {
  rref rp = RP
  cref idle = Idle
  cref busy = Busy
  connection busy on done to rp on done ( _async )
  connection busy on got to rp on got ( _async )
  )" + connection + R"(
}
)";
}

TEST(Module, AConnectionToAControllerThatNeverUsesItBlocks) {
  const Set got{"P::Mod::got.out.0", "P::Mod::got.out.1", "P::Mod::got.out.2"};
  auto with = [](Set s, std::initializer_list<std::string> more) {
    s.insert(more);
    return s;
  };
  {  // asynchronous into Busy: nothing ever arrives (it was an input of any value)
    auto b = build(unusedPeer("connection idle on e to busy on ein ( _async )"), "P::Mod", false);
    ASSERT_TRUE(b.system) << b.errors;
    EXPECT_EQ(traces(*b.system, 1), (Set{"", "P::Mod::done.out"}));
  }
  {  // asynchronous out of Busy: the output goes into the buffer, which no one reads
    auto b = build(unusedPeer("connection busy on eout to idle on e ( _async )"), "P::Mod", false);
    ASSERT_TRUE(b.system) << b.errors;
    EXPECT_EQ(traces(*b.system, 1), with(got, {"", "P::Mod::done.out"}));
  }
  {  // synchronous: the idle controller never synchronises
    auto b = build(unusedPeer("connection busy on eout to idle on e"), "P::Mod", false);
    ASSERT_TRUE(b.system) << b.errors;
    EXPECT_EQ(traces(*b.system, 1), with(got, {""}));
  }
  {  // not connected in the module: Busy's own events, hidden, inputs taken with any value
    auto b = build(unusedPeer(""), "P::Mod", false);
    ASSERT_TRUE(b.system) << b.errors;
    EXPECT_EQ(traces(*b.system, 1), with(got, {"", "P::Mod::done.out"}));
  }
}

}  // namespace
}  // namespace rc::semantics::testing
