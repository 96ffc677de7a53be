// The Box2D side of the simulator, hidden behind metres and radians (see world_scale.h for
// the 10 cm unit). Walls, obstacles and robots are bodies; robots are driven by setting their
// velocities each physics step; contacts are counted per robot.
#pragma once

#include <cstddef>
#include <memory>
#include <numbers>
#include <optional>

#include "sim/arena.h"
#include "sim/geometry.h"

namespace rc::sim {

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const Arena& arena);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  std::size_t addRobot(const Pose& start, double radius);
  std::size_t robotCount() const;

  // Velocities in the arena frame's terms: forward speed (m/s) along the current heading and
  // turn rate (rad/s). They hold until set again; contacts may reduce what is achieved.
  void setRobotVelocity(std::size_t robot, double forward, double turnRate);
  void step(double seconds);
  Pose robotPose(std::size_t robot) const;
  // Contacts the robot has begun with walls, obstacles or other robots since the start.
  int robotContactsBegun(std::size_t robot) const;
  // Of those, the head-on ones: begun while the robot was commanded forward with the contact
  // normal (from the robot towards what it touched) within kHeadOnHalfAngle of its heading.
  // The others are glancing or side contacts, or contacts while reversing or turning on the spot.
  int robotHeadOnContactsBegun(std::size_t robot) const;
  static constexpr double kHeadOnHalfAngle = std::numbers::pi / 6.0;  // 30 degrees

  // Distance (m) from `from` to the first hit on the segment to `to` — walls, obstacles and
  // robots — ignoring the given robot's own body; nullopt when the segment is clear.
  std::optional<double> castRay(Vec2 from, Vec2 to, std::optional<std::size_t> ignoreRobot) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rc::sim
