// Section E rules: modules and connections, and the controller's C6. Line 1 is the first line
// of each model.
#include "sema/rules_expect.h"

namespace rc::test {
namespace {

#define BODY "initial i state A { } transition t { from i to A }"

TEST(RulesConnections, M1NoPlatform) {
  auto p = checkText(R"(module M {
  controller C { stm S { )" BODY R"( } }
})");
  EXPECT_TRUE(ruleError(*p, "M1", "must have exactly one robotic platform (it has 0)", 1));
}

TEST(RulesConnections, M1TwoPlatforms) {
  auto p = checkText(R"(module M {
  robotic platform P1 { }
  robotic platform P2 { }
  controller C { stm S { )" BODY R"( } }
})");
  EXPECT_TRUE(ruleError(*p, "M1", "must have exactly one robotic platform (it has 2)", 3));
}

TEST(RulesConnections, M1NoController) {
  auto p = checkText(R"(module M {
  robotic platform P { }
})");
  EXPECT_TRUE(ruleError(*p, "M1", "must have at least one controller", 1));
}

TEST(RulesConnections, M1MachineDirectlyInModule) {
  auto p = checkText(R"(module M {
  robotic platform P { }
  controller C { stm S { )" BODY R"( } }
  stm T { )" BODY R"( }
})");
  EXPECT_TRUE(ruleError(*p, "M1", "cannot contain a state machine directly", 4));
}

TEST(RulesConnections, M2PlatformLacksVariableAndOperation) {
  auto p = checkText(R"(interface IV { var x : nat }
interface IO { move(v : real) }
module M {
  robotic platform P { }
  cref c = C
}
controller C {
  requires IV
  requires IO
  stm S { )" BODY R"( }
})");
  EXPECT_TRUE(ruleError(*p, "M2", "M does not provide all variables required by C (missing variables: x)", 5));
  EXPECT_TRUE(ruleError(*p, "M2", "M does not provide all operations required by C (missing operations: move)", 5));
}

TEST(RulesConnections, M2PlatformProvidingEverythingIsFine) {
  auto p = checkText(R"(interface IV { var x : nat }
interface IO { move(v : real) }
module M {
  robotic platform P { var x : nat provides IO }
  cref c = C
}
controller C {
  requires IV
  requires IO
  stm S { )" BODY R"( }
})");
  EXPECT_TRUE(clean(*p));
}

// A platform P with event e, a controller C whose machine S takes e as input.
const char* kSystem = R"(interface IE { event e : nat }
stm S {
  uses IE
  var x : nat
  initial i state A { } transition t { from i to A }
  transition u { from A to A trigger e?x }
}
)";

TEST(RulesConnections, M3TwoConnectionsIntoOneEvent) {
  auto p = checkText(std::string(kSystem) + R"(module M {
  robotic platform P { uses IE }
  cref c = C
  connection P on e to c on e ( _async )
  connection P on e to c on e ( _async )
}
controller C {
  uses IE
  sref s = S
  connection C on e to s on e
})");
  EXPECT_TRUE(ruleError(*p, "M3", "e on c already has a connection", 12));
}

TEST(RulesConnections, M3OnePlatformEventToTwoControllersIsFine) {
  auto p = checkText(std::string(kSystem) + R"(module M {
  robotic platform P { uses IE }
  cref c1 = C
  cref c2 = C
  connection P on e to c1 on e ( _async )
  connection P on e to c2 on e ( _async )
}
controller C {
  uses IE
  sref s = S
  connection C on e to s on e
})");
  EXPECT_TRUE(clean(*p));
}

TEST(RulesConnections, Cn1EndpointOutsideTheModuleIsRejected) {
  // Linking (L4) keeps module endpoints to the module's nodes; Cn1 is the backstop.
  auto p = checkText(std::string(kSystem) + R"(module M {
  robotic platform P { uses IE }
  cref c = C
  connection P on e to s on e ( _async )
}
controller C {
  uses IE
  sref s = S
})");
  EXPECT_TRUE(hasCode(*p, "L4") || hasCode(*p, "Cn1")) << allDiags(*p);
}

TEST(RulesConnections, Cn2PlatformConnectionMustBeAsync) {
  auto p = checkText(std::string(kSystem) + R"(module M {
  robotic platform P { uses IE }
  cref c = C
  connection P on e to c on e
}
controller C {
  uses IE
  sref s = S
  connection C on e to s on e
})");
  EXPECT_TRUE(ruleError(*p, "Cn2", "must be asynchronous", 11));
}

TEST(RulesConnections, Cn3EndpointOutsideTheControllerIsRejected) {
  auto p = checkText(std::string(kSystem) + R"(controller C {
  uses IE
  sref s = S
  connection D on e to s on e
}
controller D { uses IE sref s2 = S })");
  EXPECT_TRUE(hasCode(*p, "L4") || hasCode(*p, "Cn3")) << allDiags(*p);
}

TEST(RulesConnections, Cn4BroadcastAndNonBroadcast) {
  auto p = checkText(R"(controller C {
  _broadcast event b
  stm S {
    event b
    initial i state A { } transition t { from i to A }
    transition u { from A to A trigger b }
  }
  connection C on b to S on b
})");
  EXPECT_TRUE(ruleError(*p, "Cn4", "links a broadcast and a non-broadcast event", 8));
}

TEST(RulesConnections, Cn4BroadcastBetweenTwoMachines) {
  auto p = checkText(R"(controller C {
  stm S1 { _broadcast event b initial i state A { } transition t { from i to A action b } }
  stm S2 { _broadcast event b initial i state A { } transition t { from i to A }
           transition u { from A to A trigger b } }
  connection S1 on b to S2 on b
})");
  EXPECT_TRUE(ruleError(*p, "Cn4", "should be a relay between different constructs", 5));
}

TEST(RulesConnections, CnTypeIncompatibleEvents) {
  auto p = checkText(R"(controller C {
  event e : boolean
  stm S {
    event e : nat
    var x : nat
    initial i state A { } transition t { from i to A }
    transition u { from A to A trigger e?x }
  }
  connection C on e to S on e
})");
  EXPECT_TRUE(ruleError(*p, "CnType", "have incompatible types", 9));
}

// A controller C with event e connected internally by `INNER`; a module connects to it by `OUTER`.
std::string cn567(const std::string& outer, const std::string& inner) {
  return R"(interface IE { event e : nat }
module M {
  robotic platform P { uses IE }
  cref c = C
  )" + outer + R"(
}
controller C {
  uses IE
  stm S {
    uses IE
    var x : nat
    initial i state A { } transition t { from i to A }
    transition u { from A to A trigger e?x action e!x }
  }
  )" + inner + R"(
})";
}

TEST(RulesConnections, Cn5BidirectionalOutsideNeedsBidirectionalInside) {
  auto p = checkText(cn567("connection P on e to c on e ( _async ) [ mult ]", "connection C on e to S on e"));
  EXPECT_TRUE(ruleError(*p, "Cn5", "must be bidirectional too", 5));
}

TEST(RulesConnections, Cn5BidirectionalBothWaysIsFine) {
  auto p = checkText(cn567("connection P on e to c on e ( _async ) [ mult ]", "connection C on e to S on e [ mult ]"));
  EXPECT_TRUE(clean(*p));
}

TEST(RulesConnections, Cn6IntoControllerMustStartAtController) {
  auto p = checkText(cn567("connection P on e to c on e ( _async )", "connection S on e to C on e"));
  EXPECT_TRUE(ruleError(*p, "Cn6", "must be unidirectional and start at C", 5));
}

TEST(RulesConnections, Cn7OutOfControllerMustEndAtController) {
  auto p = checkText(cn567("connection c on e to P on e ( _async )", "connection C on e to S on e"));
  EXPECT_TRUE(ruleError(*p, "Cn7", "must be unidirectional and end at C", 5));
}

TEST(RulesConnections, Cn8EndOfConnectionButOutputsViaOperation) {
  auto p = checkText(R"(interface Ops { Op() }
controller Ctrl {
  event ev : nat
  operation Op() {
    event ev : nat
    initial i0 final f0
    transition t0 { from i0 to f0 action ev!0 }
  }
  stm M {
    event ev : nat
    requires Ops
    initial i0 final f0
    transition t0 { from i0 to f0 action Op() }
  }
  connection Ctrl on ev to M on ev
})");
  EXPECT_TRUE(ruleError(*p, "Cn8",
                        "ev on M is used as the end of a unidirectional connection, but M outputs on ev "
                        "via the operation Op",
                        15));
}

TEST(RulesConnections, Cn8DirectOutput) {
  auto p = checkText(R"(controller Ctrl {
  event ev
  stm M {
    event ev
    initial i0 state A { }
    transition t0 { from i0 to A action ev }
  }
  connection Ctrl on ev to M on ev
})");
  EXPECT_TRUE(ruleError(*p, "Cn8", "ev on M is used as the end of a unidirectional connection, but M outputs on ev", 8));
  EXPECT_FALSE(hasDiag(*p, "Cn8", "via"));
}

TEST(RulesConnections, Cn8BidirectionalIsExempt) {
  auto p = checkText(R"(controller Ctrl {
  event ev
  stm M {
    event ev
    initial i0 state A { }
    transition t0 { from i0 to A action ev }
    transition t1 { from A to A trigger ev }
  }
  connection Ctrl on ev to M on ev [ mult ]
})");
  EXPECT_TRUE(clean(*p));
}

TEST(RulesConnections, Cn8MachineThatOnlyReceivesIsFine) {
  auto p = checkText(R"(controller Ctrl {
  event ev : nat
  stm M {
    event ev : nat
    var x : nat
    initial i0 state A { entry ev?x }
    transition t0 { from i0 to A }
    transition t1 { from A to A trigger ev?x }
  }
  connection Ctrl on ev to M on ev
})");
  EXPECT_TRUE(clean(*p));
}

TEST(RulesConnections, Cn9StartOfConnectionButReceivesInput) {
  auto p = checkText(R"(controller Ctrl {
  event ev : nat
  stm M {
    event ev : nat
    var x : nat
    initial i0 state A { }
    transition t0 { from i0 to A }
    transition t1 { from A to A trigger ev?x }
  }
  connection M on ev to Ctrl on ev
})");
  EXPECT_TRUE(ruleError(*p, "Cn9",
                        "ev on M is used as the start of a unidirectional connection, but M receives input on ev",
                        10));
}

TEST(RulesConnections, Cn10EventOfAnotherNodeIsRejected) {
  // Linking (L4) looks the event up in the endpoint; Cn10 is the backstop.
  auto p = checkText(R"(controller Ctrl {
  event ev
  stm M { )" BODY R"( }
  connection Ctrl on ev to M on ev
})");
  EXPECT_TRUE(hasCode(*p, "L4") || hasCode(*p, "Cn10")) << allDiags(*p);
}

TEST(RulesConnections, Cn11AsyncBetweenMachines) {
  auto p = checkText(R"(controller Ctrl {
  stm M1 { event ev initial i0 state A { } transition t0 { from i0 to A action ev } }
  stm M2 { event ev initial i0 state A { } transition t0 { from i0 to A }
           transition t1 { from A to A trigger ev } }
  connection M1 on ev to M2 on ev ( _async )
})");
  EXPECT_TRUE(ruleWarning(*p, "Cn11", "has no semantics", 5));
  EXPECT_EQ(errorCount(*p), 0u) << allDiags(*p);
}

TEST(RulesConnections, C6EndpointConnectedTwiceInController) {
  auto p = checkText(R"(controller Ctrl {
  event ev
  stm M { event ev initial i0 state A { } transition t0 { from i0 to A }
          transition t1 { from A to A trigger ev } }
  connection Ctrl on ev to M on ev
  connection Ctrl on ev to M on ev
})");
  EXPECT_TRUE(ruleError(*p, "C6", "ev on Ctrl already has a connection", 6));
}

}  // namespace
}  // namespace rc::test
