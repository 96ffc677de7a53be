// Random numbers that are identical on every platform for a given seed. std::mt19937_64's
// output sequence is fixed by the standard, but the std::*_distribution adaptors are not, so
// the conversions to doubles and bounded integers are written here.
#pragma once

#include <cstdint>
#include <random>

namespace rc::sim {

class DeterministicRandom {
 public:
  explicit DeterministicRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1): the top 53 bits of one engine output, scaled exactly.
  double uniform01();
  // Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform01(); }
  // Uniform integer in [low, high], by rejection so no value is favoured.
  std::int64_t uniformInt(std::int64_t low, std::int64_t high);

 private:
  std::mt19937_64 engine_;
};

}  // namespace rc::sim
