// Sensor readings against values computed by hand from the geometry and the response laws.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/sensor_models.h"
#include "sim/simulation.h"
#include "sim_test_support.h"

namespace rc::sim {
namespace {

using testing::box;
using testing::emptyScenario;

// Box2D works in float at 10 cm per unit: positions near 8 units carry ~1e-7 m of rounding,
// so hit distances are good to ~1e-6 m and readings to ~1e-4.
constexpr double kReadingTolerance = 1e-4;

TEST(ProximityResponse, QuadraticInsideRangeZeroBeyond) {
  EXPECT_DOUBLE_EQ(proximityResponse(0.0), 1.0);
  EXPECT_DOUBLE_EQ(proximityResponse(0.025), 0.25);
  EXPECT_DOUBLE_EQ(proximityResponse(0.02), 0.36);
  EXPECT_DOUBLE_EQ(proximityResponse(0.05), 0.0);
  EXPECT_DOUBLE_EQ(proximityResponse(0.0501), 0.0);
  EXPECT_DOUBLE_EQ(proximityResponse(1.0), 0.0);
}

TEST(ProximitySensors, WallTwoCentimetresAhead) {
  // A wall face 2 cm in front of the body (x = 0.75 + 0.035 + 0.02 = 0.805).
  Scenario scenario = emptyScenario();
  scenario.arena.obstacles.push_back(box(0.805 + 0.05, 0.75, 0.1, 0.6));
  Simulation simulation(scenario);
  const epuck::SensorArray readings = simulation.proximity();

  // Sensor 0 looks at pi/16 from the ring (radius 3.6 cm): it starts at
  // x = 0.75 + 0.036 cos(pi/16) = 0.785308 and meets the face after
  // (0.805 - 0.785308) / cos(pi/16) = 0.020078 m, so (1 - 0.020078/0.05)^2 = 0.358128.
  EXPECT_NEAR(readings[0], 0.358128, kReadingTolerance);
  // Sensor 7 looks at -3pi/16: start x = 0.779933, path 0.025067 / cos(3pi/16) = 0.030148 m,
  // so (1 - 0.030148/0.05)^2 = 0.157642.
  EXPECT_NEAR(readings[7], 0.157642, kReadingTolerance);
  // Sensor 1 (5pi/16) would need 0.035 / cos(5pi/16) = 0.063 m: beyond the 5 cm range.
  EXPECT_EQ(readings[1], 0.0);
  for (std::size_t i = 2; i < 7; ++i) EXPECT_EQ(readings[i], 0.0) << "sensor " << i;
}

TEST(ProximitySensors, NothingBeyondFiveCentimetres) {
  // Put the face 5.1 cm from sensor 0 along its ray: just out of range.
  const double sensorX = 0.75 + 0.036 * std::cos(std::numbers::pi / 16);
  const double faceJustOut = sensorX + 0.051 * std::cos(std::numbers::pi / 16);
  const double faceJustIn = sensorX + 0.049 * std::cos(std::numbers::pi / 16);
  {
    Scenario scenario = emptyScenario();
    scenario.arena.obstacles.push_back(box(faceJustOut + 0.05, 0.75, 0.1, 0.6));
    Simulation simulation(scenario);
    for (double reading : simulation.proximity()) EXPECT_EQ(reading, 0.0);
  }
  {
    Scenario scenario = emptyScenario();
    scenario.arena.obstacles.push_back(box(faceJustIn + 0.05, 0.75, 0.1, 0.6));
    Simulation simulation(scenario);
    EXPECT_NEAR(simulation.proximity()[0], 0.0004, kReadingTolerance);  // (1 - 0.049/0.05)^2
  }
}

TEST(ProximitySensors, SeeOtherRobotsButNotTheirOwnBody) {
  {
    Simulation alone(emptyScenario());
    for (double reading : alone.proximity()) EXPECT_EQ(reading, 0.0);  // own body is invisible
  }
  // A second robot 9 cm ahead: its body's near edge is 2 cm from the first robot's front.
  Simulation simulation(emptyScenario());
  simulation.addRobot({0.75 + 0.09, 0.75, 0.0});
  EXPECT_GT(simulation.proximity(0)[0], 0.2);
  EXPECT_GT(simulation.proximity(1)[4], 0.2);  // and it sees the first one behind it
}

// Position of light sensor 0 of a robot at the centre facing +x, and a point `ahead` metres
// along that sensor's axis.
Vec2 alongSensorZero(double ahead) {
  const double a = std::numbers::pi / 16;
  return {0.75 + (0.036 + ahead) * std::cos(a), 0.75 + (0.036 + ahead) * std::sin(a)};
}

TEST(LightSensors, OpenLightFollowsIntensityLaw) {
  Scenario scenario = emptyScenario();
  scenario.arena.lights.push_back({alongSensorZero(0.3), 1.0});
  Simulation simulation(scenario);
  const epuck::SensorArray readings = simulation.light();
  // Straight along the axis: weight 1, exp(-2 * 0.3 / 1) = 0.548812.
  EXPECT_NEAR(readings[0], 0.548812, 1e-6);
  // Sensor 4 faces away (pi/16 + pi): more than 90 degrees off, so it reads nothing.
  EXPECT_EQ(readings[4], 0.0);

  Scenario brighter = emptyScenario();
  brighter.arena.lights.push_back({alongSensorZero(0.3), 2.0});
  Simulation brighterSimulation(brighter);
  EXPECT_NEAR(brighterSimulation.light()[0], std::exp(-0.3), 1e-6);  // 0.740818
}

TEST(LightSensors, CutOffBeyondTwoAndAHalfIntensities) {
  EXPECT_GT(lightIntensityLaw(0.5 * 2.49, 0.5), 0.0);
  EXPECT_EQ(lightIntensityLaw(0.5 * 2.51, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(lightAngularWeight(std::numbers::pi / 4), 0.5);
  EXPECT_EQ(lightAngularWeight(std::numbers::pi / 2 + 0.01), 0.0);
}

TEST(LightSensors, LightBehindAnObstacleReadsZero) {
  Scenario scenario = emptyScenario();
  scenario.arena.lights.push_back({alongSensorZero(0.3), 1.0});
  // A small box half-way to the light, far enough (> 5 cm) not to touch the proximity rays.
  const Vec2 middle = alongSensorZero(0.15);
  scenario.arena.obstacles.push_back(box(middle.x, middle.y, 0.04, 0.04));
  Simulation simulation(scenario);
  for (double reading : simulation.light()) EXPECT_EQ(reading, 0.0);
  for (double reading : simulation.proximity()) EXPECT_EQ(reading, 0.0);
}

// A light 40 cm east of a robot at (1.3, 0.75) facing +x. Light sensor 0 (axis pi/16) sits at
// (1.335308, 0.757023): the light is 0.364759 m away, 0.215605 rad off the axis, so it reads
// exp(-2 * 0.364759) * (1 - 2 * 0.215605 / pi) = 0.482197 * 0.862741 = 0.415963 unless hidden.
constexpr double kSensorZeroFortyCentimetresEast = 0.415963;

TEST(LightSensors, WallsHideALightBehindThem) {
  // In a 2 m wide arena the light at x = 1.7 is in the open.
  Scenario open = emptyScenario();
  open.arena.width = 2.0;
  open.robotStart = {1.3, 0.75, 0.0};
  open.arena.lights.push_back({{1.7, 0.75}, 1.0});
  EXPECT_NEAR(Simulation(open).light()[0], kSensorZeroFortyCentimetresEast, 1e-6);

  // In the 1.5 m arena the east wall (x = 1.5) stands between: every sensor reads 0.
  Scenario walled = open;
  walled.arena.width = 1.5;
  Simulation simulation(walled);
  for (double reading : simulation.light()) EXPECT_EQ(reading, 0.0);
  EXPECT_FALSE(simulation.lightBearing().has_value());
}

TEST(LightSensors, ALightOnTheWallIsNotHiddenByIt) {
  Scenario scenario = emptyScenario();
  scenario.robotStart = {1.1, 0.75, 0.0};
  scenario.arena.lights.push_back({{1.5, 0.75}, 1.0});  // mounted on the east wall
  // As above, 40 cm east: the occlusion ray stops 1 mm short of the wall.
  EXPECT_NEAR(Simulation(scenario).light()[0], kSensorZeroFortyCentimetresEast, 1e-6);
}

TEST(LightSensors, AnotherRobotHidesTheLightButNotItself) {
  Scenario scenario = emptyScenario();
  scenario.arena.lights.push_back({alongSensorZero(0.3), 1.0});
  Simulation simulation(scenario);
  // A second robot half-way, facing +x, its centre 15 cm from the light along sensor 0's axis.
  const Vec2 middle = alongSensorZero(0.15);
  simulation.addRobot({middle.x, middle.y, 0.0});
  for (double reading : simulation.light(0)) EXPECT_EQ(reading, 0.0);
  // Its own sensor 0 lies on the same line, 3.6 cm nearer: exp(-2 * 0.114) = 0.796124.
  EXPECT_NEAR(simulation.light(1)[0], 0.796124, 1e-6);
}

TEST(LightSensors, BearingPointsAtTheLight) {
  Scenario scenario = emptyScenario();
  scenario.arena.lights.push_back({{0.75, 1.25}, 1.0});  // straight to the robot's left
  Simulation simulation(scenario);
  const std::optional<double> bearing = simulation.lightBearing();
  ASSERT_TRUE(bearing.has_value());
  // The ring is not symmetric about the heading (sensor 0 at +pi/16), so allow 0.2 rad.
  EXPECT_NEAR(*bearing, std::numbers::pi / 2, 0.2);
}

TEST(SensorNoise, StaysInRangeAndIsReproducible) {
  Scenario scenario = emptyScenario();
  scenario.noise.enabled = true;
  scenario.noise.proximity = 0.05;
  scenario.arena.obstacles.push_back(box(0.805 + 0.05, 0.75, 0.1, 0.6));
  Simulation first(scenario);
  Simulation second(scenario);
  const epuck::SensorArray a = first.proximity();
  const epuck::SensorArray b = second.proximity();
  EXPECT_EQ(a, b);
  EXPECT_NEAR(a[0], 0.358128, 0.05 + kReadingTolerance);
  EXPECT_NE(a[0], 0.358128);
  for (double reading : a) {
    EXPECT_GE(reading, 0.0);
    EXPECT_LE(reading, 1.0);
  }
  // Cached within a cycle: reading again gives the same values.
  EXPECT_EQ(first.proximity(), a);
}

}  // namespace
}  // namespace rc::sim
