#include "sim/scenario.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace rc::sim {

using nlohmann::json;

std::string ScenarioError::toString() const {
  if (line > 0) return fmt::format("{}:{}:{}: {}", file, line, column, message);
  if (jsonPath.empty()) return fmt::format("{}: {}", file, message);
  return fmt::format("{}: at {}: {}", file, jsonPath, message);
}

Scenario defaultScenario() {
  Scenario scenario;
  scenario.name = "default";
  scenario.robotStart = defaultRobotStart(scenario.arena);
  scenario.arena.lights.push_back(defaultStationLight(scenario.arena));
  return scenario;
}

namespace {

// Collects every validation error instead of stopping at the first, so one edit fixes many.
class Validator {
 public:
  explicit Validator(std::string file) : file_(std::move(file)) {}

  void error(const std::string& path, std::string message) {
    errors_.push_back({file_, 0, 0, path, std::move(message)});
  }
  std::vector<ScenarioError>& errors() { return errors_; }

  bool expectObject(const json& value, const std::string& path, const std::set<std::string>& allowed) {
    if (!value.is_object()) {
      error(path, "expected an object");
      return false;
    }
    for (const auto& [key, unused] : value.items()) {
      (void)unused;
      if (!allowed.count(key)) {
        std::string list;
        for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
        error(path + "/" + key, fmt::format("unknown key '{}' (expected one of: {})", key, list));
      }
    }
    return true;
  }

  // Reads a number member (default when absent) and checks its range.
  double number(const json& object, const std::string& key, const std::string& path, double fallback,
                double minimum = -std::numeric_limits<double>::infinity(),
                double maximum = std::numeric_limits<double>::infinity(), bool required = false) {
    const std::string at = path + "/" + key;
    if (!object.contains(key)) {
      if (required) error(at, "missing required number");
      return fallback;
    }
    const json& value = object.at(key);
    if (!value.is_number()) {
      error(at, fmt::format("expected a number, found {}", value.type_name()));
      return fallback;
    }
    const double number = value.get<double>();
    if (!(number >= minimum && number <= maximum)) {
      error(at, fmt::format("{} is out of range [{}, {}]", value.dump(), minimum, maximum));
      return fallback;
    }
    return number;
  }

  std::int64_t integer(const json& object, const std::string& key, const std::string& path, std::int64_t fallback,
                       std::int64_t minimum, std::int64_t maximum, bool required = false) {
    const std::string at = path + "/" + key;
    if (!object.contains(key)) {
      if (required) error(at, "missing required integer");
      return fallback;
    }
    const json& value = object.at(key);
    if (!value.is_number_integer()) {
      error(at, fmt::format("expected an integer, found {}", value.dump()));
      return fallback;
    }
    const std::int64_t number = value.is_number_unsigned() && value.get<std::uint64_t>() > INT64_MAX
                                    ? INT64_MAX
                                    : value.get<std::int64_t>();
    if (number < minimum || number > maximum) {
      error(at, fmt::format("{} is out of range [{}, {}]", number, minimum, maximum));
      return fallback;
    }
    return number;
  }

  std::string string(const json& object, const std::string& key, const std::string& path,
                     const std::string& fallback, bool required = false) {
    const std::string at = path + "/" + key;
    if (!object.contains(key)) {
      if (required) error(at, "missing required string");
      return fallback;
    }
    if (!object.at(key).is_string()) {
      error(at, "expected a string");
      return fallback;
    }
    return object.at(key).get<std::string>();
  }

 private:
  std::string file_;
  std::vector<ScenarioError> errors_;
};

void readArena(Validator& check, const json& root, Scenario& scenario) {
  if (!root.contains("arena")) return;
  const json& arena = root.at("arena");
  if (!check.expectObject(arena, "/arena", {"width", "height"})) return;
  scenario.arena.width = check.number(arena, "width", "/arena", 1.5, 0.2, 100.0);
  scenario.arena.height = check.number(arena, "height", "/arena", 1.5, 0.2, 100.0);
}

void readRobot(Validator& check, const json& root, Scenario& scenario) {
  scenario.robotStart = defaultRobotStart(scenario.arena);
  if (!root.contains("robot")) return;
  const json& robot = root.at("robot");
  if (!check.expectObject(robot, "/robot", {"x", "y", "theta"})) return;
  const Arena& arena = scenario.arena;
  const double r = 0.035;
  scenario.robotStart.x = check.number(robot, "x", "/robot", scenario.robotStart.x, r, arena.width - r);
  scenario.robotStart.y = check.number(robot, "y", "/robot", scenario.robotStart.y, r, arena.height - r);
  scenario.robotStart.theta = check.number(robot, "theta", "/robot", 0.0, -100.0, 100.0);
}

void readLights(Validator& check, const json& root, Scenario& scenario) {
  if (!root.contains("lights")) {
    scenario.arena.lights.push_back(defaultStationLight(scenario.arena));
    return;
  }
  const json& lights = root.at("lights");
  if (!lights.is_array()) {
    check.error("/lights", "expected an array of lights");
    return;
  }
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::string path = fmt::format("/lights/{}", i);
    if (!check.expectObject(lights[i], path, {"x", "y", "intensity"})) continue;
    LightSource light;
    light.position.x = check.number(lights[i], "x", path, 0.0, 0.0, scenario.arena.width, true);
    light.position.y = check.number(lights[i], "y", path, 0.0, 0.0, scenario.arena.height, true);
    light.intensity = check.number(lights[i], "intensity", path, 1.0, 0.0, 1000.0);
    scenario.arena.lights.push_back(light);
  }
}

struct PendingRandom {
  RandomObstacleRequest request;
};

void readObstacles(Validator& check, const json& root, Scenario& scenario, std::vector<PendingRandom>& pending) {
  if (!root.contains("obstacles")) return;
  const json& obstacles = root.at("obstacles");
  if (!obstacles.is_array()) {
    check.error("/obstacles", "expected an array of obstacles");
    return;
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string path = fmt::format("/obstacles/{}", i);
    const json& item = obstacles[i];
    if (!item.is_object()) {
      check.error(path, "expected an object");
      continue;
    }
    if (item.contains("random")) {
      check.expectObject(item, path, {"random"});
      const json& random = item.at("random");
      const std::string at = path + "/random";
      if (!check.expectObject(random, at, {"count", "seed", "start_clearance", "light_clearance"})) continue;
      PendingRandom request;
      request.request.count = static_cast<int>(check.integer(random, "count", at, 0, 0, 1000, true));
      request.request.seed = static_cast<std::uint64_t>(
          check.integer(random, "seed", at, static_cast<std::int64_t>(scenario.seed), 0, INT64_MAX));
      request.request.startClearance = check.number(random, "start_clearance", at, 0.15, 0.0, 10.0);
      request.request.lightClearance = check.number(random, "light_clearance", at, 0.15, 0.0, 10.0);
      pending.push_back(request);
      continue;
    }
    const std::string type = check.string(item, "type", path, "", true);
    Obstacle obstacle;
    if (type == "rectangle") {
      check.expectObject(item, path, {"type", "x", "y", "width", "height", "angle"});
      obstacle.shape = Obstacle::Shape::rectangle;
      obstacle.width = check.number(item, "width", path, 0.1, 0.005, 100.0, true);
      obstacle.height = check.number(item, "height", path, 0.1, 0.005, 100.0, true);
      obstacle.angle = check.number(item, "angle", path, 0.0, -100.0, 100.0);
    } else if (type == "circle") {
      check.expectObject(item, path, {"type", "x", "y", "radius"});
      obstacle.shape = Obstacle::Shape::circle;
      obstacle.radius = check.number(item, "radius", path, 0.05, 0.005, 100.0, true);
    } else {
      if (item.contains("type"))
        check.error(path + "/type", fmt::format("unknown obstacle type '{}' (expected rectangle or circle)", type));
      continue;
    }
    obstacle.centre.x = check.number(item, "x", path, 0.0, 0.0, scenario.arena.width, true);
    obstacle.centre.y = check.number(item, "y", path, 0.0, 0.0, scenario.arena.height, true);
    // An obstacle on the robot's start would trap it inside a static body (the robot is read first).
    if (obstacle.distanceTo(scenario.robotStart.position()) < 0.035)
      check.error(path, "obstacle overlaps the robot's start position");
    scenario.arena.obstacles.push_back(obstacle);
  }
}

void readInputs(Validator& check, const json& root, Scenario& scenario) {
  if (!root.contains("inputs")) return;
  const json& inputs = root.at("inputs");
  if (!inputs.is_array()) {
    check.error("/inputs", "expected an array of scheduled inputs");
    return;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string path = fmt::format("/inputs/{}", i);
    if (!check.expectObject(inputs[i], path, {"cycle", "event", "value"})) continue;
    ScheduledInput input;
    input.cycle = static_cast<int>(check.integer(inputs[i], "cycle", path, 0, 0, kMaxDurationCycles, true));
    input.event = check.string(inputs[i], "event", path, "", true);
    if (inputs[i].contains("event") && inputs[i].at("event").is_string() && input.event.empty())
      check.error(path + "/event", "event name must not be empty");
    if (inputs[i].contains("value")) {
      input.value = inputs[i].at("value");
      if (!input.value.is_primitive() || input.value.is_null())
        check.error(path + "/value", "expected a number, a boolean or a string (the value the event carries)");
    }
    if (input.cycle >= scenario.durationCycles)
      check.error(path + "/cycle", fmt::format("cycle {} is not before the end of the run (duration {})",
                                               input.cycle, scenario.durationCycles));
    scenario.inputs.push_back(input);
  }
  // Keep inputs in cycle order (stable, so same-cycle inputs keep the file's order).
  std::stable_sort(scenario.inputs.begin(), scenario.inputs.end(),
                   [](const ScheduledInput& a, const ScheduledInput& b) { return a.cycle < b.cycle; });
}

void readNoise(Validator& check, const json& root, Scenario& scenario) {
  if (!root.contains("noise")) return;
  const json& noise = root.at("noise");
  if (noise.is_boolean()) {
    scenario.noise.enabled = noise.get<bool>();
    return;
  }
  if (!check.expectObject(noise, "/noise", {"proximity", "light"})) return;
  scenario.noise.enabled = true;
  scenario.noise.proximity = check.number(noise, "proximity", "/noise", 0.02, 0.0, 1.0);
  scenario.noise.light = check.number(noise, "light", "/noise", 0.02, 0.0, 1.0);
}

// The offset of the first number token in `text` that overflows a double, or npos.
std::size_t firstOverflowingNumber(const std::string& text) {
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
      continue;
    }
    if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t end = i;
      while (end < text.size() && std::strchr("+-.eE0123456789", text[end])) ++end;
      errno = 0;
      const double v = std::strtod(text.substr(i, end - i).c_str(), nullptr);
      if (errno == ERANGE && std::isinf(v)) return i;
      i = end - 1;
    }
  }
  return std::string::npos;
}

// nlohmann reports a byte offset; users want line and column.
void lineAndColumn(const std::string& text, std::size_t offset, int& line, int& column) {
  line = 1;
  column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

}  // namespace

ScenarioLoad parseScenario(const std::string& text, const std::string& fileName) {
  ScenarioLoad result;
  json root;
  try {
    root = json::parse(text);
  } catch (const json::out_of_range& failure) {
    // A number too large for a double (`1e999`): nlohmann says which kind but not where.
    ScenarioError error;
    error.file = fileName;
    const std::size_t at = firstOverflowingNumber(text);
    lineAndColumn(text, at == std::string::npos ? 0 : at, error.line, error.column);
    error.message = "a number is too large (outside the range of a double); write a finite value";
    result.errors.push_back(error);
    return result;
  } catch (const json::parse_error& failure) {
    ScenarioError error;
    error.file = fileName;
    lineAndColumn(text, failure.byte > 0 ? failure.byte - 1 : 0, error.line, error.column);
    std::string message = failure.what();
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
    if (const std::size_t colon = message.find(": "); colon != std::string::npos) message = message.substr(colon + 2);
    error.message = "invalid JSON: " + message;
    result.errors.push_back(error);
    return result;
  }

  Validator check(fileName);
  Scenario scenario;
  if (!check.expectObject(root, "", {"name", "seed", "cycle_seconds", "substeps", "duration", "arena", "robot",
                                     "obstacles", "lights", "constants", "inputs", "noise"})) {
    result.errors = std::move(check.errors());
    return result;
  }
  scenario.name = check.string(root, "name", "", "scenario");
  scenario.seed = static_cast<std::uint64_t>(check.integer(root, "seed", "", 1, 0, INT64_MAX));
  scenario.cycleSeconds = check.number(root, "cycle_seconds", "", 0.1, 0.001, 10.0);
  scenario.substeps = static_cast<int>(check.integer(root, "substeps", "", 10, 1, 1000));
  // Every cycle is recorded (run.csv, the pictures): about 250 bytes each in memory.
  scenario.durationCycles = static_cast<int>(check.integer(root, "duration", "", 600, 1, kMaxDurationCycles));
  if (root.contains("constants")) {
    if (root.at("constants").is_object())
      scenario.constants = root.at("constants");
    else
      check.error("/constants", "expected an object mapping constant names to values");
  }
  readArena(check, root, scenario);
  readRobot(check, root, scenario);
  readLights(check, root, scenario);
  std::vector<PendingRandom> pending;
  readObstacles(check, root, scenario, pending);
  readInputs(check, root, scenario);
  readNoise(check, root, scenario);

  // Random obstacles go in after the explicit ones and lights, so they avoid all of them.
  for (const PendingRandom& request : pending) {
    scenario.randomObstaclesRequested += request.request.count;
    scenario.randomObstaclesPlaced += placeRandomObstacles(scenario.arena, scenario.robotStart, request.request);
  }
  if (!check.errors().empty()) {
    result.errors = std::move(check.errors());
    return result;
  }
  result.scenario = std::move(scenario);
  return result;
}

ScenarioLoad loadScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ScenarioLoad result;
    result.errors.push_back({path, 0, 0, "", "cannot open the scenario file"});
    return result;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), path);
}

}  // namespace rc::sim
