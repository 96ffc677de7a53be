// Structured data in generated code (issue 6): tuple-typed events and variables, records (field
// read and write, literals), sequences (toolkit calls, concatenation, element assignment, a
// sequence-typed input and output), sets, a function-typed variable holding a lambda, `let`,
// in both type modes. Traces must be traces of the semantics (values spelled as
// semantics::toEventString prints them), and a sequence beyond its capacity must stop the run
// with a report, not corrupt memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "codegen/generated_project.h"
#include "codegen/random_scripts.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

const char* kData = R"(package D
import sequence_toolkit::*
import set_toolkit::*
datatype Pt {
	x : nat
	ok : boolean
}
interface Ev {
	event pair : nat * nat
	event back : nat * nat
	event seqIn : Seq(nat)
	event seqOut : Seq(nat)
	event pt : Pt
	event count : nat
	event grow
}
robotic platform P { uses Ev }
stm S {
	uses Ev
	var p : nat * nat
	var s : Seq(nat)
	var seen : Set(nat)
	var r : Pt
	var f : nat -> nat
	initial i0
	state Wait { }
	transition t0 { from i0 to Wait action f = lambda z : nat @ z + 1 }
	transition t1 { from Wait to Wait trigger pair ? p condition p[1] == 1
		action seen = union(seen, { p[2] }) ; back ! (| p[2], f(p[1]) |) ; count ! size(seen) }
	transition t2 { from Wait to Wait trigger seqIn ? s condition size(s) > 0
		action r.x = head(s) ; r = Pt (| x = head(s), ok = not r.ok |) ; s = tail(s) ^ < r.x > ;
			s[1] = let y == 1 @ y + 1 ; seqOut ! s ; pt ! r }
	transition t3 { from Wait to Wait trigger grow action s = s ^ < 1 > ; seqOut ! s }
}
controller C {
	uses Ev
	sref m = S
	connection C on pair to m on pair
	connection C on seqIn to m on seqIn
	connection C on grow to m on grow
	connection m on back to C on back
	connection m on seqOut to C on seqOut
	connection m on pt to C on pt
	connection m on count to C on count
}
module M {
	rref p = P
	cref c = C
	connection p on pair to c on pair ( _async )
	connection p on seqIn to c on seqIn ( _async )
	connection p on grow to c on grow ( _async )
	connection c on back to p on back ( _async )
	connection c on seqOut to p on seqOut ( _async )
	connection c on pt to p on pt ( _async )
	connection c on count to p on count ( _async )
}
)";

const std::vector<std::pair<std::string, std::string>> kSets = {{"core_nat", "{0..4}"}};

const BuiltProject& dataModel(bool exact) {
  static const std::string folder = modelFolder("data", kData);
  return builtModel(folder, "M", kSets, exact);
}

bool has(const std::vector<std::string>& trace, const std::string& event) {
  return std::find(trace.begin(), trace.end(), event) != trace.end();
}

class Data : public ::testing::TestWithParam<bool> {};

TEST_P(Data, ValuesAreSpelledAsTheSemanticsPrintsThem) {
  const BuiltProject& p = dataModel(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("values", "pair.(1, 3)\npair.(1,0) seqIn.<4, 0>\n\n", "--cycles 3");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "D::M::";
  for (const char* e : {"pair.in.(1, 3)", "back.out.(3, 2)", "count.out.1", "pair.in.(1, 0)", "count.out.2",
                        "seqIn.in.<4, 0>", "seqOut.out.<2, 4>", "pt.out.(4, false)"})
    EXPECT_TRUE(has(r.trace, m + e)) << e << " in " << ::testing::PrintToString(r.trace);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
}

TEST_P(Data, RandomScriptsGiveTracesOfTheModel) {
  const BuiltProject& p = dataModel(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(GetParam() ? 12 : 11);
  const std::vector<std::string> tokens = {"pair.(1, 0)", "pair.(0, 2)", "pair.(1, 2)", "seqIn.<>",
                                           "seqIn.<3>",   "seqIn.<1, 0>", "seqIn.<2,2>"};
  for (int k = 0; k < 20; ++k) {
    const std::string script = randomScript(rng, tokens, 10);
    auto r = p.run("random", script);
    ASSERT_EQ(r.status, 0) << r.messages;
    ASSERT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "") << "script:\n" << script;
  }
}

// Exact: a sequence longer than the checker's bound (2) blocks the model, as in the semantics;
// native: a sequence beyond --seq-capacity (16) stops the run with a report.
TEST_P(Data, SequenceBeyondItsBoundStopsTheRun) {
  const BuiltProject& p = dataModel(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  const int grows = GetParam() ? 3 : 17;
  std::string script;
  for (int k = 0; k < grows; ++k) script += "grow\n";
  auto r = p.run("grow", script);
  EXPECT_EQ(r.status, 3) << r.messages;
  if (GetParam()) {
    EXPECT_NE(r.messages.find("blocked"), std::string::npos) << r.messages;
    EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
  } else {
    EXPECT_NE(r.messages.find("capacity"), std::string::npos) << r.messages;
    EXPECT_TRUE(has(r.trace, "D::M::seqOut.out.<1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1>"));
  }
}

TEST_P(Data, ScriptValuesOutsideTheTypeAreRefused) {
  const BuiltProject& p = dataModel(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("bad", "pair.(1)\nseqIn.<1,\n", "--cycles 2");
  EXPECT_NE(r.messages.find("'pair.(1)'"), std::string::npos) << r.messages;
  EXPECT_NE(r.messages.find("'seqIn.<1,'"), std::string::npos) << r.messages;
  if (GetParam()) {
    auto big = p.run("big", "seqIn.<1, 1, 1>\n", "--cycles 1");
    EXPECT_NE(big.messages.find("outside the event's type"), std::string::npos) << big.messages;
  }
}

// Sequences, sets, records and function values live in fixed arrays: no heap use while the
// module runs (operator new counted; programs/heap_probe_main.cpp).
TEST_P(Data, UsesNoHeapAfterStartUp) {
  const BuiltProject& p = dataModel(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(GetParam() ? 22 : 21);
  const std::vector<std::string> tokens = {"pair.(1, 0)", "pair.(0, 2)", "seqIn.<>", "seqIn.<3>", "seqIn.<1, 0>"};
  const std::string out = heapProbe(p, randomScript(rng, tokens, 200), 200);
  EXPECT_EQ(out.rfind("allocations: 0 in ", 0), 0u) << out;
}

INSTANTIATE_TEST_SUITE_P(Modes, Data, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Exact" : "Native"; });

}  // namespace
}  // namespace rc::testing
