// The platform-dependent part of the exploration robot (mission.md §3.1, the paper's "platform
// configuration"): the robotic platform VCRobot on the simulated e-puck of `robochart
// simulate`. The generated controller calls Sense, the polls, the operations and Actuate each
// cycle; this file turns them into sensor readings and wheel speeds. It is ours, not generated.
//
// `simulate` runs the program with ROBOCHART_SCENARIO (the scenario file) and ROBOCHART_OUT (the
// folder for run.csv, trajectory.svg, timeline.svg, summary.json) in the environment.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "platform.h"
#include "sim/run_outputs.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace {

// Choices of this platform (the model leaves them to the robot):
constexpr double kCruise = 0.10;            // m/s, MoveForward
constexpr double kReverse = 0.08;           // m/s, Reverse
constexpr double kSpin = 0.05;              // m/s per wheel, TurnLeft/TurnRight on the spot
constexpr double kObstacleReading = 0.15;   // proximity reading (1 - d/5 cm)^2: closer than ~3 cm
// The model reverses blind (GettingOut has no obstacle trigger) for outPeriod cycles, 8 cm at
// kReverse; the platform protects the robot's back: with something this close behind (the rear
// sensors 3 and 4, ~3 cm) Reverse holds the robot still instead of backing into it.
constexpr double kRearObstacleReading = 0.15;
constexpr double kFoundLightSum = 1.15;     // summed light readings at the station (~20 cm)
constexpr double kSteerGain = 0.06;         // m/s of wheel-speed difference per radian of bearing

enum class Motion { Still, Forward, Backward, SpinLeft, SpinRight, TowardsLight };

const char* motionName(Motion m) {
  switch (m) {
    case Motion::Still: return "Stop";
    case Motion::Forward: return "MoveForward";
    case Motion::Backward: return "Reverse";
    case Motion::SpinLeft: return "TurnLeft";
    case Motion::SpinRight: return "TurnRight";
    case Motion::TowardsLight: return "MoveTowards";
  }
  return "?";
}

class SimulatedEpuck final : public RoboticPlatform {
 public:
  SimulatedEpuck() {
    const char* scenario = std::getenv("ROBOCHART_SCENARIO");
    const char* out = std::getenv("ROBOCHART_OUT");
    if (!scenario || !out) {
      std::fprintf(stderr, "this program runs under `robochart simulate` (ROBOCHART_SCENARIO and ROBOCHART_OUT unset)\n");
      std::exit(2);
    }
    out_ = out;
    rc::sim::ScenarioLoad load = rc::sim::loadScenarioFile(scenario);
    if (!load.scenario) {
      for (const auto& e : load.errors) std::fprintf(stderr, "%s\n", e.toString().c_str());
      std::exit(2);
    }
    sim_ = std::make_unique<rc::sim::Simulation>(std::move(*load.scenario));
  }

  ~SimulatedEpuck() override {
    rc::sim::WrittenOutputs written = rc::sim::writeRunOutputs(*sim_, out_);
    if (!written.error.empty()) std::fprintf(stderr, "%s\n", written.error.c_str());
  }

  void Sense() override {
    for (const auto& input : sim_->inputsDue())
      if (input.event == "cmd") commandPending_ = true;
    proximity_ = sim_->proximity();
    light_ = sim_->light();
    bearing_ = sim_->lightBearing();
  }

  void Actuate() override {
    double left = 0.0, right = 0.0;
    switch (motion_) {
      case Motion::Still: break;
      case Motion::Forward: left = right = kCruise; break;
      case Motion::Backward:
        if (!rearBlocked()) left = right = -kReverse;
        break;
      case Motion::SpinLeft: left = -kSpin, right = kSpin; break;
      case Motion::SpinRight: left = kSpin, right = -kSpin; break;
      case Motion::TowardsLight: {  // phototaxis: steer by the light's bearing, as long as it is seen
        const double turn = bearing_ ? kSteerGain * *bearing_ : 0.0;
        left = kCruise - turn;
        right = kCruise + turn;
        break;
      }
    }
    sim_->setWheelSpeeds(left, right);
    const bool heldBack = motion_ == Motion::Backward && rearBlocked();
    if (heldBack && !wasHeldBack_) sim_->markEvent("rear.blocked");
    wasHeldBack_ = heldBack;
    sim_->setActiveState(motionName(motion_));
    sim_->step();
  }

  bool poll_cmd(robochart::Signal&) override {
    if (!commandPending_) return false;
    commandPending_ = false;
    sim_->markEvent("cmd");
    return true;
  }
  // Marks in the records only where a reading starts (the polls repeat every cycle).
  bool poll_found(robochart::Signal&) override {
    double sum = 0.0;
    for (double v : light_) sum += v;
    const bool found = sum >= kFoundLightSum;
    if (found && !wasFound_) sim_->markEvent("found");
    wasFound_ = found;
    return found;
  }
  bool poll_obstacle(ExplorationRobot_Loc& value) override {
    // Sensors 0-1 look ahead to the left, 6-7 ahead to the right (sim/epuck.h).
    const double leftSide = std::max(proximity_[0], proximity_[1]);
    const double rightSide = std::max(proximity_[6], proximity_[7]);
    const bool seen = std::max(leftSide, rightSide) >= kObstacleReading;
    if (seen && !sawObstacle_) sim_->markEvent(leftSide >= rightSide ? "obstacle.left" : "obstacle.right");
    sawObstacle_ = seen;
    if (!seen) return false;
    value = leftSide >= rightSide ? ExplorationRobot_Loc::left : ExplorationRobot_Loc::right;
    return true;
  }
  // In centimetres: the model compares two readings with the constant stuckDist, and constants
  // are given as integers (`--set`, the scenario's "constants").
  bool poll_odometer(double& value) override {
    value = std::round(sim_->odometry().distance * 1000.0) / 10.0;
    return true;
  }
  bool poll_turn(double& value) override {
    if (!bearing_) return false;
    value = *bearing_;
    return true;
  }
  void emit_flash(const robochart::Signal&) override {
    sim_->setLeds(0xFF);
    sim_->markEvent("flash");
  }
  void MoveForward() override { motion_ = Motion::Forward; }
  void Reverse() override { motion_ = Motion::Backward; }
  void MoveTowards(double) override { motion_ = Motion::TowardsLight; }
  void Stop() override { motion_ = Motion::Still; }
  void TurnLeft() override { motion_ = Motion::SpinLeft; }
  void TurnRight() override { motion_ = Motion::SpinRight; }

 private:
  // Sensors 3 and 4 look back, at 146 and 191 degrees from the heading (sim/epuck.h).
  bool rearBlocked() const { return std::max(proximity_[3], proximity_[4]) >= kRearObstacleReading; }

  std::unique_ptr<rc::sim::Simulation> sim_;
  std::string out_;
  rc::sim::epuck::SensorArray proximity_{};
  rc::sim::epuck::SensorArray light_{};
  std::optional<double> bearing_;
  bool commandPending_ = false;
  bool wasFound_ = false;
  bool sawObstacle_ = false;
  bool wasHeldBack_ = false;
  Motion motion_ = Motion::Still;
};

}  // namespace

RoboticPlatform& userPlatform() {
  static SimulatedEpuck platform;
  return platform;
}
