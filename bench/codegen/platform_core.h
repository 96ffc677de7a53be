// The no-op platform behind all three variants: it reports this cycle's input (each event once
// per cycle, the odometer at every poll unless it is unreadable this cycle) and logs every call. The variants reach it through their
// own platform interface (virtual calls, as a real platform would be), which forwards here.
#pragma once

#include "call_log.h"
#include "movement_inputs.h"

namespace rc::bench {

class PlatformCore {
 public:
  explicit PlatformCore(CallLog& log) : log_(log) {}

  void beginCycle(const CycleInput& input) {
    in_ = &input;
    ++log_.cycles;
    cmdGiven_ = foundGiven_ = obstacleGiven_ = turnGiven_ = false;
  }

  void sense() { ++log_.senses; }
  void actuate() { ++log_.actuates; }

  bool pollCmd() { return give(in_->cmd, cmdGiven_); }
  bool pollFound() { return give(in_->found, foundGiven_); }
  bool pollObstacle(Loc& side) {
    side = in_->obstacleSide;
    return give(in_->obstacle, obstacleGiven_);
  }
  bool pollTurn(double& angle) {
    angle = in_->turnAngle;
    return give(in_->turn, turnGiven_);
  }
  bool pollOdometer(double& distance) {
    ++log_.polls;
    distance = in_->odometer;
    return in_->odometerReadable;
  }

  void operation(Operation op, double argument = 0.0) { logOperation(log_, op, argument); }
  void terminated() {
    ++log_.terminations;
    log_.mix(log_.cycles);
  }
  void report() { ++log_.reports; }

 private:
  bool give(bool happened, bool& given) {
    ++log_.polls;
    if (!happened || given) return false;
    given = true;
    return true;
  }

  CallLog& log_;
  const CycleInput* in_ = nullptr;
  bool cmdGiven_ = false, foundGiven_ = false, obstacleGiven_ = false, turnGiven_ = false;
};

// One mission through any variant, in the loop of the generated main program: Sense, Execute,
// Actuate, stop when terminated, otherwise tock.
template <typename Machine>
void runMission(Machine& machine, const Mission& mission, PlatformCore& core) {
  machine.start();
  for (const CycleInput& input : mission) {
    core.beginCycle(input);
    machine.sense();
    if (!machine.execute()) {
      core.report();
      return;
    }
    machine.actuate();
    if (machine.terminated()) {
      core.terminated();
      return;
    }
    machine.tock();
  }
}

}  // namespace rc::bench
