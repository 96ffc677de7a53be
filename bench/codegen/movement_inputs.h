// The input the three Movement variants are driven with: missions of seeded random control
// cycles (obstacles, odometer readings, turn angles, found), each ending with `cmd`, which
// terminates the machine. Every variant sees exactly this sequence.
#pragma once

#include <cstdint>
#include <vector>

namespace rc::bench {

enum class Loc : std::uint8_t { left, right, no };  // the order of the model's enumeration

// What the platform reports in one control cycle.
struct CycleInput {
  bool obstacle = false;
  Loc obstacleSide = Loc::left;
  double odometer = 0.0;  // this cycle's cumulative distance
  bool odometerReadable = true;  // a sensor, read any number of times in a cycle, except when false
  bool turn = false;
  double turnAngle = 0.0;
  bool found = false;
  bool cmd = false;
};

using Mission = std::vector<CycleInput>;

inline constexpr std::uint64_t kInputSeed = 20261213;

// Deterministic for a seed: 16 missions of 400 to 1,199 cycles.
std::vector<Mission> makeMissions(std::uint64_t seed);

}  // namespace rc::bench
