// Vectors and matrices through the commands: `verify` against a csp block that spells vector
// values as CSP sequences (docs/semantics-notes.md, "Vectors and matrices"), and `conform` of
// traces whose events carry vectors, exactly (bounded) and concretely (doubles). Every verdict
// and value is derived by hand in the comments.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;

// V waits for pos?x (a vector of two reals), answers scaled!(2 * x) and then dot!(x · x).
const char* kModel = R"(package p
stm V {
  var x : vector(real, 2)
  event pos : vector(real, 2)
  event scaled : vector(real, 2)
  event dot : real
  initial i0
  state W { }
  transition t0 { from i0 to W }
  transition t1 { from W to W trigger pos ? x action scaled!(2 * x) ; dot!(x * x) }
}
)";

TEST(VectorCommands, VerifyAgainstCspSequences) {
  // core_real = {-4..4}. After pos.in.<1, -1>: 2·<1, -1> = <2, -2>, and 1·1 + (-1)·(-1) = 2.
  // So the trace of Spec is one of V's (A1 holds), and one with <2, 2> is not (A2 fails, its
  // counter-example ending at the wrong value).
  const char* asserts = R"(import p::*
untimed csp B csp-begin
Good = p::V::pos.in.<1, -1> -> p::V::scaled.out.<2, -2> -> p::V::dot.out.2 -> STOP
Bad = p::V::pos.in.<1, -1> -> p::V::scaled.out.<2, 2> -> STOP
assert p::V::O__(0) [T= Good
assert p::V::O__(0) [T= Bad
csp-end
)";
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", asserts}}, "rc-vectors");
  auto j = verifyJson(p.path() + " --set 'core_real={ -4..4}'");
  const auto* a1 = findAssertion(j, "B#1");
  const auto* a2 = findAssertion(j, "B#2");
  ASSERT_TRUE(a1 && a2) << j.dump(2);
  EXPECT_EQ((*a1)["verdict"], "holds") << a1->dump(2);
  ASSERT_EQ((*a2)["verdict"], "fails") << a2->dump(2);
  EXPECT_EQ((*a2)["counterexample"]["trace"],
            nlohmann::json::array({"p::V::pos.in.<1, -1>", "p::V::scaled.out.<2, 2>"}))
      << a2->dump(2);
}

CommandResult conformTrace(const std::string& trace, const std::string& extra) {
  TempProject p(Files{{"m.rct", kModel}, {"t.trace", trace}}, "rc-vectors");
  auto r = runRobochart("conform " + p.path() + "/m.rct --no-warnings --target p::V --trace " + p.path() +
                        "/t.trace " + extra);
  return r;
}

TEST(VectorCommands, ConformConcreteVectorsOfReals) {
  // Concretely: 2·<0.5, 1.5> = <1, 3>; 0.5·0.5 + 1.5·1.5 = 0.25 + 2.25 = 2.5.
  auto ok = conformTrace("p::V::pos.in.<0.5, 1.5>\np::V::scaled.out.<1, 3>\np::V::dot.out.2.5\ntock\n", "");
  EXPECT_EQ(ok.status, 0) << ok.output;
  auto wrong = conformTrace("p::V::pos.in.<0.5, 1.5>\np::V::scaled.out.<1, 1.5>\n", "");
  EXPECT_EQ(wrong.status, 1) << wrong.output;
  EXPECT_NE(wrong.output.find("p::V::scaled.out.<1"), std::string::npos) << wrong.output;
  // A vector of the wrong length is not a value of the event's type: not allowed.
  auto shape = conformTrace("p::V::pos.in.<0.5>\n", "");
  EXPECT_EQ(shape.status, 1) << shape.output;
}

TEST(VectorCommands, ConformExactVectorsSaturate) {
  // --types exact with core_real = {-2..2}: 2·<1, 2> = <2, 2> (2·2 = 4 leaves the type and stays
  // 2); 1·1 + 2·2: Mult(2, 2) stays 2, Plus(1, 2) = 3 leaves it and stays 1.
  auto ok = conformTrace("p::V::pos.in.<1, 2>\np::V::scaled.out.<2, 2>\np::V::dot.out.1\n",
                         "--types exact --set 'core_real={ -2..2}'");
  EXPECT_EQ(ok.status, 0) << ok.output;
  auto unbounded = conformTrace("p::V::pos.in.<1, 2>\np::V::scaled.out.<2, 4>\n", "--types exact --set 'core_real={ -2..2}'");
  EXPECT_EQ(unbounded.status, 1) << unbounded.output;
}

}  // namespace
