// What the simulator remembers about one robot in one control cycle; the run outputs
// (run.csv, the pictures, summary.json) are all drawn from these.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/geometry.h"

namespace rc::sim {

struct CycleRecord {
  int cycle = 0;             // 0-based control cycle
  double time = 0.0;         // seconds at the end of the cycle
  Pose pose;                 // at the end of the cycle
  double leftSpeed = 0.0;    // commanded (after the speed limit) during the cycle, m/s
  double rightSpeed = 0.0;
  double linearSpeed = 0.0;  // (left + right) / 2, m/s
  double angularSpeed = 0.0; // (right - left) / axle, rad/s
  double odometer = 0.0;     // distance travelled since the start, m
  int collisions = 0;        // contacts begun during the cycle
  int headOnCollisions = 0;  // of those, driving forward into it (Simulation::headOnCollisions)
  std::uint8_t leds = 0;     // LED ring, bit i = LED i lit
  std::string activeState;   // as supplied by the controller, e.g. "Movement::Searching::Exploring"
  std::vector<std::string> events;  // events and markers noted during the cycle, in order
};

}  // namespace rc::sim
