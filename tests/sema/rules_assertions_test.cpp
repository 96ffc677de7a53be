// Section I checks of assertion files that are not name resolution.
#include "sema/rules_expect.h"

namespace rc::test {
namespace {

const char* kMachine = R"(interface IK { const k : nat const m : nat }
stm S {
  requires IK
  initial i state A { } transition t { from i to A }
}
controller C { requires IK sref s = S }
)";

TEST(RulesAssertions, AssertConstTypeValueOfTheWrongType) {
  auto p = checkText({{"m.rct", kMachine},
                      {"a.assertions", "assertion a1 : S is deadlock-free\n"
                                       "  with constant k of S set to true, and constant m of S set to 1\n"}});
  EXPECT_TRUE(ruleError(*p, "AssertConstType", "constant k of S has type nat, but the value given has type boolean", 2));
}

TEST(RulesAssertions, AssertConstTypeRightTypeIsFine) {
  auto p = checkText({{"m.rct", kMachine},
                      {"a.assertions", "assertion a1 : S is deadlock-free\n"
                                       "  with constant k of S set to 2, and constant m of S set to 1\n"}});
  EXPECT_TRUE(clean(*p, "AssertConstType"));
  EXPECT_FALSE(hasCode(*p, "AssertConstUnset")) << allDiags(*p);
}

TEST(RulesAssertions, AssertConstUnsetWarnsAboutMissingConstants) {
  auto p = checkText({{"m.rct", kMachine},
                      {"a.assertions", "assertion a1 : C is deadlock-free\n"
                                       "  with constant k of C set to 2\n"}});
  EXPECT_TRUE(ruleWarning(*p, "AssertConstUnset",
                          "The element C requires constants that are not specified in the assertion (m)", 1));
}

}  // namespace
}  // namespace rc::test
