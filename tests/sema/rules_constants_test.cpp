// Constant rules: ConstCycle, a constant whose value depends on itself (found by the hostile
// suite: `const c : int = c + 1` passed check, and verify and generate read it as 0 + 1).
// Each model's first line is line 1.
#include "sema/rules_expect.h"

namespace rc::test {
namespace {

TEST(RulesConstants, ConstantDefinedByItself) {
  auto p = checkText(R"(stm S {
  const c : int = c + 1
  initial i
  state A { }
  transition t { from i to A }
}
)");
  EXPECT_TRUE(ruleError(*p, "ConstCycle", "constant c is defined in terms of itself (c -> c)", 2));
}

TEST(RulesConstants, CycleThroughOtherConstantsIsReportedOnce) {
  auto p = checkText(R"(interface K { const k : int = 3 }
stm S {
  uses K
  const a : int = b * k
  const b : int = d
  const d : int = a + 1
  initial i
  state A { }
  transition t { from i to A }
}
)");
  EXPECT_TRUE(ruleError(*p, "ConstCycle", "constant a is defined in terms of itself (a -> b -> d -> a)", 4));
  size_t n = 0;
  for (const auto& d : p->diags.all()) n += d.code == "ConstCycle";
  EXPECT_EQ(n, 1u);
}

TEST(RulesConstants, ConstantsBuiltFromOthersAreFine) {
  auto p = checkText(R"(stm S {
  const a : int = 2
  const b : int = a * a
  const c : int = a + b + a
  const u : int
  initial i
  state A { }
  transition t { from i to A }
}
)");
  for (const auto& d : p->diags.all()) EXPECT_NE(d.code, "ConstCycle") << d.message;
}

}  // namespace
}  // namespace rc::test
