// Movement as `robochart generate` writes it (the module VCModule, generated into the build
// folder by bench/CMakeLists.txt), driven through a counting RoboticPlatform.
#include "module.h"
#include "movement_variants.h"
#include "platform_core.h"

namespace rc::bench {
namespace {

class GeneratedCountingPlatform final : public RoboticPlatform {
 public:
  explicit GeneratedCountingPlatform(PlatformCore& core) : core_(core) {}
  void Sense() override { core_.sense(); }
  void Actuate() override { core_.actuate(); }
  bool poll_cmd(robochart::Signal&) override { return core_.pollCmd(); }
  bool poll_found(robochart::Signal&) override { return core_.pollFound(); }
  bool poll_obstacle(ExplorationRobot_Loc& value) override {
    Loc side;
    if (!core_.pollObstacle(side)) return false;
    value = static_cast<ExplorationRobot_Loc>(side);  // both follow the model's literal order
    return true;
  }
  bool poll_odometer(double& value) override { return core_.pollOdometer(value); }
  bool poll_turn(double& value) override { return core_.pollTurn(value); }
  void emit_flash(const robochart::Signal&) override { core_.operation(Operation::Flash); }
  void MoveForward() override { core_.operation(Operation::MoveForward); }
  void Reverse() override { core_.operation(Operation::Reverse); }
  void MoveTowards(double angle) override { core_.operation(Operation::MoveTowards, angle); }
  void Stop() override { core_.operation(Operation::Stop); }
  void TurnLeft() override { core_.operation(Operation::TurnLeft); }
  void TurnRight() override { core_.operation(Operation::TurnRight); }

 private:
  PlatformCore& core_;
};

class CountingReporter final : public robochart::Reporter {
 public:
  explicit CountingReporter(PlatformCore& core) : core_(core) {}
  void report(const char*, const char*, const char*) override { core_.report(); }

 private:
  PlatformCore& core_;
};

// The generated Module under the names runMission expects; execute's step bound as in main.cpp.
class GeneratedMovement {
 public:
  GeneratedMovement(RoboticPlatform& platform, robochart::TraceRecorder& trace, robochart::Reporter& reporter)
      : module_(platform, trace, reporter) {}
  void start() { module_.start(); }
  void sense() { module_.sense(); }
  bool execute() { return module_.execute(100000); }
  void actuate() { module_.actuate(); }
  void tock() { module_.tock(); }
  bool terminated() const { return module_.terminated(); }

 private:
  Module module_;
};

}  // namespace

CallLog runGenerated(const std::vector<Mission>& missions) {
  CallLog log;
  PlatformCore core(log);
  GeneratedCountingPlatform platform(core);
  CountingReporter reporter(core);
  robochart::TraceRecorder trace;  // not opened: records nothing, as a deployed program without --trace
  for (const Mission& mission : missions) {
    GeneratedMovement machine(platform, trace, reporter);
    runMission(machine, mission, core);
  }
  return log;
}

}  // namespace rc::bench
