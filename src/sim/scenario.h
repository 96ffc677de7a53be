// A simulation scenario: the arena, the robot's start, timing, scheduled inputs, noise and the
// model constants to pass through. Read from JSON (format in docs/sim-library.md); lengths in
// metres, angles in radians, times in seconds, durations in control cycles.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/arena.h"
#include "sim/geometry.h"

namespace rc::sim {

// An input the environment produces at a given cycle, e.g. {"cycle": 20, "event": "cmd"}.
struct ScheduledInput {
  int cycle = 0;
  std::string event;
  nlohmann::json value;  // null when the event carries no value
};

struct NoiseSettings {
  bool enabled = false;
  double proximity = 0.02;  // uniform noise amplitude added to proximity readings
  double light = 0.02;      // uniform noise amplitude added to light readings
};

// The longest run a scenario may ask for: each cycle is recorded (about 250 bytes in memory,
// a row of run.csv, points of the pictures), so 10^6 cycles is a few hundred megabytes.
inline constexpr int kMaxDurationCycles = 1000000;

struct Scenario {
  std::string name = "scenario";
  Arena arena;
  Pose robotStart;
  std::uint64_t seed = 1;
  double cycleSeconds = 0.1;
  int substeps = 10;          // physics steps per control cycle
  int durationCycles = 600;
  nlohmann::json constants = nlohmann::json::object();
  std::vector<ScheduledInput> inputs;
  NoiseSettings noise;
  int randomObstaclesRequested = 0;
  int randomObstaclesPlaced = 0;
};

// The paper's default setting: 1.5 m arena, robot in the centre, station light in a corner,
// no obstacles (add them with placeRandomObstacles or a scenario file).
Scenario defaultScenario();

struct ScenarioError {
  std::string file;
  int line = 0;          // 1-based; 0 when the error is about a value, not the syntax
  int column = 0;
  std::string jsonPath;  // JSON pointer of the offending value, e.g. /obstacles/2/radius
  std::string message;
  std::string toString() const;  // "file:line:col: message" or "file: at /path: message"
};

struct ScenarioLoad {
  std::optional<Scenario> scenario;  // set only when errors is empty
  std::vector<ScenarioError> errors;
};

// Parses and validates; every problem found is reported, none throws.
ScenarioLoad parseScenario(const std::string& text, const std::string& fileName);
ScenarioLoad loadScenarioFile(const std::string& path);

}  // namespace rc::sim
