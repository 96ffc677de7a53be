// `assert` lines inside csp blocks (FDR syntax) as `robochart verify` runs them: refinement in
// the traces, failures and failures-divergences models (the LEFT side is the specification),
// the `:[…]` properties with their model suffixes, `not`, `:[has trace]`, model references, and
// the diagnostics of a bad assert. Every verdict and counter-example is derived by hand.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;

const nlohmann::json& entry(const nlohmann::json& report, const std::string& name) {
  static const nlohmann::json missing = nlohmann::json::object({{"verdict", "missing"}, {"message", ""}});
  if (report.contains("assertions"))
    for (const auto& a : report["assertions"])
      if (a["name"] == name) return a;
  ADD_FAILURE() << "no assertion " << name;
  return missing;
}

std::string message(const nlohmann::json& a) { return a["message"].get<std::string>(); }

// A machine for the model references: untimed, exactly a.in, terminate, ✓.
const char* kModel = R"(package p
stm S {
  event a
  initial i
  state s0 {}
  final f
  transition t0 { from i to s0 }
  transition t1 { from s0 to f trigger a }
}
)";

// Each line's entry is B#N, N its position (1-based) among the block's asserts.
const char* kAsserts = R"(import p::*
untimed csp B csp-begin
channel a, b, r__
P = a -> STOP
Q = a -> b -> STOP
Maybe = (a -> STOP) |~| STOP
X = a -> X
Div = X \ {a}
Once = a -> SKIP
assert P [T= Q
assert Q [T= P
assert a -> STOP [T= a -> b -> STOP
assert P [T= Maybe
assert P [F= Maybe
assert STOP [F= Div
assert STOP [FD= Div
assert not P [T= Q
assert not Q [T= P
assert P :[deadlock free]
assert Once ; RUN({r__}) :[deadlock-free]
assert not P :[deadlock free]
assert Div :[deadlock free [F]]
assert Div :[deadlock free [FD]]
assert Div :[divergence free]
assert Once :[divergence-free]
assert X :[livelock free]
assert (a -> STOP) [] (a -> b -> STOP) :[deterministic]
assert Q :[deterministic [FD]]
assert Q :[has trace]: <a, b>
assert Q :[has trace]: <b>
assert not Q :[has trace]: <b>
csp-end
)";

TEST(VerifyCspAssert, RefinementLeftSideIsTheSpecification) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAsserts}});
  auto j = verifyJson(p.path());
  // traces(P) = {<>, <a>} lack <a, b> of Q.
  const auto& b1 = entry(j, "B#1");
  ASSERT_EQ(b1["verdict"], "fails") << b1.dump(2);
  EXPECT_EQ(b1["semantics"], "untimed");
  EXPECT_EQ(b1["counterexample"]["trace"], nlohmann::json::array({"a", "b"})) << b1.dump(2);
  EXPECT_EQ(entry(j, "B#2")["verdict"], "holds") << entry(j, "B#2").dump(2);
  // The same with the processes written in the assert itself.
  const auto& b3 = entry(j, "B#3");
  ASSERT_EQ(b3["verdict"], "fails") << b3.dump(2);
  EXPECT_EQ(b3["counterexample"]["trace"], nlohmann::json::array({"a", "b"}));
}

TEST(VerifyCspAssert, ModelsAreSeparated) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAsserts}});
  auto j = verifyJson(p.path());
  // Maybe has P's traces but may refuse a at once: traces yes, failures no.
  EXPECT_EQ(entry(j, "B#4")["verdict"], "holds") << entry(j, "B#4").dump(2);
  const auto& b5 = entry(j, "B#5");
  ASSERT_EQ(b5["verdict"], "fails") << b5.dump(2);
  EXPECT_EQ(b5["counterexample"]["trace"], nlohmann::json::array()) << b5.dump(2);
  // Div never becomes stable (no failures) but diverges: failures yes, failures-divergences no.
  EXPECT_EQ(entry(j, "B#6")["verdict"], "holds") << entry(j, "B#6").dump(2);
  EXPECT_EQ(entry(j, "B#7")["verdict"], "fails") << entry(j, "B#7").dump(2);
}

TEST(VerifyCspAssert, NotInvertsTheVerdict) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAsserts}});
  auto j = verifyJson(p.path());
  const auto& b8 = entry(j, "B#8");
  EXPECT_EQ(b8["verdict"], "holds") << b8.dump(2);
  EXPECT_EQ(entry(j, "B#9")["verdict"], "fails") << entry(j, "B#9").dump(2);
  EXPECT_EQ(entry(j, "B#12")["verdict"], "holds") << entry(j, "B#12").dump(2);
  EXPECT_EQ(entry(j, "B#22")["verdict"], "holds") << entry(j, "B#22").dump(2);
}

TEST(VerifyCspAssert, Properties) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAsserts}});
  auto j = verifyJson(p.path());
  const auto& b10 = entry(j, "B#10");  // a -> STOP deadlocks after a
  ASSERT_EQ(b10["verdict"], "fails") << b10.dump(2);
  EXPECT_EQ(b10["counterexample"]["trace"], nlohmann::json::array({"a"}));
  EXPECT_EQ(entry(j, "B#11")["verdict"], "holds") << entry(j, "B#11").dump(2);  // ✓ goes on into RUN
  EXPECT_EQ(entry(j, "B#13")["verdict"], "holds") << entry(j, "B#13").dump(2);  // no stable state: [F] sees no deadlock
  EXPECT_EQ(entry(j, "B#14")["verdict"], "fails") << entry(j, "B#14").dump(2);  // [FD]: divergence
  EXPECT_EQ(entry(j, "B#15")["verdict"], "fails") << entry(j, "B#15").dump(2);
  EXPECT_EQ(entry(j, "B#16")["verdict"], "holds") << entry(j, "B#16").dump(2);
  EXPECT_EQ(entry(j, "B#17")["verdict"], "holds") << entry(j, "B#17").dump(2);  // X does a for ever, visibly
  EXPECT_EQ(entry(j, "B#18")["verdict"], "fails") << entry(j, "B#18").dump(2);  // after a: b accepted and refused
  EXPECT_EQ(entry(j, "B#19")["verdict"], "holds") << entry(j, "B#19").dump(2);
  EXPECT_EQ(entry(j, "B#20")["verdict"], "holds") << entry(j, "B#20").dump(2);
  const auto& b21 = entry(j, "B#21");
  ASSERT_EQ(b21["verdict"], "fails") << b21.dump(2);
  EXPECT_EQ(b21["counterexample"]["trace"], nlohmann::json::array({"b"})) << b21.dump(2);
}

TEST(VerifyCspAssert, ModelReference) {
  const char* asserts = R"(import p::*
untimed csp M csp-begin
Spec = p::S::a.in -> p::S::terminate -> SKIP
assert Spec [FD= p::S::O__(0)
assert p::S::O__(0) [T= p::S::a.in -> p::S::a.in -> STOP
assert Spec [T= p::S::O__(0) \ {| p::S::terminate |}
csp-end
)";
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", asserts}});
  auto j = verifyJson(p.path());
  EXPECT_EQ(entry(j, "M#1")["verdict"], "holds") << entry(j, "M#1").dump(2);
  EXPECT_EQ(entry(j, "M#1")["semantics"], "untimed");
  const auto& m2 = entry(j, "M#2");
  ASSERT_EQ(m2["verdict"], "fails") << m2.dump(2);
  EXPECT_EQ(m2["counterexample"]["trace"], nlohmann::json::array({"p::S::a.in", "p::S::a.in"})) << m2.dump(2);
  // Hiding terminate leaves <a.in, ✓>, a trace Spec does not have.
  EXPECT_EQ(entry(j, "M#3")["verdict"], "fails") << entry(j, "M#3").dump(2);
}

TEST(VerifyCspAssert, TimedBlockUsesTheTimedSemantics) {
  const char* asserts = R"(timed csp T csp-begin
channel a
Timed(OneStep) {
  TP = a -> STOP
}
UP = a -> STOP
assert TP :[deadlock free]
assert UP :[deadlock free]
assert TP [T= tock -> a -> tock -> STOP
Timed(OneStep) {
  assert a -> STOP :[deadlock free]
}
csp-end
)";
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", asserts}});
  auto j = verifyJson(p.path());
  // In a Timed section STOP lets time pass for ever: no deadlock; outside one it is FDR's STOP.
  const auto& t1 = entry(j, "T#1");
  EXPECT_EQ(t1["semantics"], "timed");
  ASSERT_EQ(t1["results"].size(), 1u) << t1.dump(2);
  EXPECT_EQ(t1["verdict"], "holds") << t1.dump(2);
  EXPECT_EQ(entry(j, "T#2")["verdict"], "fails") << entry(j, "T#2").dump(2);
  EXPECT_EQ(entry(j, "T#3")["verdict"], "holds") << entry(j, "T#3").dump(2);
  // An assert written inside a Timed section is timed CSP itself.
  EXPECT_EQ(entry(j, "T#4")["verdict"], "holds") << entry(j, "T#4").dump(2);
}

TEST(VerifyCspAssert, UnprefixedBlockChecksBothSemantics) {
  const char* asserts = R"(csp U csp-begin
channel h, k
assert not h -> k -> STOP :[has trace]: <h, k>
assert h -> STOP [] k -> STOP :[has trace [T]]: < k >
csp-end
)";
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", asserts}});
  auto j = verifyJson(p.path());
  const auto& u1 = entry(j, "U#1");
  EXPECT_EQ(u1["semantics"], "both");
  EXPECT_EQ(u1["results"].size(), 2u) << u1.dump(2);
  ASSERT_EQ(u1["verdict"], "fails") << u1.dump(2);
  EXPECT_NE(u1["counterexample"]["failure"].get<std::string>().find("can perform the trace <h, k>"), std::string::npos)
      << u1.dump(2);
  EXPECT_EQ(entry(j, "U#2")["verdict"], "holds") << entry(j, "U#2").dump(2);
}

TEST(VerifyCspAssert, BadAssertsAreErrorsOrUnsupported) {
  // Line numbers: the file's (the block starts on line 2).
  const char* asserts = R"(untimed csp E csp-begin
channel a
P = a -> STOP
assert Nope [T= P
assert P [T=
assert P [T= (a -> STOP
assert P [R= P
assert P :[wibble]
assert P :[deadlock free [X]]
assert P :[deterministic [F]]
csp-end
)";
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", asserts}});
  auto j = verifyJson(p.path());
  const auto& e1 = entry(j, "E#1");
  EXPECT_EQ(e1["verdict"], "error") << e1.dump(2);
  EXPECT_NE(message(e1).find("m.assertions:4:8"), std::string::npos) << e1.dump(2);
  EXPECT_NE(message(e1).find("Nope"), std::string::npos) << e1.dump(2);
  const auto& e2 = entry(j, "E#2");
  EXPECT_EQ(e2["verdict"], "error") << e2.dump(2);
  EXPECT_NE(message(e2).find("m.assertions:5:10"), std::string::npos) << e2.dump(2);
  const auto& e3 = entry(j, "E#3");
  EXPECT_EQ(e3["verdict"], "error") << e3.dump(2);
  EXPECT_NE(message(e3).find("m.assertions:6:"), std::string::npos) << e3.dump(2);
  const auto& e4 = entry(j, "E#4");
  EXPECT_EQ(e4["verdict"], "unsupported") << e4.dump(2);
  EXPECT_NE(message(e4).find("[R= P"), std::string::npos) << e4.dump(2);
  const auto& e5 = entry(j, "E#5");
  EXPECT_EQ(e5["verdict"], "unsupported") << e5.dump(2);
  EXPECT_NE(message(e5).find("wibble"), std::string::npos) << e5.dump(2);
  const auto& e6 = entry(j, "E#6");
  EXPECT_EQ(e6["verdict"], "error") << e6.dump(2);
  EXPECT_NE(message(e6).find("m.assertions:9:"), std::string::npos) << e6.dump(2);
  EXPECT_EQ(entry(j, "E#7")["verdict"], "unsupported") << entry(j, "E#7").dump(2);
}

TEST(VerifyCspAssert, TextReportPrintsTheCounterExample) {
  const char* asserts = R"(untimed csp B csp-begin
channel a, b
assert a -> STOP [T= a -> b -> STOP
csp-end
)";
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", asserts}});
  auto r = runRobochart("verify " + p.path());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("B#1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fails"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("trace: <a, b>"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// An event of a product type is `c.(1, 0)` in the model and in csp blocks alike: written with
// `!(x, y)`, `.(x, y)` or inside `{| … |}` (AlphaAlgorithm's `receive : ID * ID`).
TEST(VerifyCspAssert, TupleValuedEventsMeetTheModel) {
  const char* model = R"(package p
stm T {
  event r : int * int
  initial i
  state s0 {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s0 action r!(| 1, 0 |) }
}
)";
  const char* asserts = R"(import p::*
untimed csp B csp-begin
Bang = p::T::r.out!(1, 0) -> Bang
Dot = p::T::r.out.(1, 0) -> Dot
Other = p::T::r.out!(0, 1) -> Other
assert Bang [T= p::T::O__(0)
assert Dot [FD= p::T::O__(0)
assert Other [T= p::T::O__(0)
assert p::T::O__(0) [T= Bang
assert member(p::T::r.out.(1, 0), {| p::T::r |}) & STOP [T= p::T::O__(0) \ {| p::T::r |}
csp-end
)";
  TempProject p(Files{{"m.rct", model}, {"m.assertions", asserts}}, "rc-csp-assert");
  auto j = verifyJson(p.path());
  EXPECT_EQ(entry(j, "B#1")["verdict"], "holds") << entry(j, "B#1").dump(2);
  EXPECT_EQ(entry(j, "B#2")["verdict"], "holds") << entry(j, "B#2").dump(2);
  EXPECT_EQ(entry(j, "B#3")["verdict"], "fails") << entry(j, "B#3").dump(2);
  EXPECT_EQ(entry(j, "B#4")["verdict"], "holds") << entry(j, "B#4").dump(2);
  EXPECT_EQ(entry(j, "B#5")["verdict"], "holds") << entry(j, "B#5").dump(2);
}

}  // namespace

namespace {

// VS_O__, the visible-states variant: entering a state is `…::S::entered` once its entry action
// and its inner initial state's are done, innermost first; hiding those events gives O__ back.
TEST(VerifyCspAssert, VisibleStatesShowEachStateEntered) {
  const char* model = R"(package p
stm S {
  event a
  event b
  initial i
  state A {
    entry a
    initial j
    state B { }
    transition u { from j to B }
  }
  state C { }
  final F
  transition t0 { from i to A }
  transition t1 { from A to C trigger b }
  transition t2 { from C to F }
}
)";
  const char* asserts = R"(untimed csp V csp-begin
assert p::S::VS_O__(0) :[has trace]: <p::S::a.out, p::S::A::B::entered, p::S::A::entered, p::S::b.in, p::S::C::entered, p::S::F::entered, p::S::terminate>
assert p::S::VS_O__(0) :[has trace]: <p::S::a.out, p::S::A::entered>
assert p::S::VS_O__(0) \ {| p::S::A::entered, p::S::A::B::entered, p::S::C::entered, p::S::F::entered |} [FD= p::S::O__(0)
assert p::S::O__(0) [FD= p::S::VS_O__(0) \ {| p::S::A::entered, p::S::A::B::entered, p::S::C::entered, p::S::F::entered |}
assert p::S::VS_O__(0) :[has trace]: <p::S::a.out, p::S::Nope::entered>
csp-end
)";
  TempProject p(Files{{"m.rct", model}, {"m.assertions", asserts}}, "rc-csp-assert");
  auto j = verifyJson(p.path());
  EXPECT_EQ(entry(j, "V#1")["verdict"], "holds") << entry(j, "V#1").dump(2);
  EXPECT_EQ(entry(j, "V#2")["verdict"], "fails") << "B is entered before A";
  EXPECT_EQ(entry(j, "V#3")["verdict"], "holds") << entry(j, "V#3").dump(2);
  EXPECT_EQ(entry(j, "V#4")["verdict"], "holds") << entry(j, "V#4").dump(2);
  EXPECT_EQ(entry(j, "V#5")["verdict"], "error") << "no state Nope: " << entry(j, "V#5").dump(2);
}

// AS_O__ ("O version with visible assignments"): RoboTool generates it for modules only, with the
// module's O__ body (navigation csp-gen); for another element it is an error that says so.
TEST(VerifyCspAssert, AsOIsTheModulesO) {
  const char* model = R"(package p
interface I { event a }
robotic platform R { uses I }
stm S {
  uses I
  initial i
  state s0 {}
  transition t0 { from i to s0 }
  transition t1 { from s0 to s0 trigger a }
}
controller C { uses I sref s = S connection C on a to s on a }
module M { rref r = R cref c = C connection r on a to c on a ( _async ) }
)";
  const char* asserts = R"(import p::*
untimed csp A csp-begin
assert p::M::AS_O__(0) [FD= p::M::O__(0)
assert p::M::O__(0) [FD= p::M::AS_O__(0)
assert p::C::AS_O__(0) [T= p::C::O__(0)
csp-end
)";
  TempProject p(Files{{"m.rct", model}, {"m.assertions", asserts}});
  auto j = verifyJson(p.path());
  EXPECT_EQ(entry(j, "A#1")["verdict"], "holds") << entry(j, "A#1").dump(2);
  EXPECT_EQ(entry(j, "A#2")["verdict"], "holds") << entry(j, "A#2").dump(2);
  EXPECT_EQ(entry(j, "A#3")["verdict"], "error") << entry(j, "A#3").dump(2);
  EXPECT_NE(message(entry(j, "A#3")).find("AS_O__ for modules only"), std::string::npos) << entry(j, "A#3").dump(2);
}

}  // namespace
