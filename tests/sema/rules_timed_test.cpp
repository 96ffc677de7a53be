// Section C rules: timed expressions and clocks. Each model's first line is line 1.
#include "sema/rules_expect.h"

namespace rc::test {
namespace {

TEST(RulesTimed, TE1SinceInAnAction) {
  auto p = checkText(R"(stm S {
  clock C
  var x : nat
  initial i
  state A { entry x = since(C) }
  transition t { from i to A }
})");
  EXPECT_TRUE(ruleError(*p, "TE1", "Timed expression not allowed in action", 5));
}

TEST(RulesTimed, TE4ParenthesesAroundSince) {
  auto p = checkText(R"(stm S {
  clock C
  initial i
  state A { }
  transition t { from i to A }
  transition u { from A to A condition (since(C)) > 1 }
})");
  EXPECT_TRUE(ruleError(*p, "TE4", "Unsupported use of timed expression", 6));
}

TEST(RulesTimed, TE4NotEqualIsUnsupported) {
  auto p = checkText(R"(stm S {
  clock C
  initial i
  state A { }
  transition t { from i to A }
  transition u { from A to A condition since(C) != 1 }
})");
  EXPECT_TRUE(ruleError(*p, "TE4", "Unsupported use of timed expression", 6));
}

TEST(RulesTimed, TE4ComparedWithABoolean) {
  auto p = checkText(R"(stm S {
  clock C
  initial i
  state A { }
  transition t { from i to A }
  transition u { from A to A condition since(C) == true }
})");
  EXPECT_TRUE(ruleError(*p, "TE4", "should be of type nat or real", 6));
}

TEST(RulesTimed, TE4DirectComparisonIsFineButWarnsUntimed) {
  auto p = checkText(R"(stm S {
  clock C
  initial i
  state A { }
  transition t { from i to A action #C }
  transition u { from A to A condition since(C) >= 2 /\ sinceEntry(A) < 3 }
})");
  EXPECT_TRUE(clean(*p, "TE4"));
  EXPECT_TRUE(ruleWarning(*p, "TimedCondition", "the whole condition is ignored", 6));
}

TEST(RulesTimed, TE2ClockFromARequiredInterface) {
  auto p = checkText(R"(interface IC { clock C }
stm S {
  requires IC
  initial i
  state A { }
  transition t { from i to A }
  transition u { from A to A condition since(C) > 1 }
})");
  EXPECT_TRUE(ruleError(*p, "TE2", "is not declared within state machine S", 7));
  EXPECT_TRUE(ruleError(*p, "STM7", "because it contains clocks", 3));
}

TEST(RulesTimed, TE2ClockFromAUsedInterfaceIsFine) {
  auto p = checkText(R"(interface IC { clock C }
stm S {
  uses IC
  initial i
  state A { }
  transition t { from i to A action #C }
  transition u { from A to A condition since(C) > 1 }
})");
  EXPECT_TRUE(clean(*p));
}

TEST(RulesTimed, TE3SinceEntryOfAFinal) {
  auto p = checkText(R"(stm S {
  initial i
  state A { }
  final F
  transition t { from i to A }
  transition u { from A to F condition sinceEntry(F) > 1 }
})");
  EXPECT_TRUE(ruleError(*p, "TE3", "cannot be a final state", 6));
}

TEST(RulesTimed, TE3SinceEntryOfAnotherMachinesState) {
  auto p = checkText(R"(stm O {
  initial i state X { } transition t { from i to X }
}
stm S {
  initial i
  state A { }
  transition t { from i to A }
  transition u { from A to A condition sinceEntry(O::X) > 1 }
})");
  EXPECT_TRUE(ruleError(*p, "TE3", "The state X in sinceEntry(O::X) is not declared within state machine S", 8));
}

TEST(RulesTimed, TE5SinceEntryOfANestedState) {
  auto p = checkText(R"(stm S {
  initial i
  state A {
    initial j
    state B { }
    transition t2 { from j to B }
  }
  transition t { from i to A }
  transition u { from A to A condition sinceEntry(A::B) > 1 }
})");
  EXPECT_TRUE(ruleError(*p, "TE5", "must belong to the same container", 9));
}

TEST(RulesTimed, TS1ResetOfAnUnknownClockIsRejected) {
  // Linking (L5) keeps resets to the machine's clocks; TS1 is the backstop.
  auto p = checkText(R"(stm S {
  initial i
  state A { }
  transition t { from i to A action #C }
})");
  EXPECT_TRUE(hasCode(*p, "L5") || hasCode(*p, "TS1")) << allDiags(*p);
}

TEST(RulesTimed, TimedConditionWarningNamesTheMachine) {
  auto p = checkText(R"(stm Timer {
  clock C
  initial i
  state A { }
  transition t { from i to A }
  transition u { from A to A condition since(C) > 1 }
})");
  EXPECT_TRUE(ruleWarning(*p, "TimedCondition", "A transition condition in Timer uses timed expressions", 6));
}

}  // namespace
}  // namespace rc::test
