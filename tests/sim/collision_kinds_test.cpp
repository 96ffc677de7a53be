// Head-on collisions (driving forward into something within 30 degrees of the heading) against
// glancing ones and contacts while reversing: the evidence for R3 in run.csv and summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/run_outputs.h"
#include "sim/simulation.h"
#include "sim_test_support.h"

namespace rc::sim {
namespace {

using testing::emptyScenario;

// A robot whose body is 1 cm from the east wall (x = 1.5), heading `theta`.
Simulation nearEastWall(double theta) {
  Scenario scenario = emptyScenario();
  scenario.robotStart = {1.5 - 0.035 - 0.01, 0.75, theta};
  return Simulation(scenario);
}

int recordedHeadOn(const Simulation& simulation) {
  int sum = 0;
  for (const CycleRecord& record : simulation.records()) sum += record.headOnCollisions;
  return sum;
}

TEST(CollisionKinds, DrivingStraightIntoAWallIsHeadOn) {
  Simulation simulation = nearEastWall(0.0);  // the wall's normal is the heading: 0 degrees
  simulation.setWheelSpeeds(0.10, 0.10);
  for (int i = 0; i < 5; ++i) simulation.step();
  EXPECT_EQ(simulation.collisions(), 1);
  EXPECT_EQ(simulation.headOnCollisions(), 1);
  EXPECT_EQ(recordedHeadOn(simulation), 1);
  EXPECT_NE(runCsv(simulation).find(",1,1,00,"), std::string::npos) << "collisions,head_on_collisions,leds";
  EXPECT_NE(summaryJson(simulation).find("\"head_on_collisions\": 1"), std::string::npos);
}

TEST(CollisionKinds, TwentyFiveDegreesOffIsStillHeadOnButFortyIsGlancing) {
  Simulation steep = nearEastWall(25.0 * std::numbers::pi / 180.0);
  steep.setWheelSpeeds(0.10, 0.10);
  for (int i = 0; i < 5; ++i) steep.step();
  EXPECT_EQ(steep.collisions(), 1);
  EXPECT_EQ(steep.headOnCollisions(), 1);

  Simulation shallow = nearEastWall(40.0 * std::numbers::pi / 180.0);
  shallow.setWheelSpeeds(0.10, 0.10);
  for (int i = 0; i < 5; ++i) shallow.step();
  EXPECT_EQ(shallow.collisions(), 1);
  EXPECT_EQ(shallow.headOnCollisions(), 0);
  EXPECT_EQ(recordedHeadOn(shallow), 0);
}

TEST(CollisionKinds, BackingIntoAWallIsNotHeadOn) {
  Simulation simulation = nearEastWall(std::numbers::pi);  // facing west, the wall behind
  simulation.setWheelSpeeds(-0.08, -0.08);
  for (int i = 0; i < 5; ++i) simulation.step();
  EXPECT_EQ(simulation.collisions(), 1);
  EXPECT_EQ(simulation.headOnCollisions(), 0);
}

TEST(CollisionKinds, RobotsMeetingHeadOnBothCountIt) {
  Simulation simulation(emptyScenario());
  simulation.addRobot({0.75 + 0.09, 0.75, std::numbers::pi});  // 2 cm gap, facing each other
  simulation.setWheelSpeeds(0.05, 0.05, 0);
  simulation.setWheelSpeeds(0.05, 0.05, 1);
  for (int i = 0; i < 5; ++i) simulation.step();
  EXPECT_EQ(simulation.headOnCollisions(0), 1);
  EXPECT_EQ(simulation.headOnCollisions(1), 1);
}

}  // namespace
}  // namespace rc::sim
