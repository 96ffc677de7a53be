// The platform as the hand-written and Boost.Statechart variants see it: the same calls as the
// generated RoboticPlatform (virtual, one per event and operation), and the counting platform
// the benchmark gives them.
#pragma once

#include <algorithm>
#include <cstdint>

#include "platform_core.h"

namespace rc::bench {

class MovementPlatform {
 public:
  virtual ~MovementPlatform() = default;
  virtual void Sense() = 0;
  virtual void Actuate() = 0;
  virtual bool poll_cmd() = 0;
  virtual bool poll_found() = 0;
  virtual bool poll_obstacle(Loc& side) = 0;
  virtual bool poll_odometer(double& distance) = 0;
  virtual bool poll_turn(double& angle) = 0;
  virtual void emit_flash() = 0;
  virtual void MoveForward() = 0;
  virtual void TurnLeft() = 0;
  virtual void TurnRight() = 0;
  virtual void Reverse() = 0;
  virtual void Stop() = 0;
  virtual void MoveTowards(double angle) = 0;
};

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

// A one-place input buffer (semantics.md §8): an event the machine is not ready for waits, and a
// newer one of the same event replaces it.
template <typename T>
struct Pending {
  bool full = false;
  T value{};
  void put(const T& v) {
    value = v;
    full = true;
  }
  bool take(T& out) {
    if (!full) return false;
    out = value;
    full = false;
    return true;
  }
};

// The model's constants, set by bench/CMakeLists.txt (the same values it gives `generate --set`).
struct MovementConstants {
  static constexpr std::uint64_t turningPeriod = RC_BENCH_TURNING_PERIOD;
  static constexpr std::uint64_t outPeriod = RC_BENCH_OUT_PERIOD;
  static constexpr std::uint64_t batteryLife = RC_BENCH_BATTERY_LIFE;
  static constexpr double stuckDist = RC_BENCH_STUCK_DIST;
  // Clocks saturate (the semantics' clock type is finite); past every constant compared with.
  static constexpr std::uint64_t clockCap = 1 + std::max({turningPeriod, outPeriod, batteryLife});
};

}  // namespace rc::bench
