// Differential drive, odometry, the speed limit and collisions.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/epuck.h"
#include "sim/simulation.h"
#include "sim_test_support.h"

namespace rc::sim {
namespace {

using testing::emptyScenario;

// Box2D keeps positions in float at 10 cm per unit; near 8 units one ulp is ~1e-7 m. A 1 s
// run is 100 physics sub-steps, so rounding adds up to ~1e-5 m at worst; 1e-4 m (0.1 mm, 0.1 %
// of the run) leaves a safety factor of 10 while still catching any error in the drive model.
constexpr double kOdometryTolerance = 1e-4;

void runCycles(Simulation& simulation, int cycles) {
  for (int i = 0; i < cycles; ++i) simulation.step();
}

TEST(Odometry, StraightRunOfOneSecondAtTenCentimetresPerSecond) {
  Simulation simulation(emptyScenario());
  simulation.setWheelSpeeds(0.10, 0.10);
  runCycles(simulation, 10);  // 10 cycles of 100 ms
  EXPECT_NEAR(simulation.odometry().distance, 0.10, kOdometryTolerance);
  EXPECT_NEAR(simulation.odometry().left, 0.10, kOdometryTolerance);
  EXPECT_NEAR(simulation.odometry().right, 0.10, kOdometryTolerance);
  EXPECT_NEAR(simulation.pose().x, 0.85, kOdometryTolerance);
  EXPECT_NEAR(simulation.pose().y, 0.75, kOdometryTolerance);
  EXPECT_NEAR(simulation.pose().theta, 0.0, 1e-6);
  EXPECT_NEAR(simulation.time(), 1.0, 1e-12);
}

TEST(Odometry, TurningOnTheSpotRollsTheWheelsApartButDoesNotTravel) {
  Simulation simulation(emptyScenario());
  simulation.setWheelSpeeds(-0.05, 0.05);
  runCycles(simulation, 10);
  const double turnRate = 0.10 / epuck::kInterWheelDistance;  // 1.8868 rad/s
  EXPECT_NEAR(simulation.pose().theta, turnRate * 1.0, 1e-4);
  EXPECT_NEAR(simulation.pose().x, 0.75, kOdometryTolerance);
  EXPECT_NEAR(simulation.odometry().distance, 0.0, kOdometryTolerance);
  EXPECT_NEAR(simulation.odometry().left, -0.05, kOdometryTolerance);
  EXPECT_NEAR(simulation.odometry().right, 0.05, kOdometryTolerance);
}

TEST(SpeedLimit, WheelsClampToTwelvePointEightCentimetresPerSecond) {
  Simulation simulation(emptyScenario());
  simulation.setWheelSpeeds(0.30, -0.30);
  EXPECT_DOUBLE_EQ(simulation.leftWheelSpeed(), 0.128);
  EXPECT_DOUBLE_EQ(simulation.rightWheelSpeed(), -0.128);
  simulation.setWheelSpeeds(0.30, 0.30);
  runCycles(simulation, 10);
  EXPECT_NEAR(simulation.odometry().distance, 0.128, kOdometryTolerance);
  EXPECT_DOUBLE_EQ(simulation.records().back().linearSpeed, 0.128);
  simulation.setWheelSpeeds(std::nan(""), 0.05);
  EXPECT_EQ(simulation.leftWheelSpeed(), 0.0);
}

TEST(Collisions, DrivingIntoAWallIsCountedAndStallsTheOdometer) {
  Scenario scenario = emptyScenario();
  scenario.robotStart = {1.5 - 0.035 - 0.01, 0.75, 0.0};  // 1 cm from the east wall, facing it
  Simulation simulation(scenario);
  simulation.setWheelSpeeds(0.10, 0.10);
  runCycles(simulation, 20);  // 2 s: 20 cm commanded
  EXPECT_GE(simulation.collisions(), 1);
  EXPECT_LE(simulation.pose().x, 1.5 - 0.035 + 0.001);  // Box2D lets bodies overlap by < 1 mm here
  EXPECT_LT(simulation.odometry().distance, 0.03);
  int recorded = 0;
  for (const CycleRecord& record : simulation.records()) recorded += record.collisions;
  EXPECT_EQ(recorded, simulation.collisions());
}

TEST(Records, OnePerCycleWithCallerAnnotations) {
  Simulation simulation(emptyScenario());
  simulation.setActiveState("Exploring");
  simulation.markEvent("obstacle.left");
  simulation.markEvent("odometer");
  simulation.setLeds(0x0F);
  simulation.step();
  simulation.step();
  ASSERT_EQ(simulation.records().size(), 2u);
  EXPECT_EQ(simulation.records()[0].events, (std::vector<std::string>{"obstacle.left", "odometer"}));
  EXPECT_TRUE(simulation.records()[1].events.empty());
  EXPECT_EQ(simulation.records()[1].activeState, "Exploring");  // persists until changed
  EXPECT_EQ(simulation.records()[1].leds, 0x0F);
  EXPECT_EQ(simulation.records()[1].cycle, 1);
}

TEST(Records, ScheduledInputsAreDueInTheirCycle) {
  Scenario scenario = emptyScenario();
  scenario.inputs = {{2, "cmd", nullptr}, {2, "ping", 3}};
  Simulation simulation(scenario);
  EXPECT_TRUE(simulation.inputsDue().empty());
  simulation.step();
  simulation.step();
  ASSERT_EQ(simulation.inputsDue().size(), 2u);
  EXPECT_EQ(simulation.inputsDue()[0].event, "cmd");
  EXPECT_EQ(simulation.inputsDue()[1].value, 3);
  simulation.step();
  EXPECT_TRUE(simulation.inputsDue().empty());
}

}  // namespace
}  // namespace rc::sim
