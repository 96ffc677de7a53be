// `robochart verify` as a user runs it: usage errors, model errors, which assertions are run and
// how they are named, the JSON of decisions.md §6, and — once the semantics engine is built —
// verdicts and counter-examples on small machines.
//
// These need the semantics engine of src/semantics/ (they failed against its placeholder):
// LoopIsDeadlockFreeInBoth, EndsTerminatesAndDeadlocksUntimed, NegatedAssertionHoldsWithWitness,
// ReachabilityFindsTheFinalState, NotReachableFailsWithTheWitnessAsCounterExample,
// MaxStatesStopsWithError, TimedOnlyAssertionHasOneResult.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_test_support.h"

namespace fs = std::filesystem;

namespace {

using namespace rc::testing;

// Two small machines: Loop (one state, a triggered self-transition: deadlock-free, never
// terminates) and Ends (reaches a final state on e: terminates).
const char* kModel = kLoopEndsModel;

const char* kAssertions = R"(import p::*
assertion L1: p::Loop is deadlock-free.
untimed assertion L2: p::Loop does not terminate.
assertion E1: p::Ends terminates.
untimed assertion E2: p::Ends is deadlock-free.
untimed assertion E3: p::Ends is not deadlock-free.
assertion R1: p::Ends::F is reachable in p::Ends.
untimed assertion R2: p::Ends::F is not reachable in p::Ends.
timed assertion T1: p::Loop is timelock-free.
assertion T2: p::Loop is timelock-free.
untimed assertion T3: p::Loop is timelock-free.
assertion X1: p::Loop refines p::Ends.
csp spec csp-begin
spec = STOP
assert spec :[deadlock free]
assert spec [T= spec
csp-end
untimed assertion X2: spec is not deadlock-free.
)";

// --- usage and model errors (no engine needed) ---------------------------------------------

TEST(VerifyCommand, UsageErrorsExitTwo) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  EXPECT_EQ(runRobochart("verify").status, 2);
  EXPECT_EQ(runRobochart("verify /no/such/folder").status, 2);
  EXPECT_EQ(runRobochart("verify " + p.path() + " --format xml").status, 2);
  auto set = runRobochart("verify " + p.path() + " --set nonsense");
  EXPECT_EQ(set.status, 2) << set.output;
  EXPECT_NE(set.output.find("NAME=VALUE"), std::string::npos) << set.output;
  auto mem = runRobochart("verify " + p.path() + " --max-memory lots");
  EXPECT_EQ(mem.status, 2) << mem.output;
  EXPECT_NE(mem.output.find("--max-memory"), std::string::npos) << mem.output;
  auto only = runRobochart("verify " + p.path() + " --only NoSuchAssertion");
  EXPECT_EQ(only.status, 2) << only.output;
  EXPECT_NE(only.output.find("L1"), std::string::npos) << "the message lists the assertions:\n" << only.output;
}

TEST(VerifyCommand, ModelErrorsExitTwoWithDiagnostics) {
  TempProject p(Files{{"m.rct", "stm S {\n  initial i0\n  state A { }\n  transition t0 { from i0 to Nowhere }\n}\n"}});
  auto r = runRobochart("verify " + p.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((p.dir / "m.rct").string() + ":4:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Nowhere"), std::string::npos) << r.output;
  // With --format json, stdout is check's diagnostics object (decisions.md §2).
  auto j = runStdout("verify --format json " + p.path());
  EXPECT_EQ(j.status, 2);
  auto parsed = nlohmann::json::parse(j.output, nullptr, false);
  ASSERT_FALSE(parsed.is_discarded()) << j.output;
  EXPECT_TRUE(parsed.contains("diagnostics")) << j.output;
}

// Nothing verified is not a success (issue 18); with --allow-empty it holds vacuously.
TEST(VerifyCommand, NoAssertionsIsAnErrorUnlessAllowEmpty) {
  TempProject p(Files{{"m.rct", kModel}});
  int status = -1;
  auto j = verifyJson(p.path(), &status);
  EXPECT_EQ(status, 2);
  EXPECT_TRUE(j["assertions"].empty());
  EXPECT_TRUE(j.contains("error"));
  auto allowed = verifyJson("--allow-empty " + p.path(), &status);
  EXPECT_EQ(status, 0);
  EXPECT_TRUE(allowed["assertions"].empty());
  EXPECT_EQ(allowed["summary"]["holds"], 0);
  EXPECT_FALSE(allowed.contains("error"));
}

// --- which assertions, their names and the JSON shape (no engine needed) -------------------

TEST(VerifyCommand, JsonHasEveryFieldOfDecisions6) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  int status = -1;
  auto j = verifyJson(p.path(), &status);
  ASSERT_TRUE(j.contains("assertions") && j.contains("summary")) << j.dump(2);
  for (const char* key : {"holds", "fails", "unsupported", "error", "seconds"})
    EXPECT_TRUE(j["summary"].contains(key)) << key;
  std::vector<std::string> names;
  for (const auto& a : j["assertions"]) {
    names.push_back(a["name"]);
    for (const char* key : {"name", "file", "line", "semantics", "verdict", "states", "transitions", "seconds",
                            "message", "results", "counterexample"})
      EXPECT_TRUE(a.contains(key)) << a["name"] << " lacks " << key;
    const std::string verdict = a["verdict"];
    EXPECT_TRUE(verdict == "holds" || verdict == "fails" || verdict == "unsupported" || verdict == "error") << verdict;
    for (const auto& r : a["results"])
      for (const char* key : {"semantics", "verdict", "states", "transitions", "seconds"})
        EXPECT_TRUE(r.contains(key)) << a["name"] << " result lacks " << key;
    if (verdict == "fails") {
      const auto& c = a["counterexample"];
      for (const char* key : {"semantics", "trace", "steps", "failure"}) EXPECT_TRUE(c.contains(key)) << key;
    }
  }
  // File and source order, csp-block asserts named BLOCK#N where they stand.
  const std::vector<std::string> expected{"L1", "L2", "E1", "E2", "E3", "R1", "R2", "T1", "T2", "T3",
                                          "X1", "spec#1", "spec#2", "X2"};
  EXPECT_EQ(names, expected);
  const int total = j["summary"]["holds"].get<int>() + j["summary"]["fails"].get<int>() +
                    j["summary"]["unsupported"].get<int>() + j["summary"]["error"].get<int>();
  EXPECT_EQ(total, static_cast<int>(expected.size()));
  EXPECT_EQ(status, 1) << "some assertions fail or are unsupported";
  EXPECT_EQ((*findAssertion(j, "L1"))["line"], 2);
  EXPECT_EQ((*findAssertion(j, "L1"))["file"], (p.dir / "m.assertions").string());
}

TEST(VerifyCommand, RefinementAndCspProcessesAreChecked) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path());
  // The assert lines of csp blocks run: `spec = STOP` deadlocks, and refines itself.
  const auto* spec1 = findAssertion(j, "spec#1");
  const auto* spec2 = findAssertion(j, "spec#2");
  ASSERT_NE(spec1, nullptr);
  ASSERT_NE(spec2, nullptr);
  EXPECT_EQ((*spec1)["verdict"], "fails") << spec1->dump(2);
  EXPECT_EQ((*spec2)["verdict"], "holds") << spec2->dump(2);
  // Loop never terminates, Ends does: Loop does not refine Ends (it keeps offering e).
  const auto* x1 = findAssertion(j, "X1");
  ASSERT_NE(x1, nullptr);
  EXPECT_EQ((*x1)["verdict"], "fails") << x1->dump(2);
  // A csp-block process as the subject of a unary assertion: STOP deadlocks.
  const auto* x2 = findAssertion(j, "X2");
  ASSERT_NE(x2, nullptr);
  EXPECT_EQ((*x2)["verdict"], "holds") << x2->dump(2);
}

TEST(VerifyCommand, SemanticsFollowTheTimingPrefix) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path());
  EXPECT_EQ((*findAssertion(j, "L1"))["semantics"], "both");
  EXPECT_EQ((*findAssertion(j, "L1"))["results"].size(), 2u);
  EXPECT_EQ((*findAssertion(j, "L1"))["results"][0]["semantics"], "untimed");
  EXPECT_EQ((*findAssertion(j, "L1"))["results"][1]["semantics"], "timed");
  EXPECT_EQ((*findAssertion(j, "L2"))["semantics"], "untimed");
  EXPECT_EQ((*findAssertion(j, "L2"))["results"].size(), 1u);
  EXPECT_EQ((*findAssertion(j, "T1"))["semantics"], "timed");
  // Timelock freedom is timed only: an unprefixed one runs timed and says so, an untimed one is
  // an error that explains why.
  const auto& t2 = *findAssertion(j, "T2");
  EXPECT_EQ(t2["semantics"], "timed");
  EXPECT_EQ(t2["results"].size(), 1u);
  EXPECT_NE(t2["message"].get<std::string>().find("timed semantics only"), std::string::npos) << t2["message"];
  const auto& t3 = *findAssertion(j, "T3");
  EXPECT_EQ(t3["verdict"], "error");
  EXPECT_NE(t3["message"].get<std::string>().find("timed"), std::string::npos) << t3["message"];
}

TEST(VerifyCommand, AssertionsOptionSelectsFiles) {
  TempProject p(Files{{"m.rct", kModel},
                      {"a.assertions", "import p::*\nassertion A1: p::Loop is deadlock-free.\n"},
                      {"b.assertions", "import p::*\nassertion B1: p::Ends terminates.\n"}});
  auto j = verifyJson((p.dir / "m.rct").string() + " --assertions " + (p.dir / "b.assertions").string());
  ASSERT_EQ(j["assertions"].size(), 1u) << j.dump(2);
  EXPECT_EQ(j["assertions"][0]["name"], "B1");
  auto all = verifyJson(p.path());
  EXPECT_EQ(all["assertions"].size(), 2u);
  auto only = verifyJson(p.path() + " --only B1");
  ASSERT_EQ(only["assertions"].size(), 1u);
  EXPECT_EQ(only["assertions"][0]["name"], "B1");
}

TEST(VerifyCommand, TextReportHasOneAlignedLinePerAssertionAndASummary) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto r = runStdout("verify " + p.path());
  EXPECT_EQ(r.status, 1) << r.output;
  // Names padded to the longest ("spec#1"), then the verdict, then (N states, S s).
  EXPECT_NE(r.output.find("X1      fails        ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("spec#2  holds        ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verify: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 unsupported"), std::string::npos) << r.output;
}

// --- verdicts (need the semantics engine) ---------------------------------------------------

TEST(VerifyCommand, LoopIsDeadlockFreeInBoth) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path());
  const auto& a = *findAssertion(j, "L1");
  EXPECT_EQ(a["verdict"], "holds") << a.dump(2);
  for (const auto& r : a["results"]) EXPECT_EQ(r["verdict"], "holds") << r.dump();
  EXPECT_GT(a["states"].get<int>(), 0);
  EXPECT_EQ((*findAssertion(j, "L2"))["verdict"], "holds");
  int status = -1;
  verifyJson(p.path() + " --only L1 L2", &status);
  EXPECT_EQ(status, 0) << "every selected assertion holds";
}

TEST(VerifyCommand, EndsTerminatesAndDeadlocksUntimed) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path());
  EXPECT_EQ((*findAssertion(j, "E1"))["verdict"], "holds") << findAssertion(j, "E1")->dump(2);
  // FDR's deadlock check counts termination as deadlock (decisions.md §5).
  const auto& e2 = *findAssertion(j, "E2");
  ASSERT_EQ(e2["verdict"], "fails") << e2.dump(2);
  const auto& c = e2["counterexample"];
  EXPECT_EQ(c["semantics"], "untimed");
  ASSERT_FALSE(c["trace"].empty());
  EXPECT_EQ(c["trace"][0], "p::Ends::e.in");
  EXPECT_EQ(c["trace"].back(), "✓");
  ASSERT_FALSE(c["steps"].empty());
  EXPECT_TRUE(c["steps"][0]["configuration"].contains("p::Ends")) << c["steps"][0].dump();
  EXPECT_FALSE(c["failure"].get<std::string>().empty());
  auto text = runStdout("verify " + p.path() + " --only E2");
  EXPECT_NE(text.output.find("p::Ends::e.in"), std::string::npos) << text.output;
}

TEST(VerifyCommand, NegatedAssertionHoldsWithWitness) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path() + " --only E3");
  EXPECT_EQ(j["assertions"][0]["verdict"], "holds") << j.dump(2);
  auto text = runStdout("verify " + p.path() + " --only E3");
  EXPECT_NE(text.output.find("witness"), std::string::npos) << text.output;
}

TEST(VerifyCommand, ReachabilityFindsTheFinalState) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path() + " --only R1");
  EXPECT_EQ(j["assertions"][0]["verdict"], "holds") << j.dump(2);
}

TEST(VerifyCommand, NotReachableFailsWithTheWitnessAsCounterExample) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path() + " --only R2");
  const auto& a = j["assertions"][0];
  ASSERT_EQ(a["verdict"], "fails") << a.dump(2);
  EXPECT_EQ(a["counterexample"]["trace"], nlohmann::json::array({"p::Ends::e.in"}));
}

TEST(VerifyCommand, TimedOnlyAssertionHasOneResult) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto j = verifyJson(p.path() + " --only T1 T2");
  EXPECT_EQ((*findAssertion(j, "T1"))["verdict"], "holds") << j.dump(2);
  EXPECT_EQ((*findAssertion(j, "T2"))["verdict"], "holds") << j.dump(2);
}

TEST(VerifyCommand, MaxStatesStopsWithError) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  int status = -1;
  // Without the reduction Loop has two states (before and after its initial transition).
  auto j = verifyJson(p.path() + " --only L1 --max-states 1 --no-reduction", &status);
  EXPECT_EQ(status, 1);
  const auto& a = j["assertions"][0];
  EXPECT_EQ(a["verdict"], "error") << a.dump(2);
  EXPECT_NE(a["message"].get<std::string>().find("--max-states"), std::string::npos) << a["message"];
}

// --- refinement against csp blocks, derived by hand (no corpus needed) -------------------

const char* kRefModel = R"(package p
stm S {
  event a
  event c
  initial i
  state s0 {}
  final f
  transition t0 { from i to s0 }
  transition t1 { from s0 to f trigger a action c }
}
)";

// Untimed: exactly a, c, terminate, ✓. Timed: the same, with time passing at every wait
// (the trigger, the output and `terminate` are not urgent) and ✓ at once (timed_priority).
const char* kRefAssertions = R"(import p::*
untimed csp Spec csp-begin
Spec = p::S::a.in -> p::S::c.out -> p::S::terminate -> SKIP
csp-end
timed csp TSpec csp-begin
Timed(OneStep) {
  TSpec = timed_priority(p::S::a.in -> p::S::c.out -> p::S::terminate -> SKIP)
}
csp-end
untimed csp Loose csp-begin
Loose = p::S::a.in -> (p::S::c.out -> p::S::terminate -> SKIP |~| STOP)
csp-end
untimed csp Wrong csp-begin
Wrong = p::S::a.in -> p::S::terminate -> SKIP
csp-end
untimed assertion U1 : S equals Spec
timed assertion T1 : S equals TSpec in the tick-tock model
untimed assertion U2 : S refines Loose
untimed assertion U3 : Loose does not refine S
untimed assertion U4 : S refines Loose in the traces model
untimed assertion U5 : S does not refine Wrong in the traces model
untimed assertion U6 : Spec is not deadlock-free
)";

TEST(VerifyRefinement, VerdictsDerivedByHand) {
  TempProject p(Files{{"m.rct", kRefModel}, {"m.assertions", kRefAssertions}});
  auto j = verifyJson(p.path());
  for (const char* name : {"U1", "T1", "U2", "U3", "U4", "U5", "U6"}) {
    const auto* a = findAssertion(j, name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ((*a)["verdict"], "holds") << name << ": " << a->dump(2);
  }
}

TEST(VerifyRefinement, CounterExampleNamesTheClause) {
  // Wrong skips `c`: S does not refine it, and the counter-example is the shortest one.
  const char* bad = R"(import p::*
untimed csp Wrong csp-begin
Wrong = p::S::a.in -> p::S::terminate -> SKIP
csp-end
untimed assertion B : S refines Wrong in the traces model
)";
  TempProject p(Files{{"m.rct", kRefModel}, {"m.assertions", bad}});
  auto j = verifyJson(p.path());
  ASSERT_NE(findAssertion(j, "B"), nullptr);
  const auto& b = *findAssertion(j, "B");
  ASSERT_EQ(b["verdict"], "fails") << b.dump(2);
  const auto& ce = b["counterexample"];
  ASSERT_TRUE(ce.is_object()) << b.dump(2);
  EXPECT_EQ(ce["trace"], (nlohmann::json::array({"p::S::a.in", "p::S::c.out"})));
  EXPECT_NE(ce["failure"].get<std::string>().find("does not allow"), std::string::npos) << ce["failure"];
}

// --- the case study's R1 can fail ------------------------------------------------------------


TEST(VerifyCaseStudy, R1HoldsAndCatchesALateStop) {
  const std::string model = readSource("examples/exploration-robot/exploration-robot.rct");
  const std::string properties = readSource("examples/exploration-robot/properties.assertions");
  ASSERT_FALSE(model.empty());
  {
    TempProject p(Files{{"m.rct", model}, {"p.assertions", properties}});
    auto j = verifyJson(p.path() + " --only R1Stop");
    ASSERT_NE(findAssertion(j, "R1Stop"), nullptr);
    EXPECT_EQ((*findAssertion(j, "R1Stop"))["verdict"], "holds") << findAssertion(j, "R1Stop")->dump(2);
  }
  // A robot that waits one time unit before stopping breaks R1, right after `cmd`.
  std::string late = model;
  const std::string finish = "state Finish {\n\t\tentry Stop()";
  auto at = late.find(finish);
  ASSERT_NE(at, std::string::npos);
  late.replace(at, finish.size(), "state Finish {\n\t\tentry wait(1) ; Stop()");
  TempProject p(Files{{"m.rct", late}, {"p.assertions", properties}});
  auto j = verifyJson(p.path() + " --only R1Stop");
  const auto* r1 = findAssertion(j, "R1Stop");
  ASSERT_NE(r1, nullptr);
  ASSERT_EQ((*r1)["verdict"], "fails") << r1->dump(2);
  const auto& trace = (*r1)["counterexample"]["trace"];
  ASSERT_GE(trace.size(), 2u);
  EXPECT_EQ(trace[trace.size() - 1], "tock");
  EXPECT_EQ(trace[trace.size() - 2], "ExplorationRobot::Movement::cmd.in");
}

// A folder holding several Eclipse projects is verified project by project (verify.md): the two
// copies of package p below differ, so as one project `p::Loop` would be ambiguous.
TEST(VerifyCommand, FolderOfEclipseProjectsIsVerifiedProjectByProject) {
  TempProject ws(Files{});
  const std::string ends = "package p\ninterface I { event e }\nstm Loop { uses I initial i0 final F transition t0 { from i0 to F } }\n";
  for (const auto& [name, model] : std::vector<std::pair<std::string, std::string>>{{"A", kModel}, {"B", ends}}) {
    fs::create_directories(ws.dir / name);
    std::ofstream(ws.dir / name / ".project") << "<projectDescription/>";
    std::ofstream(ws.dir / name / "m.rct") << model;
    std::ofstream(ws.dir / name / "m.assertions") << "import p::*\nuntimed assertion L: p::Loop terminates.\n";
  }
  int status = 0;
  auto j = verifyJson(ws.path(), &status);
  ASSERT_TRUE(j.contains("projects")) << j.dump(2);
  ASSERT_EQ(j["projects"].size(), 2u) << j.dump(2);
  EXPECT_EQ(j["projects"][0]["project"], (ws.dir / "A").string());
  const auto* a = findAssertion(j["projects"][0], "L");
  const auto* b = findAssertion(j["projects"][1], "L");
  ASSERT_NE(a, nullptr) << j.dump(2);
  ASSERT_NE(b, nullptr) << j.dump(2);
  EXPECT_EQ((*a)["verdict"], "fails");  // Loop never terminates
  EXPECT_EQ((*b)["verdict"], "holds");
  EXPECT_EQ(status, 1);  // the worst of the projects

  auto text = runRobochart("verify " + ws.path());
  EXPECT_NE(text.output.find("project " + (ws.dir / "B").string() + ":"), std::string::npos) << text.output;
  // Commands that take one project load the one that has their target, or list the projects.
  auto explore = runRobochart("explore " + ws.path() + " --target p::Loop");
  EXPECT_EQ(explore.status, 2) << explore.output;
  EXPECT_NE(explore.output.find("the paths hold 2 projects (folders with a .project file); 2 of them have 'p::Loop'"),
            std::string::npos) << explore.output;
  auto unique = runRobochart("explore " + ws.path() + " --target Ends");
  EXPECT_EQ(unique.status, 0) << unique.output;
  EXPECT_NE(unique.output.find("'Ends' is in project " + (ws.dir / "A").string()), std::string::npos) << unique.output;
}

// Two machines counting modulo 3 on their own events: persistent sets decide deadlock freedom
// from one counter's 3 states; `--no-persistent-sets` explores all 9, with the same verdict.
TEST(VerifyCommand, NoPersistentSetsExploresEveryInterleaving) {
  const char* counters = R"(package q
controller C {
  event a
  event b
  stm A {
    event a
    var x : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger a action x = (x + 1) % 3 }
  }
  stm B {
    event b
    var y : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger b action y = (y + 1) % 3 }
  }
  connection C on a to A on a
  connection C on b to B on b
}
)";
  TempProject p(Files{{"c.rct", counters}, {"c.assertions", "import q::*\nuntimed assertion D : C is deadlock-free\n"}});
  auto reduced = verifyJson(p.path());
  auto full = verifyJson(p.path() + " --no-persistent-sets");
  EXPECT_EQ(reduced["assertions"][0]["verdict"], "holds") << reduced.dump(2);
  EXPECT_EQ(full["assertions"][0]["verdict"], "holds") << full.dump(2);
  EXPECT_EQ(reduced["assertions"][0]["states"], 3) << reduced.dump(2);
  EXPECT_EQ(full["assertions"][0]["states"], 9) << full.dump(2);
  // The reduced count says what it is.
  EXPECT_NE(reduced["assertions"][0]["message"].get<std::string>().find("states of persistent sets"), std::string::npos)
      << reduced.dump(2);
  EXPECT_EQ(full["assertions"][0]["message"], "") << full.dump(2);
}

// Reachability on persistent sets: two counters that run to 3 and stop, and a machine B whose
// state u is never entered. Reduced, the counters run one after the other (B's moves are
// observed, never the persistent set); the verdicts are the full search's, and a reachable
// state's witness is the full search's shortest one.
TEST(VerifyCommand, ReachabilityOnPersistentSets) {
  const char* model = R"(package q
controller C {
  event a
  event c
  event b
  stm A {
    event a
    var x : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger a condition x < 3 action x = x + 1 }
  }
  stm D {
    event c
    var y : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger c condition y < 3 action y = y + 1 }
  }
  stm B {
    event b
    initial i
    state s0 {}
    state s1 {}
    state u {}
    transition t0 { from i to s0 }
    transition t1 { from s0 to s1 trigger b }
    transition t2 { from s1 to s0 trigger b }
  }
  connection C on a to A on a
  connection C on c to D on c
  connection C on b to B on b
}
)";
  TempProject p(Files{{"c.rct", model},
                      {"c.assertions", "import q::*\nuntimed assertion U : C::B::u is not reachable in C\n"
                                       "untimed assertion S : C::B::s1 is reachable in C\n"}});
  auto reduced = verifyJson(p.path());
  auto full = verifyJson(p.path() + " --no-persistent-sets");
  ASSERT_EQ(reduced["assertions"].size(), 2u) << reduced.dump(2);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(reduced["assertions"][i]["verdict"], "holds") << reduced.dump(2);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(full["assertions"][i]["verdict"], "holds") << full.dump(2);
  EXPECT_LT(reduced["assertions"][0]["states"].get<int>(), full["assertions"][0]["states"].get<int>() / 2)
      << reduced.dump(2) << full.dump(2);
  EXPECT_NE(reduced["assertions"][0]["message"].get<std::string>().find("states of persistent sets"), std::string::npos)
      << reduced.dump(2);
  EXPECT_EQ(reduced["assertions"][1]["witness"], full["assertions"][1]["witness"]) << "the shortest witness";
}

}  // namespace
