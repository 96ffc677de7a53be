// The simulation a controller drives, one control cycle at a time:
//
//   rc::sim::Simulation sim(scenario);
//   while (!sim.finished()) {
//     for (const auto& input : sim.inputsDue()) ...;   // scheduled environment inputs
//     auto proximity = sim.proximity();                // sense
//     sim.setWheelSpeeds(0.1, 0.1);                    // actuate (m/s, clamped to 12.8 cm/s)
//     sim.setActiveState("Exploring"); sim.markEvent("obstacle.left");  // for the records
//     sim.step();                                      // advance one cycle
//   }
//
// Robot 0 is the scenario's robot; addRobot places more in the same arena. Sensor readings are
// taken at the start of a cycle and cached until step(), so reading twice gives the same values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/cycle_record.h"
#include "sim/deterministic_random.h"
#include "sim/epuck.h"
#include "sim/physics_world.h"
#include "sim/progress_report.h"
#include "sim/scenario.h"

namespace rc::sim {

struct Odometry {
  double left = 0.0;      // signed distance rolled by the left wheel, m
  double right = 0.0;     // signed distance rolled by the right wheel, m
  double distance = 0.0;  // path length of the robot's centre, m (never decreases)
};

class Simulation {
 public:
  explicit Simulation(Scenario scenario);
  ~Simulation();

  std::size_t addRobot(const Pose& start);
  std::size_t robotCount() const { return robots_.size(); }

  // Sensing, for the current cycle.
  epuck::SensorArray proximity(std::size_t robot = 0);
  epuck::SensorArray light(std::size_t robot = 0);
  Odometry odometry(std::size_t robot = 0) const;
  Pose pose(std::size_t robot = 0) const;
  // Bearing of the strongest light relative to the heading, estimated from the light
  // sensors (radians, (-pi, pi]); nullopt when no sensor sees any light.
  std::optional<double> lightBearing(std::size_t robot = 0);

  // Actuation: wheel speeds in m/s, each clamped to ±epuck::kMaxWheelSpeed.
  void setWheelSpeeds(double left, double right, std::size_t robot = 0);
  void setLeds(std::uint8_t ring, std::size_t robot = 0);
  double leftWheelSpeed(std::size_t robot = 0) const;
  double rightWheelSpeed(std::size_t robot = 0) const;

  // Annotations the caller supplies for the records of the current cycle.
  void setActiveState(std::string state, std::size_t robot = 0);
  void markEvent(std::string event, std::size_t robot = 0);

  // Scenario inputs scheduled for the current cycle.
  std::vector<ScheduledInput> inputsDue() const;

  // Advances every robot by one control cycle (scenario.substeps physics steps).
  void step();
  int cycle() const { return cycle_; }
  double time() const { return cycle_ * scenario_.cycleSeconds; }
  bool finished() const { return cycle_ >= scenario_.durationCycles; }

  const Scenario& scenario() const { return scenario_; }
  const Arena& arena() const { return scenario_.arena; }
  Pose startPose(std::size_t robot = 0) const;
  const std::vector<CycleRecord>& records(std::size_t robot = 0) const;
  int collisions(std::size_t robot = 0) const;
  // Of the collisions, those where the robot drove forward into what it touched, within 30
  // degrees of its heading (PhysicsWorld::robotHeadOnContactsBegun).
  int headOnCollisions(std::size_t robot = 0) const;

 private:
  struct RobotState;
  void senseIfStale(RobotState& robot, std::size_t index);
  double noise(double amplitude);

  Scenario scenario_;
  PhysicsWorld world_;
  DeterministicRandom noiseRandom_;
  std::vector<std::unique_ptr<RobotState>> robots_;
  ProgressReport progress_;  // to `robochart simulate`'s progress bar, when it asks
  int cycle_ = 0;
};

}  // namespace rc::sim
