// A module written for these tests that uses what the generator supports beyond the examples:
// two controllers connected asynchronously, an operation with a parameter and its own clock,
// wait in an entry action, an interruptible during action with waits, exit actions, a
// junction, a composite state two levels deep, if/else, sinceEntry, outputs with values.
// Every trace of random scripts must be a trace of the module's semantics.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "codegen/generated_project.h"
#include "codegen/random_scripts.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

const char* kFeatures = R"(package F
enumeration Mode { idle busy }
interface Ev {
	event go : nat
	event done : nat
	event ping
	event status : Mode
}
interface Ops { Beep(n : nat) }
interface BlinkI { Blink(k : nat) }
interface Link {
	event req : nat
	event ack
}
robotic platform P {
	provides Ops
	uses Ev
}
operation Blink(k : nat) {
	requires Ops
	clock B
	initial i0
	state W { entry Beep(k) }
	final f0
	transition t0 { from i0 to W action #B }
	transition t1 { from W to f0 condition since(B) >= 1 }
}
stm Worker {
	uses Ev
	uses Link
	requires Ops
	requires BlinkI
	var n : nat = 1, m : Mode
	clock C
	initial i0
	state Idle {
		entry m = Mode::idle
		exit status ! m
	}
	state Busy {
		entry m = Mode::busy ; wait(1) ; Blink(n)
		during ping ; wait(2) ; ping
		exit req ! n
		initial i1
		state Outer {
			initial i2
			state Deep { entry if n > 2 then Beep(0) else Beep(1) end }
			transition d0 { from i2 to Deep }
		}
		transition b0 { from i1 to Outer }
	}
	junction j0
	transition t0 { from i0 to Idle }
	transition t1 { from Idle to j0 trigger go ? n }
	transition t2 { from j0 to Busy condition n > 0 action #C }
	transition t3 { from j0 to Idle condition n == 0 }
	transition t4 { from Busy to Idle condition sinceEntry(Busy) >= 4 action done ! (n + 1) }
	transition t5 { from Busy to Idle trigger ack condition since(C) >= 2 }
}
stm Echo {
	uses Link
	var v : nat
	initial i0
	state Wait { }
	state Reply { entry ack }
	transition t0 { from i0 to Wait }
	transition t1 { from Wait to Reply trigger req ? v }
	transition t2 { from Reply to Wait }
}
controller C1 {
	uses Ev
	uses Link
	requires Ops
	opref b = Blink
	sref w = Worker
	connection C1 on go to w on go
	connection w on done to C1 on done
	connection w on ping to C1 on ping
	connection w on status to C1 on status
	connection w on req to C1 on req
	connection C1 on ack to w on ack
}
controller C2 {
	uses Link
	sref e = Echo
	connection C2 on req to e on req
	connection e on ack to C2 on ack
}
module M {
	rref p = P
	cref c1 = C1
	cref c2 = C2
	connection p on go to c1 on go ( _async )
	connection c1 on done to p on done ( _async )
	connection c1 on ping to p on ping ( _async )
	connection c1 on status to p on status ( _async )
	connection c1 on req to c2 on req ( _async )
	connection c2 on ack to c1 on ack ( _async )
}
)";

// The values of `go` stay inside core_nat so that the finite semantics can replay them.
const std::vector<std::pair<std::string, std::string>> kSets = {{"core_nat", "{0..4}"}};

const BuiltProject& features(bool exact = false) {
  static const std::string folder = modelFolder("features", kFeatures);
  return builtModel(folder, "M", kSets, exact);
}

TEST(Features, OneRunStepByStep) {
  const BuiltProject& p = features();
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("steps", "go.2\n\n\n\n\n\n\n", "--cycles 8");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "F::M::";
  const std::vector<std::string> expected = {
      m + "go.in.2", m + "status.out.F_Mode_idle", "tock",  // 0: exit Idle, Busy's entry waits
      m + "BeepCall.2", "tock",                            // 1: Blink(2) beeps, waits for its clock
      m + "BeepCall.1", m + "ping.out", "tock",            // 2: Deep's entry (n = 2), during starts
      "tock",                                              // 3: wait(2)
      m + "ping.out", "tock",                              // 4: the during action ends
      "tock",                                              // 5
      m + "done.out.3", "tock",                            // 6: sinceEntry(Busy) = 4
      "tock"};
  EXPECT_EQ(r.trace, expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
}

TEST(Features, RandomScriptsGiveTracesOfTheModel) {
  const BuiltProject& p = features();
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(6);
  // Native arithmetic does not saturate: n + 1 must stay inside core_nat for the replay.
  const std::vector<std::string> tokens = {"go.0", "go.1", "go.2", "go.3"};
  for (int k = 0; k < 40; ++k) {
    const std::string script = randomScript(rng, tokens, 14);
    auto r = p.run("random", script);
    ASSERT_EQ(r.status, 0) << r.messages;
    ASSERT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "") << "script:\n" << script;
  }
}

// --types exact: the checker's bounded types, saturating arithmetic (n + 1 stays 4 in
// core_nat = {0..4}), so every trace is one of the finite semantics, also at the bounds.
TEST(Features, ExactTypesSaturateLikeTheChecker) {
  const BuiltProject& p = features(true);
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("exact", "go.4\n\n\n\n\n\n\n", "--cycles 8");
  EXPECT_EQ(r.status, 0) << r.messages;
  EXPECT_NE(std::find(r.trace.begin(), r.trace.end(), "F::M::done.out.4"), r.trace.end()) << ::testing::PrintToString(r.trace);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
  auto bad = p.run("exact-bad", "go.9\n", "--cycles 1");
  EXPECT_NE(bad.messages.find("'go.9' is outside the event's type"), std::string::npos) << bad.messages;
}

TEST(Features, ExactRandomScriptsGiveTracesOfTheFiniteModel) {
  const BuiltProject& p = features(true);
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(9);
  const std::vector<std::string> tokens = {"go.0", "go.1", "go.2", "go.3", "go.4"};
  for (int k = 0; k < 40; ++k) {
    const std::string script = randomScript(rng, tokens, 14);
    auto r = p.run("exact-random", script);
    ASSERT_EQ(r.status, 0) << r.messages;
    ASSERT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "") << "script:\n" << script;
  }
}

}  // namespace
}  // namespace rc::testing
