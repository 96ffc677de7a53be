// Functions and function values in generated code: a generic function (type parameters ?X) as a
// C++ template, instantiated at two types, with lambda arguments (one reading a machine
// variable, which is copied when the lambda is formed); the toolkit's filter; a set
// comprehension tested for membership; a constant of function type. Both type modes. The
// generic function is implemented here (the platform folder is the user's: a file written there
// before generation is kept), so the values below are derived by hand from its definition; the
// semantics' mapSeq has no body (it returns <>), so these traces are not replayed.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "codegen/generated_project.h"

namespace rc::testing {
namespace {

const char* kFunctions = R"(package F
import sequence_toolkit::*
import set_toolkit::*
function mapSeq(f : ?X -> ?Y, s : Seq(?X)) : Seq(?Y) { }
interface Ev {
	event go : nat
	event outN : Seq(nat)
	event outB : Seq(boolean)
	event outF : Seq(nat)
	event outM : boolean
	event outK : nat
}
robotic platform P { uses Ev }
stm S {
	uses Ev
	const K : nat -> nat
	var base : nat
	initial i0
	state W { }
	transition t0 { from i0 to W }
	transition t1 { from W to W trigger go ? base
		action outN ! mapSeq(lambda x : nat @ x + base, < 1, 2 >) ;
			outB ! mapSeq(lambda x : nat @ x > 1, < 1, 2 >) ;
			outF ! filter(< 1, 3 >, { y : nat | y >= base }) ;
			outM ! (base in { y : nat | y % 2 == 0 }) ;
			outK ! K(base) }
}
controller C {
	uses Ev
	sref m = S
	connection C on go to m on go
	connection m on outN to C on outN
	connection m on outB to C on outB
	connection m on outF to C on outF
	connection m on outM to C on outM
	connection m on outK to C on outK
}
module M {
	rref p = P
	cref c = C
	connection p on go to c on go ( _async )
	connection c on outN to p on outN ( _async )
	connection c on outB to p on outB ( _async )
	connection c on outF to p on outF ( _async )
	connection c on outM to p on outM ( _async )
	connection c on outK to p on outK ( _async )
}
)";

const std::vector<std::pair<std::string, std::string>> kSets = {
    {"core_nat", "{0..4}"}, {"K", "{(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)}"}};

// The user's mapSeq (the generated declaration: Y, then X, then the capacity of ?X's table).
std::string mapSeqDefinition(bool exact) {
  const std::string n = exact ? "4" : "16";  // exact: twice the checker's bound 2; native: --seq-capacity
  return "#pragma once\n#include <cstddef>\n#include \"robochart/data.h\"\nnamespace fn {\n"
         "template <typename Y, typename X, std::size_t Cap1>\n"
         "robochart::Seq<Y, " + n + "> mapSeq(robochart::Fn<X, Y, Cap1> f, robochart::Seq<X, " + n + "> s) {\n"
         "  robochart::Seq<Y, " + n + "> out;\n  for (const X& x : s) out.push(f(x));\n  return out;\n}\n}  // namespace fn\n";
}

const BuiltProject& functionsModel(bool exact) {
  static const std::string folder = modelFolder("functions", kFunctions);
  const auto platform = testRoot() / (std::string("functions-model-M") + (exact ? "-exact" : "")) / "platform";
  std::filesystem::create_directories(platform);
  std::ofstream(platform / "generic_functions.h") << mapSeqDefinition(exact);
  return builtModel(folder, "M", kSets, exact);
}

bool has(const std::vector<std::string>& trace, const std::string& event) {
  return std::find(trace.begin(), trace.end(), event) != trace.end();
}

class Functions : public ::testing::TestWithParam<bool> {};

TEST_P(Functions, GenericFunctionLambdasFilterComprehensionAndFunctionConstant) {
  const BuiltProject& p = functionsModel(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("values", "go.2\ngo.1\n", "--cycles 2");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "F::M::";
  // base = 2: mapSeq at nat -> nat with a lambda reading `base` (<1 + 2, 2 + 2>), at nat -> boolean
  // (<1 > 1, 2 > 1>), filter(<1, 3>, {y | y >= 2}) = <3>, 2 is even, K(2) = 3.
  // base = 1: <2, 3>, the same booleans, filter keeps both, 1 is odd, K(1) = 2.
  for (const char* e : {"go.in.2", "outN.out.<3, 4>", "outB.out.<false, true>", "outF.out.<3>", "outM.out.true",
                        "outK.out.3", "go.in.1", "outN.out.<2, 3>", "outF.out.<1, 3>", "outM.out.false", "outK.out.2"})
    EXPECT_TRUE(has(r.trace, m + e)) << e << " in " << ::testing::PrintToString(r.trace);
}

TEST_P(Functions, TheGenericFunctionIsATemplateWithTheUsersDefinition) {
  const BuiltProject& p = functionsModel(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  const std::string header = readText(p.dir / "generated" / "functions.h");
  EXPECT_NE(header.find("template <typename Y, typename X, std::size_t Cap1 /* ?X */>"), std::string::npos) << header;
  EXPECT_NE(header.find("#include \"generic_functions.h\""), std::string::npos) << header;
  // The skeleton (a fresh copy) returns the default value, as the semantics does without a body.
  const std::string skeleton = readText(p.dir / "generated" / "skeleton" / "generic_functions.h.txt");
  EXPECT_NE(skeleton.find("robochart::defaultValue<"), std::string::npos) << skeleton;
  // The user's file is kept.
  EXPECT_EQ(readText(p.dir / "platform" / "generic_functions.h"), mapSeqDefinition(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Modes, Functions, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Exact" : "Native"; });

}  // namespace
}  // namespace rc::testing
