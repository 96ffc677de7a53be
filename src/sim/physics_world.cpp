#include "sim/physics_world.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <box2d/box2d.h>

#include "sim/world_scale.h"

namespace rc::sim {

namespace {

// Fixture tags (b2FixtureUserData::pointer): what a ray or contact touched.
constexpr std::uintptr_t kWallTag = 1;
constexpr std::uintptr_t kObstacleTag = 2;
constexpr std::uintptr_t kFirstRobotTag = 16;  // robot i has tag kFirstRobotTag + i

constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

bool isRobotTag(std::uintptr_t tag) { return tag >= kFirstRobotTag; }

// Counts the contacts each robot begins, and classifies them: head-on when the robot was
// driving forward into what it touched (R3 asks that it turns or reverses instead).
class ContactCounter final : public b2ContactListener {
 public:
  struct RobotContacts {
    const b2Body* body = nullptr;
    double commandedForward = 0.0;  // m/s, as last set
    int begun = 0;
    int headOn = 0;
  };
  std::vector<RobotContacts> robots;

  void BeginContact(b2Contact* contact) override {
    b2WorldManifold manifold;
    contact->GetWorldManifold(&manifold);  // normal from fixture A towards fixture B
    const b2Vec2 normal = manifold.normal;
    count(contact->GetFixtureA()->GetUserData().pointer, normal);
    count(contact->GetFixtureB()->GetUserData().pointer, -normal);
  }

 private:
  void count(std::uintptr_t tag, b2Vec2 towardsOther) {
    if (!isRobotTag(tag)) return;
    RobotContacts& robot = robots[tag - kFirstRobotTag];
    ++robot.begun;
    if (robot.commandedForward <= 0.0 || towardsOther.LengthSquared() <= 0.0f) return;
    const float heading = robot.body->GetAngle();
    const double cosine = (towardsOther.x * std::cos(heading) + towardsOther.y * std::sin(heading)) /
                          towardsOther.Length();
    if (cosine >= std::cos(PhysicsWorld::kHeadOnHalfAngle)) ++robot.headOn;
  }
};

class NearestHit final : public b2RayCastCallback {
 public:
  explicit NearestHit(std::optional<std::uintptr_t> ignored) : ignored_(ignored) {}
  std::optional<float> fraction;

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float hitFraction) override {
    const std::uintptr_t tag = fixture->GetUserData().pointer;
    if (ignored_ && tag == *ignored_) return -1.0f;          // own body: look through it
    fraction = hitFraction;
    return hitFraction;  // clip the ray so later reports are nearer
  }

 private:
  std::optional<std::uintptr_t> ignored_;
};

}  // namespace

struct PhysicsWorld::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};  // seen from above: no gravity in the plane
  ContactCounter contacts;
  std::vector<b2Body*> robots;
};

PhysicsWorld::PhysicsWorld(const Arena& arena) : impl_(std::make_unique<Impl>()) {
  impl_->world.SetContactListener(&impl_->contacts);

  b2BodyDef wallsDef;
  b2Body* walls = impl_->world.CreateBody(&wallsDef);
  // Box2D 2.4 chain edges are one-sided: they collide with what is on their right-hand side.
  // Clockwise order puts the right-hand side inside the arena, where the robots are.
  const b2Vec2 corners[4] = {b2Vec2(0.0f, 0.0f), b2Vec2(0.0f, toBox2d(arena.height)),
                             b2Vec2(toBox2d(arena.width), toBox2d(arena.height)),
                             b2Vec2(toBox2d(arena.width), 0.0f)};
  b2ChainShape loop;
  loop.CreateLoop(corners, 4);
  b2FixtureDef wallFixture;
  wallFixture.shape = &loop;
  wallFixture.friction = 0.7f;
  wallFixture.userData.pointer = kWallTag;
  walls->CreateFixture(&wallFixture);

  for (const Obstacle& obstacle : arena.obstacles) {
    b2BodyDef def;
    def.position.Set(toBox2d(obstacle.centre.x), toBox2d(obstacle.centre.y));
    def.angle = static_cast<float>(obstacle.angle);
    b2Body* body = impl_->world.CreateBody(&def);
    b2FixtureDef fixture;
    fixture.friction = 0.7f;
    fixture.userData.pointer = kObstacleTag;
    b2PolygonShape box;
    b2CircleShape disc;
    if (obstacle.shape == Obstacle::Shape::rectangle) {
      box.SetAsBox(toBox2d(obstacle.width / 2.0), toBox2d(obstacle.height / 2.0));
      fixture.shape = &box;
    } else {
      disc.m_radius = toBox2d(obstacle.radius);
      fixture.shape = &disc;
    }
    body->CreateFixture(&fixture);
  }
}

PhysicsWorld::~PhysicsWorld() = default;

std::size_t PhysicsWorld::addRobot(const Pose& start, double radius) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(toBox2d(start.x), toBox2d(start.y));
  def.angle = static_cast<float>(start.theta);
  def.bullet = false;
  def.allowSleep = false;  // velocities are set every step; sleeping would ignore them
  b2Body* body = impl_->world.CreateBody(&def);
  b2CircleShape disc;
  disc.m_radius = toBox2d(radius);
  b2FixtureDef fixture;
  fixture.shape = &disc;
  // 0.4 kg like the ARGoS model; density is per square Box2D unit.
  const double area = std::numbers::pi * disc.m_radius * disc.m_radius;
  fixture.density = static_cast<float>(0.4 / area);
  fixture.friction = 0.7f;
  fixture.restitution = 0.0f;
  fixture.userData.pointer = kFirstRobotTag + impl_->robots.size();
  body->CreateFixture(&fixture);
  impl_->robots.push_back(body);
  impl_->contacts.robots.push_back({body, 0.0, 0, 0});
  return impl_->robots.size() - 1;
}

std::size_t PhysicsWorld::robotCount() const { return impl_->robots.size(); }

void PhysicsWorld::setRobotVelocity(std::size_t robot, double forward, double turnRate) {
  b2Body* body = impl_->robots.at(robot);
  const float heading = body->GetAngle();
  const float speed = toBox2d(forward);
  body->SetLinearVelocity(b2Vec2(speed * std::cos(heading), speed * std::sin(heading)));
  body->SetAngularVelocity(static_cast<float>(turnRate));
  impl_->contacts.robots.at(robot).commandedForward = forward;
}

void PhysicsWorld::step(double seconds) {
  impl_->world.Step(static_cast<float>(seconds), kVelocityIterations, kPositionIterations);
}

Pose PhysicsWorld::robotPose(std::size_t robot) const {
  const b2Body* body = impl_->robots.at(robot);
  const b2Vec2 position = body->GetPosition();
  return {fromBox2d(position.x), fromBox2d(position.y), static_cast<double>(body->GetAngle())};
}

int PhysicsWorld::robotContactsBegun(std::size_t robot) const { return impl_->contacts.robots.at(robot).begun; }

int PhysicsWorld::robotHeadOnContactsBegun(std::size_t robot) const {
  return impl_->contacts.robots.at(robot).headOn;
}

std::optional<double> PhysicsWorld::castRay(Vec2 from, Vec2 to, std::optional<std::size_t> ignoreRobot) const {
  const b2Vec2 start(toBox2d(from.x), toBox2d(from.y));
  const b2Vec2 end(toBox2d(to.x), toBox2d(to.y));
  if ((end - start).LengthSquared() <= 0.0f) return std::nullopt;
  std::optional<std::uintptr_t> ignored;
  if (ignoreRobot) ignored = kFirstRobotTag + *ignoreRobot;
  NearestHit hit(ignored);
  impl_->world.RayCast(&hit, start, end);
  if (!hit.fraction) return std::nullopt;
  return static_cast<double>(*hit.fraction) * distance(from, to);
}

}  // namespace rc::sim
