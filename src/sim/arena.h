// The arena: a walled rectangle (1.5 m × 1.5 m by default) with static obstacles and light
// sources, in metres with the origin at the bottom-left corner.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/geometry.h"

namespace rc::sim {

struct Obstacle {
  enum class Shape { rectangle, circle };
  Shape shape = Shape::rectangle;
  Vec2 centre;
  double width = 0.0;   // rectangle only
  double height = 0.0;  // rectangle only
  double angle = 0.0;   // rectangle only, radians
  double radius = 0.0;  // circle only
  bool placedAtRandom = false;

  // Radius of a circle around the centre that contains the whole obstacle.
  double boundingRadius() const;
  // Distance from point to the obstacle's boundary (0 when the point is inside).
  double distanceTo(Vec2 point) const;
};

struct LightSource {
  Vec2 position;
  double intensity = 1.0;
};

struct Arena {
  double width = 1.5;
  double height = 1.5;
  std::vector<Obstacle> obstacles;
  std::vector<LightSource> lights;

  Vec2 centre() const { return {width / 2.0, height / 2.0}; }
};

// Defaults of the paper's experiment: the robot in the centre facing +x, one light 10 cm from
// the top-right corner standing for the charging station.
Pose defaultRobotStart(const Arena& arena);
LightSource defaultStationLight(const Arena& arena);

struct RandomObstacleRequest {
  int count = 0;
  std::uint64_t seed = 0;
  // Free space kept around the robot's start and every light, beyond the obstacle itself.
  double startClearance = 0.15;
  double lightClearance = 0.15;
};

// Adds up to request.count obstacles (a mix of boxes 5–20 cm a side at any angle and discs
// 3–10 cm in radius) that overlap neither each other, the walls, the start clearance nor any
// light's clearance. Returns how many were placed (fewer only in a crowded arena).
int placeRandomObstacles(Arena& arena, const Pose& robotStart, const RandomObstacleRequest& request);

}  // namespace rc::sim
