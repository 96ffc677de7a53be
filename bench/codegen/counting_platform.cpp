// The counting platform of the hand-written, Boost.Statechart and platform-only variants, in its own
// file (movement_platform.h says why).
#include "movement_platform.h"

namespace rc::bench {
namespace {

class CountingPlatform final : public MovementPlatform {
 public:
  explicit CountingPlatform(PlatformCore& core) : core_(core) {}
  void Sense() override { core_.sense(); }
  void Actuate() override { core_.actuate(); }
  bool poll_cmd() override { return core_.pollCmd(); }
  bool poll_found() override { return core_.pollFound(); }
  bool poll_obstacle(Loc& side) override { return core_.pollObstacle(side); }
  bool poll_odometer(double& distance) override { return core_.pollOdometer(distance); }
  bool poll_turn(double& angle) override { return core_.pollTurn(angle); }
  void emit_flash() override { core_.operation(Operation::Flash); }
  void MoveForward() override { core_.operation(Operation::MoveForward); }
  void TurnLeft() override { core_.operation(Operation::TurnLeft); }
  void TurnRight() override { core_.operation(Operation::TurnRight); }
  void Reverse() override { core_.operation(Operation::Reverse); }
  void Stop() override { core_.operation(Operation::Stop); }
  void MoveTowards(double angle) override { core_.operation(Operation::MoveTowards, angle); }

 private:
  PlatformCore& core_;
};

}  // namespace

std::unique_ptr<MovementPlatform> makeCountingPlatform(PlatformCore& core) { return std::make_unique<CountingPlatform>(core); }

}  // namespace rc::bench
