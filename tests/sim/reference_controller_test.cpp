// The built-in reference controller: phototaxis in an open arena, stopping on "cmd", and
// obstacle avoidance among random obstacles.
#include <gtest/gtest.h>

#include "sim/reference_controller.h"
#include "sim/scenario.h"

namespace rc::sim {
namespace {

int runUntilDone(Simulation& simulation, ReferenceController& controller) {
  while (!simulation.finished()) {
    controller.control(simulation);
    simulation.step();
  }
  return simulation.cycle();
}

TEST(ReferenceController, FindsTheLightInAnEmptyArena) {
  Scenario scenario = defaultScenario();  // robot in the centre facing +x, light at (1.4, 1.4)
  scenario.durationCycles = 300;
  Simulation simulation(scenario);
  ReferenceController controller;
  runUntilDone(simulation, controller);
  EXPECT_TRUE(controller.foundLight());
  const Vec2 light = scenario.arena.lights[0].position;
  EXPECT_LT(distance(simulation.pose().position(), light), 0.25);
  EXPECT_EQ(simulation.collisions(), 0);
  EXPECT_EQ(simulation.records().back().leds, 0xFF);
  EXPECT_EQ(simulation.records().back().activeState, "Found");
  // Straight-line distance is 0.92 m at 10 cm/s: it should arrive well inside 20 s.
  int foundCycle = -1;
  for (const CycleRecord& record : simulation.records())
    for (const std::string& event : record.events)
      if (event == "found") foundCycle = record.cycle;
  EXPECT_GT(foundCycle, 50);
  EXPECT_LT(foundCycle, 200);
}

TEST(ReferenceController, StopsInTheCycleOfTheCommandAndStaysStill) {
  Scenario scenario = defaultScenario();
  scenario.durationCycles = 60;
  scenario.inputs = {{20, "cmd", nullptr}};
  Simulation simulation(scenario);
  ReferenceController controller;
  runUntilDone(simulation, controller);
  const auto& records = simulation.records();
  EXPECT_GT(records[19].linearSpeed, 0.0);
  for (std::size_t c = 20; c < records.size(); ++c) {
    EXPECT_EQ(records[c].linearSpeed, 0.0);
    EXPECT_EQ(records[c].angularSpeed, 0.0);
    EXPECT_NEAR(records[c].pose.x, records[20].pose.x, 1e-6);
  }
}

TEST(ReferenceController, AvoidsObstaclesWithoutManyCollisions) {
  int collisions = 0;
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scenario scenario = defaultScenario();
    scenario.seed = seed;
    scenario.durationCycles = 600;
    placeRandomObstacles(scenario.arena, scenario.robotStart, {8, seed, 0.15, 0.15});
    Simulation simulation(scenario);
    ReferenceController controller;
    runUntilDone(simulation, controller);
    collisions += simulation.collisions();
    found += controller.foundLight() ? 1 : 0;
  }
  EXPECT_LE(collisions, 5);
  EXPECT_GE(found, 3);
}

}  // namespace
}  // namespace rc::sim
