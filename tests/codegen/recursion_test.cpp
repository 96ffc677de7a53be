// Recursive operations in generated code: an operation that calls itself (Count), from a
// transition's action and from a during action. Each has a frame per level
// of nesting; the semantics allows operation calls 16 deep, and so does the runner: the call
// that would be the 17th nested one stops the run (exit status 3) where the semantics stops too.
// The expected values are derived by hand; the traces are replayed on the semantics.
#include <gtest/gtest.h>

#include "codegen/generated_project.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

// Count(n): down!n, then Count(n - 1) when n > 0, then up!n; called from a transition's action
// (go) and from a during action (dur).
const char* kModel = R"(package R
interface Ev { event go : nat event dur event back event down : int event up : int }
interface CountI { Count(n : int) }
robotic platform P { uses Ev }
operation Count(n : int) {
	uses Ev
	requires CountI
	initial i0
	state S { entry down ! n ; if n > 0 then Count(n - 1) end ; up ! n }
	final f0
	transition t0 { from i0 to S }
	transition t1 { from S to f0 }
}
stm S {
	uses Ev
	requires CountI
	var k : nat
	initial i0
	state A { }
	state B { during Count(1) }
	transition t0 { from i0 to A }
	transition t1 { from A to A trigger go ? k action Count(k) }
	transition t3 { from A to B trigger dur }
	transition t4 { from B to A trigger back }
}
controller C { uses Ev opref c = Count sref s = S
	connection C on go to s on go connection C on dur to s on dur
	connection C on back to s on back connection s on down to C on down connection s on up to C on up }
module M { rref p = P cref c = C connection p on go to c on go ( _async )
	connection p on dur to c on dur ( _async ) connection p on back to c on back ( _async )
	connection c on down to p on down ( _async ) connection c on up to p on up ( _async ) }
)";

// Even(n): down!n, then Odd(n - 1) when n > 0; Odd(n): up!n, then Even(n - 1) when n > 0.
const char* kMutual = R"(package Q
interface Ev { event alt : nat event down : int event up : int }
interface EvenI { Even(n : int) }
interface OddI { Odd(n : int) }
robotic platform P { uses Ev }
operation Even(n : int) {
	uses Ev
	requires OddI
	initial i0
	final f0
	transition t0 { from i0 to f0 action down ! n ; if n > 0 then Odd(n - 1) end }
}
operation Odd(n : int) {
	uses Ev
	requires EvenI
	initial i0
	final f0
	transition t0 { from i0 to f0 action up ! n ; if n > 0 then Even(n - 1) end }
}
stm S {
	uses Ev
	requires EvenI
	var k : nat
	initial i0
	state A { }
	transition t0 { from i0 to A }
	transition t2 { from A to A trigger alt ? k action Even(k) }
}
controller C { uses Ev opref e = Even opref o = Odd sref s = S
	connection C on alt to s on alt connection s on down to C on down connection s on up to C on up }
module M { rref p = P cref c = C connection p on alt to c on alt ( _async )
	connection c on down to p on down ( _async ) connection c on up to p on up ( _async ) }
)";

const std::vector<std::pair<std::string, std::string>> kSets = {{"core_nat", "{0..16}"}, {"core_int", "{0..16}"}};

std::vector<std::string> outputs(const std::vector<std::string>& trace) {
  std::vector<std::string> out;
  for (const auto& e : trace)
    if (e.find(".out.") != std::string::npos) out.push_back(e.substr(e.rfind("::") + 2));
  return out;
}

// Count(n) from the machine: down.n … down.0, then up.0 … up.n.
std::vector<std::string> counted(int n) {
  std::vector<std::string> out;
  for (int k = n; k >= 0; --k) out.push_back("down.out." + std::to_string(k));
  for (int k = 0; k <= n; ++k) out.push_back("up.out." + std::to_string(k));
  return out;
}

const std::string& folder() {
  static const std::string f = modelFolder("recursion", kModel);
  return f;
}

class Recursion : public ::testing::TestWithParam<bool> {};

semantics::DomainKind domainOf(bool exact) { return exact ? semantics::DomainKind::Finite : semantics::DomainKind::Concrete; }

TEST_P(Recursion, OperationsCallThemselvesAsDeepAsTheSemanticsAllows) {
  const BuiltProject& p = builtModel(folder(), "M", kSets, GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  // go.2; the during action's Count(1); go.15: sixteen frames of Count, the deepest the
  // semantics allows.
  auto r = p.run("nested", "go.2\ndur\nback\ngo.15\n", "--cycles 4");
  EXPECT_EQ(r.status, 0) << r.messages;
  std::vector<std::string> expected = counted(2);
  for (const std::string& e : counted(1)) expected.push_back(e);
  for (const std::string& e : counted(15)) expected.push_back(e);
  EXPECT_EQ(outputs(r.trace), expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, kSets, r.trace, domainOf(GetParam())), "");
}

TEST_P(Recursion, TheSeventeenthNestedCallStopsTheRun) {
  const BuiltProject& p = builtModel(folder(), "M", kSets, GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  // Count(16) … Count(1) are sixteen frames: Count(1) calling Count(0) is where both stop.
  auto r = p.run("deep", "go.16\n", "--cycles 1");
  EXPECT_EQ(r.status, 3) << r.messages;
  EXPECT_NE(r.messages.find("operation calls nest too deep"), std::string::npos) << r.messages;
  std::vector<std::string> expected;
  for (int k = 16; k >= 1; --k) expected.push_back("down.out." + std::to_string(k));
  EXPECT_EQ(outputs(r.trace), expected);
  const std::string replay = replayTrace(p.project->model, *p.module, kSets, r.trace, domainOf(GetParam()));
  EXPECT_TRUE(replay.empty() || replay.find("nest more than 16 deep") != std::string::npos) << replay;
}

// Operations that call each other: the semantics engine's structure runs Odd where Odd calls
// Even (its definitions' indices are reserved before their bodies are compiled, and Odd, compiled
// inside Even, takes Even's), so the generator refuses the call rather than run the wrong operation.
// Operations that call each other: alt.3 gives Even(3) down.3, Odd(2) up.2, Even(1) down.1,
// Odd(0) up.0 (the semantics once ran Odd for Odd's call of Even:
// tests/semantics/recursive_operations_test.cpp).
TEST(Recursion, OperationsThatCallEachOther) {
  const BuiltProject& p = builtModel(modelFolder("recursion-mutual", kMutual), "M", kSets);
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("mutual", "alt.3\n", "--cycles 1");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::vector<std::string> expected = {"down.out.3", "up.out.2", "down.out.1", "up.out.0"};
  EXPECT_EQ(outputs(r.trace), expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, kSets, r.trace, semantics::DomainKind::Concrete), "");
}

INSTANTIATE_TEST_SUITE_P(Modes, Recursion, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Exact" : "Native"; });

}  // namespace
}  // namespace rc::testing
