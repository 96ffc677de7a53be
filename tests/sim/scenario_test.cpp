// Scenario files: a complete example, defaults, and the errors users see.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "sim/scenario.h"

namespace rc::sim {
namespace {

std::string allErrors(const ScenarioLoad& load) {
  std::string text;
  for (const ScenarioError& error : load.errors) text += error.toString() + "\n";
  return text;
}

TEST(Scenario, CompleteExampleIsRead) {
  const ScenarioLoad load = parseScenario(R"({
    "name": "demo", "seed": 42, "cycle_seconds": 0.05, "substeps": 5, "duration": 300,
    "arena": {"width": 2.0, "height": 1.0},
    "robot": {"x": 0.5, "y": 0.5, "theta": 1.0},
    "lights": [{"x": 1.9, "y": 0.9, "intensity": 2}],
    "obstacles": [
      {"type": "rectangle", "x": 1.0, "y": 0.2, "width": 0.1, "height": 0.2, "angle": 0.5},
      {"type": "circle", "x": 1.5, "y": 0.5, "radius": 0.05},
      {"random": {"count": 3, "seed": 9}}
    ],
    "constants": {"turningPeriod": 15, "stuckDist": 0.02},
    "inputs": [{"cycle": 40, "event": "cmd"}, {"cycle": 20, "event": "turn", "value": 0.5}],
    "noise": {"proximity": 0.1}
  })", "demo.json");
  ASSERT_TRUE(load.scenario.has_value()) << allErrors(load);
  const Scenario& scenario = *load.scenario;
  EXPECT_EQ(scenario.name, "demo");
  EXPECT_EQ(scenario.seed, 42u);
  EXPECT_DOUBLE_EQ(scenario.cycleSeconds, 0.05);
  EXPECT_EQ(scenario.substeps, 5);
  EXPECT_EQ(scenario.durationCycles, 300);
  EXPECT_DOUBLE_EQ(scenario.arena.width, 2.0);
  EXPECT_DOUBLE_EQ(scenario.robotStart.theta, 1.0);
  ASSERT_EQ(scenario.arena.lights.size(), 1u);
  EXPECT_DOUBLE_EQ(scenario.arena.lights[0].intensity, 2.0);
  EXPECT_EQ(scenario.arena.obstacles.size(), 5u);
  EXPECT_EQ(scenario.randomObstaclesPlaced, 3);
  EXPECT_EQ(scenario.constants.at("turningPeriod"), 15);
  ASSERT_EQ(scenario.inputs.size(), 2u);
  EXPECT_EQ(scenario.inputs[0].event, "turn");  // sorted by cycle
  EXPECT_EQ(scenario.inputs[0].value, 0.5);
  EXPECT_TRUE(scenario.noise.enabled);
  EXPECT_DOUBLE_EQ(scenario.noise.proximity, 0.1);
  EXPECT_DOUBLE_EQ(scenario.noise.light, 0.02);
}

TEST(Scenario, EmptyObjectGivesThePapersDefaults) {
  const ScenarioLoad load = parseScenario("{}", "empty.json");
  ASSERT_TRUE(load.scenario.has_value()) << allErrors(load);
  EXPECT_DOUBLE_EQ(load.scenario->arena.width, 1.5);
  EXPECT_DOUBLE_EQ(load.scenario->robotStart.x, 0.75);
  EXPECT_DOUBLE_EQ(load.scenario->robotStart.y, 0.75);
  ASSERT_EQ(load.scenario->arena.lights.size(), 1u);
  EXPECT_DOUBLE_EQ(load.scenario->arena.lights[0].position.x, 1.4);
  EXPECT_DOUBLE_EQ(load.scenario->cycleSeconds, 0.1);
  EXPECT_FALSE(load.scenario->noise.enabled);
}

TEST(ScenarioErrors, SyntaxErrorNamesFileLineAndColumn) {
  const ScenarioLoad load = parseScenario("{\n  \"seed\": 1,\n  \"duration\" 5\n}", "bad.json");
  ASSERT_FALSE(load.scenario.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].line, 3);
  EXPECT_EQ(load.errors[0].toString().rfind("bad.json:3:", 0), 0u) << load.errors[0].toString();
  EXPECT_NE(load.errors[0].message.find("invalid JSON"), std::string::npos);
}

TEST(ScenarioErrors, EveryValueProblemIsReportedWithItsPath) {
  const ScenarioLoad load = parseScenario(R"({
    "seed": "one", "duration": 10, "colour": "red",
    "obstacles": [{"type": "circle", "x": 0.5, "y": 0.5, "radius": -1},
                  {"type": "triangle", "x": 0.1, "y": 0.1},
                  {"x": 0.1, "y": 0.1}],
    "lights": [{"x": 5, "y": 0.5}],
    "inputs": [{"cycle": 10, "event": "cmd"}, {"event": ""}],
    "constants": [1, 2],
    "noise": "yes"
  })", "many.json");
  ASSERT_FALSE(load.scenario.has_value());
  const std::string text = allErrors(load);
  for (const char* expected : {"many.json: at /seed: expected an integer",
                               "many.json: at /colour: unknown key 'colour'",
                               "many.json: at /obstacles/0/radius: -1 is out of range",
                               "many.json: at /obstacles/1/type: unknown obstacle type 'triangle'",
                               "many.json: at /obstacles/2/type: missing required string",
                               "many.json: at /lights/0/x: 5 is out of range",
                               "many.json: at /inputs/0/cycle: cycle 10 is not before the end of the run",
                               "many.json: at /inputs/1/cycle: missing required integer",
                               "many.json: at /inputs/1/event: event name must not be empty",
                               "many.json: at /constants: expected an object",
                               "many.json: at /noise: expected an object"})
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "\nin:\n" << text;
}

TEST(ScenarioErrors, ObstacleOnTheRobotStartIsRejected) {
  const ScenarioLoad load = parseScenario(R"({
    "obstacles": [{"random": {"count": 2}},
                  {"type": "rectangle", "x": 0.80, "y": 0.75, "width": 0.1, "height": 0.1, "angle": 0.78},
                  {"type": "circle", "x": 0.75, "y": 0.90, "radius": 0.1}]
  })", "start.json");
  ASSERT_FALSE(load.scenario.has_value());
  const std::string text = allErrors(load);
  EXPECT_NE(text.find("start.json: at /obstacles/1: obstacle overlaps the robot's start position"), std::string::npos)
      << text;
  EXPECT_EQ(text.find("/obstacles/2"), std::string::npos) << text;  // 0.15 - 0.1 = 5 cm away: fine
}

TEST(Obstacle, DistanceToRotatedRectangle) {
  Obstacle box;
  box.centre = {1.0, 1.0};
  box.width = 0.2;
  box.height = 0.1;
  box.angle = std::numbers::pi / 2;  // now 0.1 wide along x, 0.2 along y
  EXPECT_NEAR(box.distanceTo({1.0 + 0.05 + 0.03, 1.0}), 0.03, 1e-12);
  EXPECT_NEAR(box.distanceTo({1.0, 1.0 + 0.1 + 0.02}), 0.02, 1e-12);
  EXPECT_EQ(box.distanceTo({1.0, 1.05}), 0.0);
}

TEST(ScenarioErrors, MissingFileIsAnErrorNotAThrow) {
  const ScenarioLoad load = loadScenarioFile("/nonexistent/scenario.json");
  ASSERT_FALSE(load.scenario.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].toString(), "/nonexistent/scenario.json: cannot open the scenario file");
}

TEST(ScenarioErrors, TopLevelMustBeAnObject) {
  const ScenarioLoad load = parseScenario("[1, 2]", "list.json");
  ASSERT_FALSE(load.scenario.has_value());
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].toString(), "list.json: expected an object");
}

}  // namespace
}  // namespace rc::sim
