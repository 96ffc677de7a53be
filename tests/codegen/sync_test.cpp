// Synchronous connections: between two machines of one controller (both directions, an output
// in a transition action meeting a triggered transition, an output in an entry action) and
// between two controllers of the module. Each communication is one hidden step of the
// semantics; the traces must be traces of the module.
#include <gtest/gtest.h>

#include <fstream>

#include "codegen/generated_project.h"
#include "codegen/random_scripts.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

const char* kSync = R"(package S
interface Ev {
	event start : nat
	event answer : nat
	event logged
}
interface Inner {
	event job : nat
	event fin : nat
}
interface Log { event note : nat }
robotic platform P { uses Ev }
stm Boss {
	uses Ev
	uses Inner
	uses Log
	var x : nat, r : nat
	initial i0
	state Ready { }
	state Wait { }
	transition t0 { from i0 to Ready }
	transition t1 { from Ready to Wait trigger start ? x action job ! x }
	transition t2 { from Wait to Ready trigger fin ? r action answer ! r ; note ! r }
}
stm Helper {
	uses Inner
	var y : nat
	initial i0
	state Idle { }
	state Work { entry wait(1) ; fin ! (y + 1) }
	transition t0 { from i0 to Idle }
	transition t1 { from Idle to Work trigger job ? y }
	transition t2 { from Work to Idle }
}
stm Logger {
	uses Log
	uses Ev
	var z : nat
	initial i0
	state Listen { }
	transition t0 { from i0 to Listen }
	transition t1 { from Listen to Listen trigger note ? z action if z > 2 then logged end }
}
controller C {
	uses Ev
	uses Log
	sref b = Boss
	sref h = Helper
	connection C on start to b on start
	connection b on answer to C on answer
	connection b on job to h on job
	connection h on fin to b on fin
	connection b on note to C on note
}
controller L {
	uses Log
	uses Ev
	sref g = Logger
	connection L on note to g on note
	connection g on logged to L on logged
}
module M {
	rref p = P
	cref c = C
	cref l = L
	connection p on start to c on start ( _async )
	connection c on answer to p on answer ( _async )
	connection c on note to l on note
	connection l on logged to p on logged ( _async )
}
)";

const std::vector<std::pair<std::string, std::string>> kSets = {{"core_nat", "{0..6}"}};

const BuiltProject& syncModule() {
  static const std::string folder = modelFolder("sync", kSync);
  return builtModel(folder, "M", kSets);
}

TEST(SyncConnections, JobsAreHandedOverAndAnswered) {
  const BuiltProject& p = syncModule();
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("steps", "start.1\n\n\nstart.2\nstart.3\n\n\n");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "S::M::";
  const std::vector<std::string> expected = {
      m + "start.in.1", "tock",                          // Boss hands job 1 to Helper, which waits
      m + "answer.out.2", "tock",                        // fin 2 back; note 2 to the logger (quiet)
      "tock",
      m + "start.in.2", "tock",
      m + "answer.out.3", m + "start.in.3", m + "logged.out", "tock",  // note 3 > 2 is logged
      m + "answer.out.4", m + "logged.out", "tock",
      "tock"};
  EXPECT_EQ(r.trace, expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
}

TEST(SyncConnections, RandomScriptsGiveTracesOfTheModel) {
  const BuiltProject& p = syncModule();
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(11);
  for (int k = 0; k < 30; ++k) {
    const std::string script = randomScript(rng, {"start.0", "start.1", "start.3", "start.5"}, 12);
    auto r = p.run("random", script);
    ASSERT_EQ(r.status, 0) << r.messages;
    ASSERT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "") << "script:\n" << script;
  }
}

// A synchronous exchange whose receiver answers at once: A's during action sends `ping ! 1`,
// B takes it and its entry offers `pong` back, which A's transition t1 takes (interrupting the
// rest of the during action, `seen ! 7`). B must not answer from inside the exchange, while A is
// still in the middle of its during action's move: A would take t1 there, and its during thread
// would then go on from a position that no longer exists.
const char* kAnswerAtOnce = R"(package R
interface Ev {
	event go
	event seen : nat
}
interface Inner {
	event ping : nat
	event pong : nat
}
robotic platform P { uses Ev }
stm A {
	uses Ev
	uses Inner
	var x : nat
	initial i0
	state Idle { }
	state S0 { during ping ! 1 ; seen ! 7 }
	state S1 { }
	transition t0 { from i0 to Idle }
	transition tg { from Idle to S0 trigger go }
	transition t1 { from S0 to S1 trigger pong ? x action seen ! x }
}
stm B {
	uses Inner
	var v : nat
	initial i0
	state W { }
	state R { entry pong ! (v + 1) }
	transition t0 { from i0 to W }
	transition t1 { from W to R trigger ping ? v }
	transition t2 { from R to W }
}
controller C {
	uses Ev
	sref a = A
	sref b = B
	connection C on go to a on go
	connection a on seen to C on seen
	connection a on ping to b on ping
	connection b on pong to a on pong
}
module M {
	rref p = P
	cref c = C
	connection p on go to c on go ( _async )
	connection c on seen to p on seen ( _async )
}
)";

TEST(SyncConnections, AReceiverAnswersOnlyAfterTheExchange) {
  static const std::string folder = modelFolder("answer-at-once", kAnswerAtOnce);
  for (const std::string variant : {"", "-DROBOCHART_INTERPRETED_RULES"}) {
    const BuiltProject& p = builtModel(folder, "M", {}, false, variant);
    ASSERT_TRUE(p.error.empty()) << p.error;
    auto r = p.run("steps", "\ngo\n\n");
    EXPECT_EQ(r.status, 0) << r.messages;
    const std::vector<std::string> expected = {"tock", "R::M::go.in", "R::M::seen.out.2", "tock", "tock"};
    EXPECT_EQ(r.trace, expected) << variant;
    EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "") << variant;
  }
}

// Synchronous and asynchronous exchanges between machines use no heap while the module runs.
TEST(SyncConnections, UsesNoHeapAfterStartUp) {
  const BuiltProject& p = syncModule();
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(13);
  const std::string out = heapProbe(p, randomScript(rng, {"start.0", "start.1", "start.3", "start.5"}, 200), 200);
  EXPECT_EQ(out.rfind("allocations: 0 in ", 0), 0u) << out;
}

}  // namespace
}  // namespace rc::testing
