// Generated code of the example modules, built with -Wall -Wextra -Werror and run on scripts:
// the traces have the semantics' event names, one tock per cycle, the behaviour the model
// describes, and the semantics engine accepts every one of them.
#include <gtest/gtest.h>

#include <algorithm>

#include "codegen/generated_project.h"
#include "codegen/random_scripts.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

const std::vector<std::pair<std::string, std::string>> kOaSets = {{"PI", "4"}};
// Readings stay inside core_real so that the finite semantics can replay them.
const std::vector<std::pair<std::string, std::string>> kErSets = {
    {"turningPeriod", "2"}, {"outPeriod", "2"}, {"batteryLife", "3"}, {"stuckDist", "1"}, {"core_real", "{ -2..8}"}};

const BuiltProject& obstacleAvoidance() { return builtExample("obstacle-avoidance", "OAModule", kOaSets); }
const BuiltProject& explorationRobot() { return builtExample("exploration-robot", "VCModule", kErSets); }

std::size_t count(const std::vector<std::string>& trace, const std::string& event) {
  return static_cast<std::size_t>(std::count(trace.begin(), trace.end(), event));
}

TEST(ObstacleAvoidance, TurnsAwayFromObstaclesForAQuarterTurn) {
  const BuiltProject& p = obstacleAvoidance();
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("turns", "\nobstacle.left\n\n\nobstacle.right\n", "--cycles 6");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "ObstacleAvoidance::OAModule::";
  const std::vector<std::string> expected = {
      m + "MoveCall.1.0", "tock",                                              // cycle 0: Moving
      m + "obstacle.in.ObstacleAvoidance_Loc_left", m + "MoveCall.0.1", "tock",  // 1: Turning
      "tock",                                                                  // 2: since(T) = 1
      m + "MoveCall.1.0", "tock",                                              // 3: PI / 2 = 2 passed
      m + "obstacle.in.ObstacleAvoidance_Loc_right", m + "MoveCall.0.-1", "tock",
      "tock"};
  EXPECT_EQ(r.trace, expected);
}

TEST(ObstacleAvoidance, TracesAreTracesOfTheModel) {
  const BuiltProject& p = obstacleAvoidance();
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("replay", "obstacle.left\nobstacle.right\nobstacle.left obstacle.right\n\n\n\nobstacle.Loc::left\n",
                 "--cycles 10");
  EXPECT_EQ(r.status, 0) << r.messages;
  EXPECT_EQ(count(r.trace, "tock"), 10u);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
}

// The program's own options: a negative, non-numeric or zero count is refused with the option and
// the value named (strtoull alone would read "-5" as 2^64 - 5 milliseconds per cycle).
TEST(ObstacleAvoidance, BadProgramOptionsAreRefusedByName) {
  const BuiltProject& p = obstacleAvoidance();
  ASSERT_TRUE(p.error.empty()) << p.error;
  for (const char* bad : {"--cycle-ms -5", "--cycles abc", "--cycles 0", "--max-steps 0", "--cycles 99999999999999999999"}) {
    Shell r = shell(p.program.string() + " --fast " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    const std::string option(bad, std::string(bad).find(' '));
    EXPECT_NE(r.output.find(option + " '"), std::string::npos) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("give a whole number"), std::string::npos) << bad << ": " << r.output;
  }
  Shell missing = shell(p.program.string() + " --trace");
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("--trace needs a file name"), std::string::npos) << missing.output;
  Shell unknown = shell(p.program.string() + " --bogus");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("unknown option '--bogus'"), std::string::npos) << unknown.output;
  Shell zeroWait = shell(p.program.string() + " --cycle-ms 0 --cycles 2");
  EXPECT_EQ(zeroWait.status, 0) << zeroWait.output;
}

TEST(ObstacleAvoidance, ReplayRejectsATraceTheModelCannotDo) {
  // The checker used by the other tests must be able to fail.
  const BuiltProject& p = obstacleAvoidance();
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::vector<std::string> wrong = {"tock", "ObstacleAvoidance::OAModule::MoveCall.1.0"};
  EXPECT_NE(replayTrace(p.project->model, *p.module, p.sets, wrong), "");
}

TEST(ExplorationRobot, AvoidsObstaclesAndStopsOnCommand) {
  const BuiltProject& p = explorationRobot();
  ASSERT_TRUE(p.error.empty()) << p.error;
  // An obstacle on the right, with the odometer read at once (zero deadline): ChangeDirection
  // turns left. Later one on the left while exploring again: two readings, then a right turn.
  auto r = p.run("avoid", "\nobstacle.right odometer.1\n\n\nobstacle.left odometer.5 odometer.6\n\n\n\ncmd\n", "--cycles 20");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "ExplorationRobot::VCModule::";
  auto at = [&](const std::string& e) { return std::find(r.trace.begin(), r.trace.end(), m + e) - r.trace.begin(); };
  ASSERT_FALSE(r.trace.empty());
  EXPECT_EQ(r.trace[0], m + "MoveForwardCall");
  EXPECT_LT(at("obstacle.in.ExplorationRobot_Loc_right"), at("TurnLeftCall"));
  EXPECT_LT(at("odometer.in.1"), at("TurnLeftCall"));
  EXPECT_LT(at("obstacle.in.ExplorationRobot_Loc_left"), at("TurnRightCall"));
  EXPECT_EQ(count(r.trace, m + "TurnLeftCall"), 1u);
  EXPECT_EQ(count(r.trace, m + "TurnRightCall"), 1u);
  // cmd in cycle 8 stops the robot and the module terminates: no tock after it.
  EXPECT_EQ(r.trace.back(), m + "StopCall");
  EXPECT_EQ(r.trace[r.trace.size() - 2], m + "cmd.in");
  EXPECT_EQ(count(r.trace, "tock"), 8u);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
}

TEST(ExplorationRobot, HeadsForTheGoalAfterTheBatteryPeriod) {
  const BuiltProject& p = explorationRobot();
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("goal", "turn.1\n\n\n\nturn.2\n\nfound\n\ncmd\n", "--cycles 12");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::string m = "ExplorationRobot::VCModule::";
  // The first reading waits in its buffer until since(T2) >= batteryLife (3 cycles).
  auto it = std::find(r.trace.begin(), r.trace.end(), m + "MoveTowardsCall.1");
  ASSERT_NE(it, r.trace.end()) << ::testing::PrintToString(r.trace);
  EXPECT_EQ(std::count(r.trace.begin(), it, std::string("tock")), 3);
  EXPECT_EQ(count(r.trace, m + "flash.out"), 1u);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "");
}

TEST(ExplorationRobot, ReportsAMissedDeadline) {
  const BuiltProject& p = explorationRobot();
  ASSERT_TRUE(p.error.empty()) << p.error;
  // No odometer reading when Avoiding is entered: its zero deadline cannot be met.
  auto r = p.run("deadline", "obstacle.left\n\n", "--cycles 3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.messages.find("missed deadline"), std::string::npos) << r.messages;
}

TEST(ExplorationRobot, ReportsScriptTokensThatAreNotInputs) {
  const BuiltProject& p = explorationRobot();
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("badtoken", "obstacle.sideways flash\n", "--cycles 1");
  EXPECT_NE(r.messages.find("'obstacle.sideways' is not an input event"), std::string::npos) << r.messages;
  EXPECT_NE(r.messages.find("'flash' is not an input event"), std::string::npos) << r.messages;
}

}  // namespace
}  // namespace rc::testing

namespace rc::testing {
namespace {

// Runs that meet every deadline give traces of the model; a run that misses one does not
// (time passed where the model stops it), and the replay says so.
TEST(ExplorationRobot, RandomScriptsGiveTracesOfTheModel) {
  const BuiltProject& p = explorationRobot();
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(42);
  const std::vector<std::string> tokens = {"obstacle.left", "obstacle.right", "obstacle.no", "odometer.0",
                                           "odometer.2", "odometer.3", "odometer.1", "turn.1", "found", "cmd"};
  int conforming = 0;
  for (int k = 0; k < 40; ++k) {
    const std::string script = randomScript(rng, tokens, 14);
    auto r = p.run("random", script);
    const std::string verdict = replayTrace(p.project->model, *p.module, p.sets, r.trace);
    if (r.status == 0) {
      ++conforming;
      EXPECT_EQ(verdict, "") << "script:\n" << script;
    } else {
      ASSERT_EQ(r.status, 1) << r.messages;
      EXPECT_NE(r.messages.find("missed deadline"), std::string::npos) << r.messages;
      EXPECT_NE(verdict.find("'tock' is not possible"), std::string::npos) << verdict << "\nscript:\n" << script;
    }
  }
  EXPECT_GT(conforming, 10);
}

// Two ways of running the same model: the compiled transitions (the default) and the runner's
// interpreted rules alone (ROBOCHART_INTERPRETED_RULES, one move per step, every block through
// settle). The module has one machine, so there is no interleaving to differ in: the traces,
// exit statuses and reports must be the same for every script.
TEST(ExplorationRobot, CompiledTransitionsDoWhatTheInterpretedRulesDo) {
  const BuiltProject& compiled = explorationRobot();
  const BuiltProject& interpreted =
      builtExample("exploration-robot", "VCModule", kErSets, false, "-DROBOCHART_INTERPRETED_RULES");
  ASSERT_TRUE(compiled.error.empty()) << compiled.error;
  ASSERT_TRUE(interpreted.error.empty()) << interpreted.error;
  std::mt19937 rng(11);
  const std::vector<std::string> tokens = {"obstacle.left", "obstacle.right", "obstacle.no", "odometer.0", "odometer.2",
                                           "odometer.1", "turn.1", "found", "cmd"};
  for (int k = 0; k < 60; ++k) {
    const std::string script = randomScript(rng, tokens, 20);
    auto a = compiled.run("compiled", script, "--cycles 30");
    auto b = interpreted.run("interpreted", script, "--cycles 30");
    ASSERT_EQ(a.status, b.status) << "script:\n" << script << a.messages << "\n" << b.messages;
    ASSERT_EQ(a.trace, b.trace) << "script:\n" << script;
    ASSERT_EQ(a.messages, b.messages) << "script:\n" << script;
  }
}

TEST(ObstacleAvoidance, RandomScriptsGiveTracesOfTheModel) {
  const BuiltProject& p = obstacleAvoidance();
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(7);
  for (int k = 0; k < 30; ++k) {
    const std::string script = randomScript(rng, {"obstacle.left", "obstacle.right"}, 12);
    auto r = p.run("random", script);
    ASSERT_EQ(r.status, 0) << r.messages;
    EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "") << "script:\n" << script;
  }
}

}  // namespace
}  // namespace rc::testing

namespace rc::testing {
namespace {

// End to end, as a user does it: native code (real odometer readings as doubles), its trace
// checked by `robochart conform` with concrete values — and a late reading rejected.
TEST(ExplorationRobot, ConformAcceptsNativeTracesWithRealReadings) {
  const BuiltProject& p = explorationRobot();
  ASSERT_TRUE(p.error.empty()) << p.error;
  const std::string conform = std::string(RC_ROBOCHART_BIN) + " conform " + RC_SOURCE_DIR +
                              "/examples/exploration-robot --no-warnings --target VCModule"
                              " --set turningPeriod=2 --set outPeriod=2 --set batteryLife=3 --set stuckDist=1 --trace ";
  auto good = p.run("real-readings", "\nobstacle.left odometer.0.37\n\n\nobstacle.right odometer.1.25\n\ncmd\n", "--cycles 8");
  ASSERT_FALSE(good.trace.empty()) << good.messages;
  EXPECT_NE(std::find(good.trace.begin(), good.trace.end(), "ExplorationRobot::VCModule::odometer.in.0.37"),
            good.trace.end());
  Shell ok = shell(conform + (p.dir / "real-readings.trace").string());
  EXPECT_EQ(ok.status, 0) << ok.output;
  // The reading a cycle after the obstacle misses the zero deadline: the program reports it,
  // and conform rejects the trace at the tock that should not have happened.
  auto late = p.run("late-reading", "\nobstacle.left\nodometer.0.37\n", "--cycles 3");
  EXPECT_NE(late.messages.find("missed deadline"), std::string::npos) << late.messages;
  Shell rejected = shell(conform + (p.dir / "late-reading.trace").string());
  EXPECT_EQ(rejected.status, 1) << rejected.output;
  EXPECT_NE(rejected.output.find("'tock' is not allowed"), std::string::npos) << rejected.output;
}

// No heap use after start-up (docs/codegen-library.md): 300 cycles of random input, with the
// trace recorded, operation calls (ChangeDirection), deadlines and clocks; operator new counted
// while the module runs.
TEST(ExplorationRobot, UsesNoHeapAfterStartUp) {
  const BuiltProject& p = explorationRobot();
  ASSERT_TRUE(p.error.empty()) << p.error;
  std::mt19937 rng(5);
  const std::vector<std::string> tokens = {"obstacle.left", "obstacle.right", "odometer.0", "odometer.3",
                                           "odometer.1", "turn.1", "found"};
  const std::string out = heapProbe(p, randomScript(rng, tokens, 300), 300);
  EXPECT_EQ(out.rfind("allocations: 0 in ", 0), 0u) << out;
  EXPECT_NE(out.find(" in 300 cycles"), std::string::npos) << out;  // no early stop: the run was long
}

}  // namespace
}  // namespace rc::testing
