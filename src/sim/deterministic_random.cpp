#include "sim/deterministic_random.h"

namespace rc::sim {

double DeterministicRandom::uniform01() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

std::int64_t DeterministicRandom::uniformInt(std::int64_t low, std::int64_t high) {
  if (high <= low) return low;
  const std::uint64_t span = static_cast<std::uint64_t>(high - low) + 1;
  if (span == 0) return static_cast<std::int64_t>(engine_());  // the full 64-bit range
  // Reject the top partial block so each residue is equally likely.
  const std::uint64_t limit = UINT64_MAX - (UINT64_MAX % span + 1) % span;
  std::uint64_t value = engine_();
  while (value > limit) value = engine_();
  return low + static_cast<std::int64_t>(value % span);
}

}  // namespace rc::sim
