// Vectors and matrices in a machine's behaviour: outputs of vector expressions, inputs over a
// vector type's carrier, and element assignment. Event values are spelled as CSP spells
// sequences (`<2, 3>`, a matrix as its rows `<<1, 3>, <2, 4>>`): docs/semantics-notes.md,
// "Vectors and matrices". Every trace below is derived by hand from the model.
#include <gtest/gtest.h>

#include "semantics_util.h"

namespace rc::semantics::testing {
namespace {

using Set = std::set<std::string>;

const char* kModel = R"(package P
stm S {
  var v : vector(int, 2) = [| 1, 2 |]
  var m : matrix(int, 2, 2) = [| 1, 2 ; 0, 1 |]
  var b : vector(boolean, 2)
  event vout : vector(int, 2)
  event mout : matrix(int, 2, 2)
  event dout : int
  event bin : vector(boolean, 2)
  initial i
  state s0 {}
  state s1 {}
  final f
  transition t0 { from i to s0 action vout!(v + [| 1, 1 |]) ; v[1] = -1 ; m[1, 2] = 1 ; mout!(transpose(m)) }
  transition t1 { from s0 to s1 trigger bin?b condition b[1] action dout!(v * v) }
  transition t2 { from s1 to f action vout!(m * v) }
}
)";

TEST(VectorSystem, OutputsInputsAndElementAssignment) {
  // v = <1, 2>: vout.<2, 3>. Then v = <-1, 2>, m = [[1, 1], [0, 1]], its transpose
  // [[1, 0], [1, 1]]. bin offers the 4 vectors of booleans; the condition keeps those whose first
  // element is true (decisions.md 10). dout: (-1)·(-1) + 2·2 = 5. m · v = <1·(-1) + 1·2,
  // 0·(-1) + 1·2> = <1, 2>. core_int = {-5..5} holds every value (and keeps the channel of
  // 2×2 matrices at 11^4 values).
  auto b = build(kModel, "P::S", false, {{"core_int", "{ -5..5}"}});
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 5);
  const std::string prefix = "P::S::vout.out.<2, 3>, P::S::mout.out.<<1, 0>, <1, 1>>";
  EXPECT_TRUE(t.count(prefix));
  EXPECT_TRUE(t.count(prefix + ", P::S::bin.in.<true, false>"));
  EXPECT_TRUE(t.count(prefix + ", P::S::bin.in.<true, true>"));
  EXPECT_FALSE(t.count(prefix + ", P::S::bin.in.<false, true>")) << "the condition needs b[1]";
  EXPECT_TRUE(t.count(prefix + ", P::S::bin.in.<true, true>, P::S::dout.out.5, P::S::vout.out.<1, 2>"));
  std::size_t inputs = 0;
  for (const std::string& s : t)
    if (s.rfind(prefix + ", P::S::bin.in.", 0) == 0 && s.find("dout") == std::string::npos) ++inputs;
  EXPECT_EQ(inputs, 2u);
}

TEST(VectorSystem, TimedTheSameValuesWithTockBetweenInputs) {
  // Timed: the same values; an output waits for the environment (time may pass before it), and
  // so does the input, so <vout, mout, tock, bin.in.<true, true>, dout, vout> is a trace.
  auto b = build(kModel, "P::S", true, {{"core_int", "{ -5..5}"}});
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 6);
  EXPECT_TRUE(t.count("P::S::vout.out.<2, 3>, P::S::mout.out.<<1, 0>, <1, 1>>, tock, P::S::bin.in.<true, true>, "
                      "P::S::dout.out.5, P::S::vout.out.<1, 2>"));
  EXPECT_TRUE(t.count("tock, P::S::vout.out.<2, 3>")) << "an output waits for the environment";
}

TEST(VectorSystem, SaturatedElementsStayTheLeftOperand) {
  // core_int = {-2..2}: v + [|1, 1|] = <1+1, 2+1> = <2, 2> (3 leaves the type: stays 2).
  auto b = build(kModel, "P::S", false, {{"core_int", "{ -2..2}"}});
  ASSERT_TRUE(b.system) << b.errors;
  Set t = traces(*b.system, 1);
  EXPECT_TRUE(t.count("P::S::vout.out.<2, 2>"));
  EXPECT_FALSE(t.count("P::S::vout.out.<2, 3>"));
}

}  // namespace
}  // namespace rc::semantics::testing
