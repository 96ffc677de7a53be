#include "sim/arena.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/deterministic_random.h"

namespace rc::sim {

double Obstacle::boundingRadius() const {
  if (shape == Shape::circle) return radius;
  return std::hypot(width, height) / 2.0;
}

double Obstacle::distanceTo(Vec2 point) const {
  const double dx = point.x - centre.x;
  const double dy = point.y - centre.y;
  if (shape == Shape::circle) return std::max(0.0, std::hypot(dx, dy) - radius);
  // Into the rectangle's own frame, then the distance to an axis-aligned box.
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double along = std::fabs(c * dx + s * dy) - width / 2.0;
  const double across = std::fabs(-s * dx + c * dy) - height / 2.0;
  return std::hypot(std::max(along, 0.0), std::max(across, 0.0));
}

Pose defaultRobotStart(const Arena& arena) {
  const Vec2 centre = arena.centre();
  return {centre.x, centre.y, 0.0};
}

LightSource defaultStationLight(const Arena& arena) {
  return {{arena.width - 0.1, arena.height - 0.1}, 1.0};
}

namespace {

// Conservative test on bounding circles: cheap, and leaves the robot room to pass anyway.
bool fitsFreeSpace(const Arena& arena, const Pose& start, const RandomObstacleRequest& request,
                   const Obstacle& candidate) {
  const double reach = candidate.boundingRadius();
  const Vec2 c = candidate.centre;
  if (c.x - reach < 0.0 || c.y - reach < 0.0 || c.x + reach > arena.width || c.y + reach > arena.height)
    return false;
  if (distance(c, start.position()) < reach + request.startClearance) return false;
  for (const LightSource& light : arena.lights)
    if (distance(c, light.position) < reach + request.lightClearance) return false;
  for (const Obstacle& other : arena.obstacles)
    if (distance(c, other.centre) < reach + other.boundingRadius()) return false;
  return true;
}

}  // namespace

int placeRandomObstacles(Arena& arena, const Pose& robotStart, const RandomObstacleRequest& request) {
  DeterministicRandom random(request.seed);
  constexpr int kAttemptsPerObstacle = 1000;
  int placed = 0;
  for (int i = 0; i < request.count; ++i) {
    for (int attempt = 0; attempt < kAttemptsPerObstacle; ++attempt) {
      Obstacle candidate;
      candidate.placedAtRandom = true;
      if (random.uniform01() < 0.5) {
        candidate.shape = Obstacle::Shape::rectangle;
        candidate.width = random.uniform(0.05, 0.20);
        candidate.height = random.uniform(0.05, 0.20);
        candidate.angle = random.uniform(0.0, std::numbers::pi);
      } else {
        candidate.shape = Obstacle::Shape::circle;
        candidate.radius = random.uniform(0.03, 0.10);
      }
      candidate.centre = {random.uniform(0.0, arena.width), random.uniform(0.0, arena.height)};
      if (fitsFreeSpace(arena, robotStart, request, candidate)) {
        arena.obstacles.push_back(candidate);
        ++placed;
        break;
      }
    }
  }
  return placed;
}

}  // namespace rc::sim
