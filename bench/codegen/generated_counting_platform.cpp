// The counting platform behind the generated RoboticPlatform (the module's platform.h), in its own
// file as the other variants' is (movement_platform.h says why).
#include <memory>

#include "platform.h"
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

}  // namespace

std::unique_ptr<RoboticPlatform> makeGeneratedCountingPlatform(PlatformCore& core) {
  return std::make_unique<GeneratedCountingPlatform>(core);
}

}  // namespace rc::bench
