// summary.json: the run's headline figures, one object per robot. Numbers are rounded to a
// fixed number of decimals before printing so the bytes do not depend on float noise digits.
#include <cmath>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "sim/run_outputs.h"
#include "common/json_text.h"

namespace rc::sim {

namespace {

double rounded(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double result = std::round(value * scale) / scale;
  return result == 0.0 ? 0.0 : result;  // no -0
}

nlohmann::ordered_json poseJson(const Pose& pose) {
  return {{"x", rounded(pose.x, 4)}, {"y", rounded(pose.y, 4)}, {"theta", rounded(pose.theta, 4)}};
}

}  // namespace

std::string summaryJson(const Simulation& simulation) {
  const Scenario& scenario = simulation.scenario();
  nlohmann::ordered_json summary;
  summary["scenario"] = scenario.name;
  summary["seed"] = scenario.seed;
  summary["cycles"] = simulation.records(0).size();
  summary["cycle_seconds"] = rounded(scenario.cycleSeconds, 6);
  summary["simulated_seconds"] = rounded(simulation.time(), 6);
  summary["obstacles"] = scenario.arena.obstacles.size();
  summary["random_obstacles"] = {{"requested", scenario.randomObstaclesRequested},
                                 {"placed", scenario.randomObstaclesPlaced}};
  summary["noise"] = scenario.noise.enabled;
  summary["constants"] = scenario.constants;

  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < simulation.robotCount(); ++r) {
    const std::vector<CycleRecord>& records = simulation.records(r);
    nlohmann::ordered_json robot;
    robot["start"] = poseJson(simulation.startPose(r));
    robot["end"] = poseJson(records.empty() ? simulation.startPose(r) : records.back().pose);
    robot["distance"] = rounded(records.empty() ? 0.0 : records.back().odometer, 4);
    robot["collisions"] = simulation.collisions(r);
    robot["head_on_collisions"] = simulation.headOnCollisions(r);

    // Closest approach to any light, and when.
    double nearest = std::numeric_limits<double>::infinity();
    int nearestCycle = -1;
    for (const CycleRecord& record : records)
      for (const LightSource& light : scenario.arena.lights)
        if (const double d = distance(record.pose.position(), light.position); d < nearest) {
          nearest = d;
          nearestCycle = record.cycle;
        }
    robot["nearest_light"] = nearestCycle < 0 ? nlohmann::ordered_json(nullptr)
                                              : nlohmann::ordered_json{{"distance", rounded(nearest, 4)},
                                                                       {"cycle", nearestCycle}};

    // Per event: how often and first cycle (std::map keeps the names sorted).
    std::map<std::string, std::pair<int, int>> events;
    for (const CycleRecord& record : records)
      for (const std::string& event : record.events) {
        auto [entry, inserted] = events.try_emplace(event, 0, record.cycle);
        (void)inserted;
        ++entry->second.first;
      }
    nlohmann::ordered_json eventsJson = nlohmann::ordered_json::object();
    for (const auto& [name, counts] : events) eventsJson[name] = {{"count", counts.first}, {"first_cycle", counts.second}};
    robot["events"] = eventsJson;
    robot["final_state"] = records.empty() ? "" : records.back().activeState;
    robots.push_back(robot);
  }
  summary["robots"] = robots;
  return jsonText(summary, 2) + "\n";
}

}  // namespace rc::sim
