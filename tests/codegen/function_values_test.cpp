// Function values as data (Harvester's `positions : Coord3D -> JointsPos * ...`, in a record and
// on an event): a function value built by `override` is written to the trace as its graph, as the
// semantics spells a set of pairs, read from a script in the same spelling, and compared by its
// pairs. A function value with a lambda underneath has no finite graph: writing it stops the run
// with a data fault instead of inventing a spelling. Both type modes; traces are replayed.
#include <gtest/gtest.h>

#include <algorithm>

#include "codegen/generated_project.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

const char* kFunctionValues = R"(package V
import relation_toolkit::*
datatype Table {
	n : nat
	f : nat -> nat
}
interface Ev {
	event put : nat * nat
	event tableOut : nat -> nat
	event tableIn : nat -> nat
	event same : boolean
	event rec : Table
	event leak
}
robotic platform P { uses Ev }
stm S {
	uses Ev
	var p : nat * nat
	var f : nat -> nat
	var g : nat -> nat
	var t : Table
	initial i0
	state W { }
	transition t0 { from i0 to W }
	transition t1 { from W to W trigger put ? p
		action f = (override(f, { (| p[1], p[2] |) }) as nat -> nat) ; tableOut ! f ; same ! (f == g) ; g = f ;
			t = Table (| n = p[1], f = f |) ; rec ! t }
	transition t2 { from W to W trigger tableIn ? g action same ! (f == g) }
	transition t3 { from W to W trigger leak action g = lambda x : nat @ x ; tableOut ! g }
}
controller C {
	uses Ev
	sref m = S
	connection C on put to m on put
	connection C on tableIn to m on tableIn
	connection C on leak to m on leak
	connection m on tableOut to C on tableOut
	connection m on same to C on same
	connection m on rec to C on rec
}
module M {
	rref p = P
	cref c = C
	connection p on put to c on put ( _async )
	connection p on tableIn to c on tableIn ( _async )
	connection p on leak to c on leak ( _async )
	connection c on tableOut to p on tableOut ( _async )
	connection c on same to p on same ( _async )
	connection c on rec to p on rec ( _async )
}
)";

const std::vector<std::pair<std::string, std::string>> kSets = {{"core_nat", "{0..2}"}};

const BuiltProject& functionValues(bool exact) {
  static const std::string folder = modelFolder("function-values", kFunctionValues);
  return builtModel(folder, "M", kSets, exact);
}

class FunctionValues : public ::testing::TestWithParam<bool> {};

TEST_P(FunctionValues, AreWrittenAndReadAsTheirGraphAndComparedByTheirPairs) {
  const BuiltProject& p = functionValues(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  // f grows {(1, 2)}, then {(0, 1), (1, 2)} (pairs in the semantics' order); g is f's previous
  // value, so `same` is false after each put; then a script gives g the graph f has: true.
  auto r = p.run("graph", "put.(1, 2)\nput.(0, 1)\ntableIn.{(1, 2), (0, 1)}\ntableIn.{(1, 2)}\n", "--cycles 5");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "V::M::";
  const std::vector<std::string> expected = {
      m + "put.in.(1, 2)", m + "tableOut.out.{(1, 2)}", m + "same.out.false", m + "rec.out.(1, {(1, 2)})", "tock",
      m + "put.in.(0, 1)", m + "tableOut.out.{(0, 1), (1, 2)}", m + "same.out.false",
      m + "rec.out.(0, {(0, 1), (1, 2)})", "tock",
      m + "tableIn.in.{(0, 1), (1, 2)}", m + "same.out.true", "tock",
      m + "tableIn.in.{(1, 2)}", m + "same.out.false", "tock", "tock"};
  EXPECT_EQ(r.trace, expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
}

TEST_P(FunctionValues, AScriptGraphWithTwoResultsForOneArgumentIsRefused) {
  const BuiltProject& p = functionValues(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("not-a-function", "tableIn.{(1, 2), (1, 0)}\n", "--cycles 1");
  EXPECT_NE(r.messages.find("'tableIn.{(1, 2), (1, 0)}'"), std::string::npos) << r.messages;
  EXPECT_EQ(std::count(r.trace.begin(), r.trace.end(), "V::M::same.out.true") +
                std::count(r.trace.begin(), r.trace.end(), "V::M::same.out.false"),
            0);
}

TEST_P(FunctionValues, ALambdaOnAnEventStopsTheRunWithADataFault) {
  const BuiltProject& p = functionValues(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("lambda", "leak\n", "--cycles 1");
  EXPECT_EQ(r.status, 3) << r.messages;
  EXPECT_NE(r.messages.find("lambda"), std::string::npos) << r.messages;
}

INSTANTIATE_TEST_SUITE_P(Modes, FunctionValues, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Exact" : "Native"; });

}  // namespace
}  // namespace rc::testing
