// A built-in controller for tests and benchmarks, so the simulator runs without generated
// code: Braitenberg-style obstacle avoidance blended with phototaxis, stopping with the LEDs
// lit once the light is close (the exploration robot's R2 behaviour), and stopping for good
// on a scheduled "cmd" input (R1).
#pragma once

#include <cstddef>

#include "sim/simulation.h"

namespace rc::sim {

struct ReferenceControllerSettings {
  double cruiseSpeed = 0.10;         // m/s
  double avoidGain = 6.0;            // rad/s per unit of proximity imbalance
  double lightGain = 1.5;            // rad/s per radian of light bearing
  double obstacleThreshold = 0.05;   // proximity reading that counts as an obstacle
  // Stop when the light readings summed over the ring reach this. Far from a unit light the
  // ring total is about 2 exp(-2d) (neighbouring sensors' angular weights add up to about 2);
  // closer than ~15 cm it falls again because the light is off the sensors' axes, peaking
  // near 1.25. 1.15 is reached 20 cm or so from the light.
  double foundLightSum = 1.15;
  // Below this ring total the light is taken as unseen (occluded, or more than about 1.5 m
  // away), so noise is not mistaken for a bearing and the robot explores straight on.
  double lightVisibleSum = 0.1;
};

class ReferenceController {
 public:
  explicit ReferenceController(std::size_t robot = 0, ReferenceControllerSettings settings = {})
      : robot_(robot), settings_(settings) {}

  // Senses, decides and actuates for the current cycle (call before Simulation::step).
  void control(Simulation& simulation);
  bool foundLight() const { return found_; }
  bool commanded() const { return commanded_; }

 private:
  std::size_t robot_;
  ReferenceControllerSettings settings_;
  bool found_ = false;
  bool commanded_ = false;
  bool sawObstacle_ = false;
};

}  // namespace rc::sim
