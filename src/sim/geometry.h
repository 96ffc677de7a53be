// Plain 2D geometry shared by the simulator: points and poses in metres and radians, in the
// arena frame (origin at the bottom-left corner, x to the right, y up, angles anticlockwise).
#pragma once

#include <cmath>
#include <numbers>

namespace rc::sim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // heading, radians, anticlockwise from +x
  Vec2 position() const { return {x, y}; }
};

inline double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Maps any angle to (-pi, pi] so differences of headings compare naturally.
inline double normalizeAngle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

}  // namespace rc::sim
