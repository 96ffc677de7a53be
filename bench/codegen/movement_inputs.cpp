#include "movement_inputs.h"

namespace rc::bench {
namespace {

// splitmix64: small, fast and the same on every platform (std distributions are not).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n).
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  bool chance(std::uint64_t percent) { return below(100) < percent; }

 private:
  std::uint64_t state_;
};

}  // namespace

std::vector<Mission> makeMissions(std::uint64_t seed) {
  Random random(seed);
  std::vector<Mission> missions(16);
  for (Mission& mission : missions) {
    const std::uint64_t cycles = 400 + random.below(800);
    double odometer = 0.0;
    for (std::uint64_t c = 0; c < cycles; ++c) {
      CycleInput in;
      // Distances in 1/64 steps, so every reading is an exact double; up to 0.5 per cycle makes
      // both "moved far enough" (s4) and "stuck" (s5) happen.
      odometer += static_cast<double>(random.below(33)) / 64.0;
      in.odometer = odometer;
      // Now and then no reading: an entry `odometer ? d <{ 0 }` then takes the last reading still
      // waiting in its buffer or, when there is none, waits and misses its deadline.
      in.odometerReadable = !random.chance(3);
      if (random.chance(15)) {
        in.obstacle = true;
        const std::uint64_t side = random.below(20);
        in.obstacleSide = side < 9 ? Loc::left : side < 18 ? Loc::right : Loc::no;
      }
      if (random.chance(10)) {
        in.turn = true;
        in.turnAngle = static_cast<double>(random.below(720)) / 2.0 - 180.0;
      }
      // The charging station is found near the end only: `found` waits in its buffer until the
      // robot moves towards the goal, so an early one would end the exploration at once.
      in.found = c + 100 >= cycles && random.chance(3);
      in.cmd = c + 1 == cycles;
      mission.push_back(in);
    }
  }
  return missions;
}

}  // namespace rc::bench
