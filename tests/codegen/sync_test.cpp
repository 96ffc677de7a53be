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
  static const std::string folder = [] {
    auto dir = testRoot() / "sync-model";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "sync.rct") << kSync;
    return dir.string();
  }();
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

}  // namespace
}  // namespace rc::testing
