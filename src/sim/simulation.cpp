#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "sim/sensor_models.h"

namespace rc::sim {

struct Simulation::RobotState {
  Pose start;
  double leftSpeed = 0.0;
  double rightSpeed = 0.0;
  std::uint8_t leds = 0;
  Odometry odometry;
  std::string activeState;
  std::vector<std::string> events;
  std::vector<CycleRecord> records;
  int contactsAtCycleStart = 0;
  int headOnAtCycleStart = 0;
  int sensedCycle = -1;  // cycle of the cached readings below
  epuck::SensorArray proximity{};
  epuck::SensorArray light{};
};

namespace {

// Noise gets its own stream, derived from the scenario seed, so switching noise on does not
// move randomly placed obstacles (they use the obstacle seed).
constexpr std::uint64_t kNoiseStream = 0x9E3779B97F4A7C15ull;

// How far short of a light its occlusion ray stops (m).
constexpr double kLightMountClearance = 0.001;

Vec2 sensorPosition(const Pose& pose, double axis) {
  return {pose.x + epuck::kSensorRingRadius * std::cos(axis), pose.y + epuck::kSensorRingRadius * std::sin(axis)};
}

}  // namespace

Simulation::Simulation(Scenario scenario)
    : scenario_(std::move(scenario)),
      world_(scenario_.arena),
      noiseRandom_(scenario_.seed ^ kNoiseStream),
      progress_(ProgressReport::fromEnvironment()) {
  addRobot(scenario_.robotStart);
}

Simulation::~Simulation() = default;

std::size_t Simulation::addRobot(const Pose& start) {
  auto robot = std::make_unique<RobotState>();
  robot->start = start;
  robot->start.theta = normalizeAngle(start.theta);
  robots_.push_back(std::move(robot));
  // Readings already taken this cycle did not see the new robot.
  for (const auto& other : robots_) other->sensedCycle = -1;
  return world_.addRobot(start, epuck::kBodyRadius);
}

double Simulation::noise(double amplitude) {
  if (!scenario_.noise.enabled || amplitude <= 0.0) return 0.0;
  return noiseRandom_.uniform(-amplitude, amplitude);
}

void Simulation::senseIfStale(RobotState& robot, std::size_t index) {
  if (robot.sensedCycle == cycle_) return;
  robot.sensedCycle = cycle_;
  const Pose here = world_.robotPose(index);

  for (std::size_t i = 0; i < epuck::kSensorCount; ++i) {
    const double axis = here.theta + epuck::sensorAngle(i);
    const Vec2 from = sensorPosition(here, axis);
    const Vec2 to{from.x + epuck::kProximityRange * std::cos(axis), from.y + epuck::kProximityRange * std::sin(axis)};
    const std::optional<double> hit = world_.castRay(from, to, index);
    const double reading = hit ? proximityResponse(*hit) : 0.0;
    robot.proximity[i] = std::clamp(reading + noise(scenario_.noise.proximity), 0.0, 1.0);
  }

  // One occlusion ray per light, from the robot's centre: a light behind an obstacle, a wall
  // or another robot is dark to every sensor. The ray stops just short of the light, so a light
  // mounted on a wall or an obstacle's face is not hidden by the surface it sits on.
  std::vector<bool> visible;
  visible.reserve(arena().lights.size());
  for (const LightSource& source : arena().lights) {
    const Vec2 centre = here.position();
    const double length = distance(centre, source.position);
    if (length <= kLightMountClearance) {
      visible.push_back(true);
      continue;
    }
    const double reach = (length - kLightMountClearance) / length;
    const Vec2 end{centre.x + (source.position.x - centre.x) * reach, centre.y + (source.position.y - centre.y) * reach};
    visible.push_back(!world_.castRay(centre, end, index));
  }

  for (std::size_t i = 0; i < epuck::kSensorCount; ++i) {
    const double axis = here.theta + epuck::sensorAngle(i);
    const Vec2 at = sensorPosition(here, axis);
    double sum = 0.0;
    for (std::size_t l = 0; l < arena().lights.size(); ++l) {
      if (!visible[l]) continue;
      const LightSource& source = arena().lights[l];
      const double offset = std::atan2(source.position.y - at.y, source.position.x - at.x) - axis;
      sum += lightContribution(distance(at, source.position), source.intensity, offset);
    }
    robot.light[i] = std::clamp(std::clamp(sum, 0.0, 1.0) + noise(scenario_.noise.light), 0.0, 1.0);
  }
}

epuck::SensorArray Simulation::proximity(std::size_t robot) {
  RobotState& state = *robots_.at(robot);
  senseIfStale(state, robot);
  return state.proximity;
}

epuck::SensorArray Simulation::light(std::size_t robot) {
  RobotState& state = *robots_.at(robot);
  senseIfStale(state, robot);
  return state.light;
}

std::optional<double> Simulation::lightBearing(std::size_t robot) {
  const epuck::SensorArray readings = light(robot);
  double x = 0.0;
  double y = 0.0;
  for (std::size_t i = 0; i < epuck::kSensorCount; ++i) {
    x += readings[i] * std::cos(epuck::sensorAngle(i));
    y += readings[i] * std::sin(epuck::sensorAngle(i));
  }
  if (x == 0.0 && y == 0.0) return std::nullopt;
  return normalizeAngle(std::atan2(y, x));
}

Odometry Simulation::odometry(std::size_t robot) const { return robots_.at(robot)->odometry; }

Pose Simulation::pose(std::size_t robot) const {
  Pose here = world_.robotPose(robot);
  here.theta = normalizeAngle(here.theta);
  return here;
}

Pose Simulation::startPose(std::size_t robot) const { return robots_.at(robot)->start; }

void Simulation::setWheelSpeeds(double left, double right, std::size_t robot) {
  RobotState& state = *robots_.at(robot);
  const auto limit = [](double speed) {
    if (std::isnan(speed)) return 0.0;
    return std::clamp(speed, -epuck::kMaxWheelSpeed, epuck::kMaxWheelSpeed);
  };
  state.leftSpeed = limit(left);
  state.rightSpeed = limit(right);
}

double Simulation::leftWheelSpeed(std::size_t robot) const { return robots_.at(robot)->leftSpeed; }
double Simulation::rightWheelSpeed(std::size_t robot) const { return robots_.at(robot)->rightSpeed; }

void Simulation::setLeds(std::uint8_t ring, std::size_t robot) { robots_.at(robot)->leds = ring; }

void Simulation::setActiveState(std::string state, std::size_t robot) {
  robots_.at(robot)->activeState = std::move(state);
}

void Simulation::markEvent(std::string event, std::size_t robot) {
  robots_.at(robot)->events.push_back(std::move(event));
}

std::vector<ScheduledInput> Simulation::inputsDue() const {
  std::vector<ScheduledInput> due;
  for (const ScheduledInput& input : scenario_.inputs)
    if (input.cycle == cycle_) due.push_back(input);
  return due;
}

void Simulation::step() {
  const double dt = scenario_.cycleSeconds / scenario_.substeps;
  std::vector<Pose> before(robots_.size());
  for (int sub = 0; sub < scenario_.substeps; ++sub) {
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      const RobotState& state = *robots_[r];
      before[r] = world_.robotPose(r);
      world_.setRobotVelocity(r, (state.leftSpeed + state.rightSpeed) / 2.0,
                              (state.rightSpeed - state.leftSpeed) / epuck::kInterWheelDistance);
    }
    world_.step(dt);
    // Odometry from the motion actually achieved, so a robot pushing against a wall sees its
    // odometer stall (what the model's stuck test relies on).
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      const Pose after = world_.robotPose(r);
      const double dx = after.x - before[r].x;
      const double dy = after.y - before[r].y;
      const double turned = after.theta - before[r].theta;
      const double meanHeading = before[r].theta + turned / 2.0;
      const double forward = dx * std::cos(meanHeading) + dy * std::sin(meanHeading);
      Odometry& odometry = robots_[r]->odometry;
      odometry.left += forward - turned * epuck::kInterWheelDistance / 2.0;
      odometry.right += forward + turned * epuck::kInterWheelDistance / 2.0;
      odometry.distance += std::hypot(dx, dy);
    }
  }

  for (std::size_t r = 0; r < robots_.size(); ++r) {
    RobotState& state = *robots_[r];
    CycleRecord record;
    record.cycle = cycle_;
    record.time = (cycle_ + 1) * scenario_.cycleSeconds;
    record.pose = pose(r);
    record.leftSpeed = state.leftSpeed;
    record.rightSpeed = state.rightSpeed;
    record.linearSpeed = (state.leftSpeed + state.rightSpeed) / 2.0;
    record.angularSpeed = (state.rightSpeed - state.leftSpeed) / epuck::kInterWheelDistance;
    record.odometer = state.odometry.distance;
    const int contacts = world_.robotContactsBegun(r);
    record.collisions = contacts - state.contactsAtCycleStart;
    state.contactsAtCycleStart = contacts;
    const int headOn = world_.robotHeadOnContactsBegun(r);
    record.headOnCollisions = headOn - state.headOnAtCycleStart;
    state.headOnAtCycleStart = headOn;
    record.leds = state.leds;
    record.activeState = state.activeState;  // persists until the caller changes it
    record.events = std::move(state.events);
    state.events.clear();
    state.records.push_back(std::move(record));
  }
  ++cycle_;
  progress_.cycleDone(cycle_, scenario_.durationCycles);
}

const std::vector<CycleRecord>& Simulation::records(std::size_t robot) const { return robots_.at(robot)->records; }

int Simulation::collisions(std::size_t robot) const { return world_.robotContactsBegun(robot); }

int Simulation::headOnCollisions(std::size_t robot) const { return world_.robotHeadOnContactsBegun(robot); }

}  // namespace rc::sim
