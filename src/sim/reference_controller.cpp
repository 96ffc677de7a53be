#include "sim/reference_controller.h"

#include <algorithm>
#include <cmath>


namespace rc::sim {

void ReferenceController::control(Simulation& simulation) {
  if (robot_ == 0)
    for (const ScheduledInput& input : simulation.inputsDue())
      if (input.event == "cmd" && !commanded_) {
        commanded_ = true;
        simulation.markEvent("cmd", robot_);
      }
  if (commanded_ || found_) {
    simulation.setWheelSpeeds(0.0, 0.0, robot_);
    simulation.setActiveState(commanded_ ? "Finish" : "Found", robot_);
    return;
  }

  const epuck::SensorArray proximity = simulation.proximity(robot_);
  const epuck::SensorArray light = simulation.light(robot_);

  double lightSum = 0.0;
  for (double reading : light) lightSum += reading;
  if (lightSum >= settings_.foundLightSum) {
    found_ = true;
    simulation.markEvent("found", robot_);
    simulation.setLeds(0xFF, robot_);
    simulation.setWheelSpeeds(0.0, 0.0, robot_);
    simulation.setActiveState("Found", robot_);
    return;
  }

  // Obstacles ahead slow the robot; an imbalance between left and right turns it away.
  double ahead = 0.0;
  double leftness = 0.0;
  for (std::size_t i = 0; i < epuck::kSensorCount; ++i) {
    const double angle = epuck::sensorAngle(i);
    const double facing = std::max(0.0, std::cos(angle));
    ahead = std::max(ahead, proximity[i] * facing);
    leftness += proximity[i] * facing * std::sin(angle);
  }
  const bool obstacle = ahead > settings_.obstacleThreshold;
  if (obstacle && !sawObstacle_) simulation.markEvent(leftness >= 0.0 ? "obstacle.left" : "obstacle.right", robot_);
  sawObstacle_ = obstacle;

  double turnRate = 0.0;
  double forward = settings_.cruiseSpeed;
  if (obstacle) {
    // Turn away from the nearer side; when dead ahead, turn right by convention.
    turnRate = leftness >= 0.0 ? -settings_.avoidGain * std::max(ahead, 0.3) : settings_.avoidGain * std::max(ahead, 0.3);
    forward *= std::clamp(1.0 - 2.0 * ahead, 0.0, 1.0);
    simulation.setActiveState("Avoiding", robot_);
  } else {
    if (lightSum >= settings_.lightVisibleSum)
      if (const std::optional<double> bearing = simulation.lightBearing(robot_))
        turnRate = settings_.lightGain * *bearing;
    // Turn on the spot when the light is well off to one side.
    forward *= std::clamp(1.0 - std::fabs(turnRate) / (2.0 * settings_.lightGain), 0.0, 1.0);
    simulation.setActiveState("Exploring", robot_);
  }
  const double halfAxle = epuck::kInterWheelDistance / 2.0;
  simulation.setWheelSpeeds(forward - turnRate * halfAxle, forward + turnRate * halfAxle, robot_);
}

}  // namespace rc::sim
