// Random obstacle placement: reproducible from the seed and clear of the start and the light.
#include <gtest/gtest.h>

#include "sim/arena.h"
#include "sim/deterministic_random.h"
#include "sim/scenario.h"

namespace rc::sim {
namespace {

TEST(DeterministicRandom, SameSeedSameSequenceInRange) {
  DeterministicRandom a(123);
  DeterministicRandom b(123);
  DeterministicRandom c(124);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform(-2.0, 3.0);
    EXPECT_EQ(x, b.uniform(-2.0, 3.0));
    EXPECT_GE(x, -2.0);
    EXPECT_LT(x, 3.0);
    differs = differs || x != c.uniform(-2.0, 3.0);
    const std::int64_t k = a.uniformInt(1, 6);
    EXPECT_EQ(k, b.uniformInt(1, 6));
    c.uniformInt(1, 6);
    EXPECT_GE(k, 1);
    EXPECT_LE(k, 6);
  }
  EXPECT_TRUE(differs);
}

TEST(DeterministicRandom, FirstValueIsPinned) {
  // mt19937_64's output is fixed by the standard (its default-seed 10000th value is
  // 9981545732273789042); the first output for seed 5489 is 14514284786278117030, whose top
  // 53 bits scaled by 2^-53 give this double on every platform.
  DeterministicRandom random(5489);
  EXPECT_EQ(random.uniform01(), static_cast<double>(14514284786278117030ull >> 11) * 0x1.0p-53);
}

TEST(RandomObstacles, NeverOverlapStartLightWallsOrEachOther) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Scenario scenario = defaultScenario();
    RandomObstacleRequest request;
    request.count = 15;
    request.seed = seed;
    const int placed = placeRandomObstacles(scenario.arena, scenario.robotStart, request);
    EXPECT_EQ(placed, 15) << "seed " << seed;
    const auto& obstacles = scenario.arena.obstacles;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const Obstacle& o = obstacles[i];
      const double reach = o.boundingRadius();
      EXPECT_GE(distance(o.centre, scenario.robotStart.position()), reach + request.startClearance);
      for (const LightSource& light : scenario.arena.lights)
        EXPECT_GE(distance(o.centre, light.position), reach + request.lightClearance);
      EXPECT_GE(o.centre.x - reach, 0.0);
      EXPECT_LE(o.centre.x + reach, scenario.arena.width);
      EXPECT_GE(o.centre.y - reach, 0.0);
      EXPECT_LE(o.centre.y + reach, scenario.arena.height);
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE(distance(o.centre, obstacles[j].centre), reach + obstacles[j].boundingRadius());
    }
  }
}

TEST(RandomObstacles, SameSeedSamePlacementOtherSeedOther) {
  auto place = [](std::uint64_t seed) {
    Scenario scenario = defaultScenario();
    placeRandomObstacles(scenario.arena, scenario.robotStart, {6, seed, 0.15, 0.15});
    return scenario.arena.obstacles;
  };
  const auto first = place(3);
  const auto again = place(3);
  const auto other = place(4);
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].centre.x, again[i].centre.x);
    EXPECT_EQ(first[i].centre.y, again[i].centre.y);
    EXPECT_EQ(first[i].boundingRadius(), again[i].boundingRadius());
  }
  EXPECT_NE(first[0].centre.x, other[0].centre.x);
}

TEST(RandomObstacles, CrowdedArenaPlacesFewerWithoutLooping) {
  Scenario scenario = defaultScenario();
  const int placed = placeRandomObstacles(scenario.arena, scenario.robotStart, {500, 1, 0.15, 0.15});
  EXPECT_LT(placed, 500);
  EXPECT_GT(placed, 20);
}

}  // namespace
}  // namespace rc::sim
