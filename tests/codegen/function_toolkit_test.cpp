// The function_toolkit's predicates, funcomp and squash in generated code
// (robochart/function_toolkit.h), each as the semantics computes it (semantics/toolkit.cpp). The
// expected values are derived by hand; the traces are replayed on the semantics, native and exact.
#include <gtest/gtest.h>

#include "codegen/generated_project.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

// r?x: the nine predicates of x : Col <-> Col. f?g (g : Col -> Col, given by its pairs):
// isTotal, isBijection, funcomp(g, g), funcomp(g, x), funcomp(x, g). qa?a adds the pair a to
// y : nat <-> Col, then squash(y). pa?b adds b to z : Col <-> Set(nat), then disjoint(z) and
// partitions(z, {1, 2, 3}); pz empties z. e: predicates of lambdas over Col, their graphs over
// its carrier; e2: a lambda over nat, which has no carrier in native mode.
// (Pairs come one by one: the semantics' replay reads no relation of an infinite type from a
// trace.)
const char* kModel = R"(package F
import function_toolkit::*
import set_toolkit::*
import relation_toolkit::*
import sequence_toolkit::*
enumeration Col { red green blue }
interface I { event r : Col <-> Col event f : Col -> Col event qa : nat * Col event pa : Col * Set(nat) event pz
	event e event e2 event ok : boolean event rs : Col <-> Col event w : Seq(Col) }
robotic platform P { uses I }
stm S {
	uses I
	var x : Col <-> Col, g : Col -> Col, y : nat <-> Col, z : Col <-> Set(nat), a : nat * Col, b : Col * Set(nat)
	initial i0
	state A { }
	transition t0 { from i0 to A }
	transition t1 { from A to A trigger r ? x action ok ! isTotal(x) ; ok ! isInjection(x) ;
		ok ! isTotalInjection(x) ; ok ! isSurjection(x) ; ok ! isTotalSurjection(x) ; ok ! isBijection(x) ;
		ok ! isFiniteFunction(x) ; ok ! isFiniteInjection(x) ; ok ! isFinite(x) }
	transition t2 { from A to A trigger f ? g action ok ! isTotal(g) ; ok ! isBijection(g) ;
		rs ! funcomp(g, g) ; rs ! funcomp(g, x) ; rs ! funcomp(x, g) }
	transition t3 { from A to A trigger qa ? a action y = union(y, {a}) ; w ! squash(y) }
	transition t4 { from A to A trigger pa ? b action z = union(z, {b}) ; ok ! disjoint(z) ;
		ok ! partitions(z, {1, 2, 3}) }
	transition t6 { from A to A trigger pz action z = {} }
	transition t5 { from A to A trigger e action ok ! isTotal(lambda c : Col @ c) ;
		ok ! isBijection(lambda c : Col | c != Col::red @ c) ; ok ! isInjection(lambda c : Col @ Col::red) ;
		rs ! funcomp(lambda c : Col @ Col::blue, g) }
	transition t7 { from A to A trigger e2 action ok ! isInjection(lambda n : nat @ n) }
}
controller C { uses I sref t = S connection C on r to t on r connection C on f to t on f connection C on qa to t on qa
	connection C on pa to t on pa connection C on pz to t on pz connection C on e to t on e connection C on e2 to t on e2 connection t on ok to C on ok
	connection t on rs to C on rs connection t on w to C on w }
module M { rref p = P cref c = C connection p on r to c on r ( _async ) connection p on f to c on f ( _async )
	connection p on qa to c on qa ( _async ) connection p on pa to c on pa ( _async )
	connection p on pz to c on pz ( _async ) connection p on e to c on e ( _async ) connection p on e2 to c on e2 ( _async )
	connection c on ok to p on ok ( _async ) connection c on rs to p on rs ( _async ) connection c on w to p on w ( _async ) }
)";

std::vector<std::string> outputs(const std::vector<std::string>& trace) {
  std::vector<std::string> out;
  for (const auto& e : trace)
    if (e.find(".out.") != std::string::npos) out.push_back(e.substr(e.rfind("::") + 2));
  return out;
}

// The nine predicates of r?x, in the order of t1, from nine letters (T true, F false).
std::vector<std::string> predicates(const std::string& letters) {
  std::vector<std::string> out;
  for (char c : letters) out.push_back(c == 'T' ? "ok.out.true" : "ok.out.false");
  return out;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& more) { to.insert(to.end(), more.begin(), more.end()); }

// One input a cycle: relations x, then the function g (after the last x), squash, partitions.
const char* kRelationsScript =
    "r.{(red, green), (green, blue), (blue, red)}\n"  // a bijection
    "r.{(red, green), (red, blue)}\n"                 // not a function
    "r.{(red, green), (green, green)}\n"              // a function, partial, not injective
    "r.{(red, green), (green, blue), (blue, blue)}\n"  // total, not injective, not onto
    "r.{(red, red), (green, blue)}\n";                 // injective, partial

std::vector<std::string> relationsExpected() {
  std::vector<std::string> out;
  append(out, predicates("TTTTTTTTT"));
  append(out, predicates("FFFFFFFFT"));
  append(out, predicates("FFFFFFTFT"));
  append(out, predicates("TFFFFFTFT"));
  append(out, predicates("FTFFFFTTT"));
  return out;
}

// Then g = {(red, blue), (blue, red)}: partial, so neither total nor a bijection;
// funcomp(g, g) = relcomp(g, g) = {(red, red), (blue, blue)}; with x = {(red, red), (green, blue)}:
// funcomp(g, x) = relcomp(x, g) = {(red, blue), (green, red)}, funcomp(x, g) = relcomp(g, x) =
// {(blue, red)}.
std::vector<std::string> functionExpected() {
  return {"ok.out.false", "ok.out.false", "rs.out.{(F_Col_red, F_Col_red), (F_Col_blue, F_Col_blue)}",
          "rs.out.{(F_Col_red, F_Col_blue), (F_Col_green, F_Col_red)}", "rs.out.{(F_Col_blue, F_Col_red)}"};
}

// squash orders the images by their arguments (two images of 3: red before blue, as the pairs
// are ordered). In exact mode a sequence holds at most 2 elements (seqMaxLength): only the first
// two are sent there (a longer one is no event of the finite channel, and the output waits).
const char* kSquashScript = "qa.(3, blue)\nqa.(1, red)\n";
const char* kLongerSquashScript = "qa.(2, red)\nqa.(0, green)\nqa.(3, red)\n";
// partitions: disjoint (a label's two sets are not compared with each other) and together
// {1, 2, 3}.
const char* kPartitionsScript =
    "pa.(red, {1})\npa.(green, {2, 3})\npa.(red, {1, 2})\n"
    "pz\npa.(red, {1})\npa.(red, {1, 2})\npa.(blue, {3})\n";

const std::vector<std::string> kSquashExpected = {"w.out.<F_Col_blue>", "w.out.<F_Col_red, F_Col_blue>"};
const std::vector<std::string> kLongerSquashExpected = {
    "w.out.<F_Col_red, F_Col_red, F_Col_blue>", "w.out.<F_Col_green, F_Col_red, F_Col_red, F_Col_blue>",
    "w.out.<F_Col_green, F_Col_red, F_Col_red, F_Col_red, F_Col_blue>"};
// disjoint, partitions after each pa.
std::vector<std::string> partitionsExpected() { return predicates("TFTTFFTFTFTT"); }

const std::string& folder() {
  static const std::string f = modelFolder("function-toolkit", kModel);
  return f;
}

TEST(GeneratedFunctionToolkit, NativeValuesAsTheSemanticsComputesThem) {
  const BuiltProject& p = builtModel(folder(), "M", {});
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("native", std::string(kRelationsScript) + "f.{(red, blue), (blue, red)}\n" + kSquashScript +
                               kLongerSquashScript + kPartitionsScript,
                 "--cycles 18");
  EXPECT_EQ(r.status, 0) << r.messages;
  std::vector<std::string> expected = relationsExpected();
  append(expected, functionExpected());
  append(expected, kSquashExpected);
  append(expected, kLongerSquashExpected);
  append(expected, partitionsExpected());
  EXPECT_EQ(outputs(r.trace), expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, {}, r.trace, semantics::DomainKind::Concrete), "");
}

TEST(GeneratedFunctionToolkit, ExactValuesAsTheCheckerComputesThem) {
  const BuiltProject& p = builtModel(folder(), "M", {}, true);
  ASSERT_TRUE(p.error.empty()) << p.error;
  // core_nat is {0..3} (the literal 3): every number above is in it.
  auto r = p.run("exact", std::string(kRelationsScript) + "f.{(red, blue), (blue, red)}\n" + kSquashScript +
                              kPartitionsScript,
                 "--cycles 15");
  EXPECT_EQ(r.status, 0) << r.messages;
  std::vector<std::string> expected = relationsExpected();
  append(expected, functionExpected());
  append(expected, kSquashExpected);
  append(expected, partitionsExpected());
  EXPECT_EQ(outputs(r.trace), expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, {}, r.trace), "");
}

// A lambda's graph is formed over the carrier of its argument type, as the semantics forms it:
// the identity on Col is total; without red it is no bijection; a constant is not injective;
// funcomp(blue, g) with g = {(red, blue), (blue, red)} is {(red, blue), (blue, blue)}. Over nat,
// native code has no carrier (nor has the concrete semantics): the run stops with a data fault
// before the output. In exact mode nat is {0..3}, where n @ n is injective.
TEST(GeneratedFunctionToolkit, LambdasHaveTheirGraphsOverFiniteTypes) {
  for (bool exact : {false, true}) {
    const BuiltProject& p = builtModel(folder(), "M", {}, exact);
    ASSERT_TRUE(p.error.empty()) << p.error;
    auto r = p.run("lambda", "f.{(red, blue), (blue, red)}\ne\ne2\n", "--cycles 3");
    // (x is still {}: both compositions with it are empty)
    std::vector<std::string> expected = {"ok.out.false", "ok.out.false",
                                         "rs.out.{(F_Col_red, F_Col_red), (F_Col_blue, F_Col_blue)}", "rs.out.{}",
                                         "rs.out.{}"};
    append(expected, {"ok.out.true", "ok.out.false", "ok.out.false", "rs.out.{(F_Col_red, F_Col_blue), (F_Col_blue, F_Col_blue)}"});
    if (exact) {
      EXPECT_EQ(r.status, 0) << r.messages;
      expected.push_back("ok.out.true");
    } else {
      EXPECT_EQ(r.status, 3) << r.messages;
      EXPECT_NE(r.messages.find("no finite graph"), std::string::npos) << r.messages;
    }
    EXPECT_EQ(outputs(r.trace), expected) << (exact ? "exact" : "native");
    const std::string replay = replayTrace(p.project->model, *p.module, {}, r.trace,
                                           exact ? semantics::DomainKind::Finite : semantics::DomainKind::Concrete);
    // Native: the semantics stops where the program did (no graph over nat).
    if (exact) {
      EXPECT_EQ(replay, "");
    } else {
      EXPECT_NE(replay.find("conforms; after the trace: "), std::string::npos) << replay;
      EXPECT_NE(replay.find("the type nat is infinite"), std::string::npos) << replay;
    }
  }
}

}  // namespace
}  // namespace rc::testing
