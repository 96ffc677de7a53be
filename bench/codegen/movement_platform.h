// The platform as the hand-written and Boost.Statechart variants see it: the same calls as the
// generated RoboticPlatform (virtual, one per event and operation), and the counting platform
// the benchmark gives them.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>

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

// The benchmark's counting platform behind that interface (counting_platform.cpp). It is made in
// its own file, as a deployed controller's platform (its drivers) is: no variant's compiler sees
// the platform's code, so none can inline it into its loop or merge its counters across calls
// (the generated program could not anyway: it picks its platform, scripted or the user's, at run time).
std::unique_ptr<MovementPlatform> makeCountingPlatform(PlatformCore& core);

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
