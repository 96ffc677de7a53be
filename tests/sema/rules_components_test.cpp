// Section D rules: interfaces, platforms, controllers, machines, operations. Line 1 is the
// first line of each model.
#include "sema/rules_expect.h"

namespace rc::test {
namespace {

// A trivial machine body, so that machine-level rules stay quiet.
#define BODY "initial i state A { } transition t { from i to A }"

TEST(RulesComponents, I1RequiredInterfaceWithEvents) {
  auto p = checkText(R"(interface IE { event e }
stm S {
  requires IE
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "I1", "S cannot require interface IE because it contains events", 3));
}

TEST(RulesComponents, I1ProvidedInterfaceWithEvents) {
  auto p = checkText(R"(interface IE { event e }
robotic platform RP {
  provides IE
})");
  EXPECT_TRUE(ruleError(*p, "I1", "RP cannot provide interface IE because it contains events", 3));
}

TEST(RulesComponents, I2EventsAndOperationsInOneInterface) {
  auto p = checkText(R"(interface IB {
  event e
  op()
})");
  EXPECT_TRUE(ruleError(*p, "I2", "either events or operations", 1));
}

TEST(RulesComponents, I2UsedInterfaceWithOperations) {
  auto p = checkText(R"(interface IO { op() }
stm S {
  uses IO
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "I2", "S cannot define interface IO because it contains operations", 3));
}

TEST(RulesComponents, RP1PlatformRequires) {
  auto p = checkText(R"(interface IV { var x : nat }
robotic platform RP {
  requires IV
})");
  EXPECT_TRUE(ruleError(*p, "RP1", "cannot require interfaces", 3));
}

TEST(RulesComponents, RP2PlatformUsesClocks) {
  auto p = checkText(R"(interface IC { clock C }
robotic platform RP {
  uses IC
})");
  EXPECT_TRUE(ruleError(*p, "RP2", "because it contains clocks", 3));
}

TEST(RulesComponents, RP3PlatformDeclaresAClock) {
  auto p = checkText(R"(robotic platform RP {
  clock C
})");
  // The grammar already refuses a clock in a platform (P12); RP3 is the backstop.
  EXPECT_TRUE(ruleError(*p, "RP3", "cannot declare clocks", 2) || hasCode(*p, "P12")) << allDiags(*p);
}

TEST(RulesComponents, C1ControllerWithoutMachine) {
  auto p = checkText(R"(controller C {
  event e
})");
  EXPECT_TRUE(ruleError(*p, "C1", "C must have at least one state machine", 1));
}

TEST(RulesComponents, C2ControllerProvides) {
  auto p = checkText(R"(interface IV { var x : nat }
controller C {
  provides IV
  stm S { )" BODY R"( }
})");
  EXPECT_TRUE(ruleError(*p, "C2", "cannot provide interfaces", 3));
}

TEST(RulesComponents, C3MissingRequiredVariable) {
  auto p = checkText(R"(interface IV { var x : nat }
controller C {
  sref s = S
}
stm S {
  requires IV
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "C3", "C does not provide all variables required by S (missing variables: x)", 3));
}

TEST(RulesComponents, C3VariableFromTheControllersRequiredInterfaceIsFine) {
  auto p = checkText(R"(interface IV { var x : nat }
controller C {
  requires IV
  sref s = S
}
stm S {
  requires IV
  )" BODY R"(
})");
  EXPECT_TRUE(clean(*p, "C3"));
}

TEST(RulesComponents, C3WrongTypeIsMissing) {
  auto p = checkText(R"(interface IV { var x : nat }
controller C {
  var x : boolean
  sref s = S
}
stm S {
  requires IV
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "C3", "missing variables: x", 4));
}

TEST(RulesComponents, C4MissingRequiredOperation) {
  auto p = checkText(R"(interface IO { op() }
controller C {
  sref s = S
}
stm S {
  requires IO
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "C4", "C does not provide all operations required by S (missing operations: op)", 3));
}

TEST(RulesComponents, C4OperationRequiredByAnOperationDefinition) {
  auto p = checkText(R"(interface IO { op2() }
interface IO1 { op1() }
operation op1() {
  requires IO
  )" BODY R"(
}
controller C {
  requires IO1
  opref o = op1
  stm S { )" BODY R"( }
})");
  EXPECT_TRUE(ruleError(*p, "C4", "'op1' requires operation 'op2' but controller C does not define or require it", 9));
}

TEST(RulesComponents, C4OperationDefinedByOprefIsFine) {
  auto p = checkText(R"(interface IO { op() }
operation op() { )" BODY R"( }
controller C {
  opref o = op
  sref s = S
}
stm S {
  requires IO
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(clean(*p));
}

TEST(RulesComponents, C8TwoReferencesToOneOperation) {
  auto p = checkText(R"(operation op() { )" BODY R"( }
controller C {
  opref o1 = op
  opref o2 = op
  stm S { )" BODY R"( }
})");
  EXPECT_TRUE(ruleError(*p, "C8", "already has a reference to operation op", 4));
}

TEST(RulesComponents, C9ControllerDeclaresAClock) {
  auto p = checkText(R"(controller C {
  clock K
  stm S { )" BODY R"( }
})");
  // The grammar already refuses a clock in a controller (P12); C9 is the backstop.
  EXPECT_TRUE(ruleError(*p, "C9", "cannot declare clocks", 2) || hasCode(*p, "P12")) << allDiags(*p);
}

TEST(RulesComponents, C10ControllerUsesClocks) {
  auto p = checkText(R"(interface IC { clock K }
controller C {
  uses IC
  stm S { )" BODY R"( }
})");
  EXPECT_TRUE(ruleError(*p, "C10", "cannot use interface IC because it contains clocks", 3));
}

TEST(RulesComponents, C11ControllerRequiresClocks) {
  auto p = checkText(R"(interface IC { clock K }
controller C {
  requires IC
  stm S { )" BODY R"( }
})");
  EXPECT_TRUE(ruleError(*p, "C11", "cannot require interface IC because it contains clocks", 3));
}

TEST(RulesComponents, STM1MachineProvides) {
  auto p = checkText(R"(interface IV { var x : nat }
stm S {
  provides IV
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "STM1", "cannot provide interfaces", 3));
}

TEST(RulesComponents, STM6MachineDeclaresAnOperationSignature) {
  auto p = checkText(R"(stm S {
  op()
  )" BODY R"(
})");
  // The grammar already refuses a signature in a machine (P1); STM6 is the backstop.
  EXPECT_TRUE(ruleError(*p, "STM6", "cannot declare operation signature op", 2) || hasCode(*p, "P1"))
      << allDiags(*p);
}

TEST(RulesComponents, STM7MachineRequiresClocks) {
  auto p = checkText(R"(interface IC { clock K }
stm S {
  requires IC
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "STM7", "cannot require interface IC because it contains clocks", 3));
}

// An operation that requires a variable, an event and a clock, called by S in controller C.
const char* kCallee = R"(interface IV { var x : nat }
interface IC { clock K }
interface IO { op() }
operation op() {
  requires IV
  requires IC
  event e : nat
  initial i state A { entry e!x } transition t { from i to A }
}
controller C {
  requires IV
  opref o = op
  sref s = S
}
)";

TEST(RulesComponents, STM8CallerLacksARequiredVariable) {
  auto p = checkText(std::string(kCallee) + R"(stm S {
  requires IO
  uses IC
  event e : nat
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(ruleError(*p, "STM8", "'op' requires variable 'x' but 'S' does not provide it", 19));
}

TEST(RulesComponents, STM8VarVersusConst) {
  auto p = checkText(std::string(kCallee) + R"(stm S {
  requires IO
  uses IC
  event e : nat
  const x : nat
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(ruleError(*p, "STM8", "'op' requires var 'x' but 'S' declares it as const", 20));
}

TEST(RulesComponents, STM9CallerLacksAnEvent) {
  auto p = checkText(std::string(kCallee) + R"(stm S {
  requires IO
  requires IV
  uses IC
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(ruleError(*p, "STM9", "'op' uses event 'e' but 'S' does not use or define 'e'", 19));
}

TEST(RulesComponents, STM10CallerLacksAClock) {
  auto p = checkText(std::string(kCallee) + R"(stm S {
  requires IO
  requires IV
  event e : nat
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(ruleError(*p, "STM10", "'op' requires clock 'K' but 'S' does not have it", 19));
}

TEST(RulesComponents, STM8To10CallerWithEverythingIsFine) {
  auto p = checkText(std::string(kCallee) + R"(stm S {
  requires IO
  requires IV
  uses IC
  event e : nat
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(clean(*p));
}

TEST(RulesComponents, C3VariableRequiredByACalledOperation) {
  // As corpus robochart-fail/opequals: nothing in the controller provides op's variable.
  auto p = checkText(R"(interface IV { var x : nat }
interface IO { op() }
operation op() {
  requires IV
  )" BODY R"(
}
controller C {
  opref o = op
  sref s = S
}
stm S {
  requires IO
  requires IV
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(ruleError(*p, "C3", "does not provide all variables required by operation op", 8));
  EXPECT_TRUE(hasDiag(*p, "C3", "variable x is provided by nothing in controller C"));
}

TEST(RulesComponents, C3VariableOfACalledOperationDefinedByTheMachineIsFine) {
  // As corpus ops1: the machine `uses` the interface that the operation requires.
  auto p = checkText(R"(interface IV { var x : nat }
interface IO { op() }
operation op() {
  requires IV
  )" BODY R"(
}
controller C {
  opref o = op
  sref s = S
}
stm S {
  requires IO
  uses IV
  initial i state A { entry op() } transition t { from i to A }
})");
  EXPECT_TRUE(clean(*p));
}

TEST(RulesComponents, O1OperationProvides) {
  auto p = checkText(R"(interface IV { var x : nat }
operation op() {
  provides IV
  )" BODY R"(
})");
  EXPECT_TRUE(ruleError(*p, "O1", "cannot provide interfaces", 3));
}

TEST(RulesComponents, AssignToAParameter) {
  auto p = checkText(R"(operation op(n : nat) {
  initial i
  state A { entry n = 1 }
  transition t { from i to A }
})");
  EXPECT_TRUE(ruleError(*p, "Assign", "It is not possible to assign to a parameter", 3));
}

TEST(RulesComponents, AssignToALocalVariableIsFine) {
  auto p = checkText(R"(operation op(n : nat) {
  var m : nat
  initial i
  state A { entry m = n }
  transition t { from i to A }
})");
  EXPECT_TRUE(clean(*p));
}

}  // namespace
}  // namespace rc::test
