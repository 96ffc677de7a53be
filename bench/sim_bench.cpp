// Simulator speed: simulated seconds per wall-clock second ("realtime_factor"), for one robot
// and for 20 robots sharing one arena, each driven by the reference controller (8 proximity
// rays + 1 light-occlusion ray per robot per cycle, 10 physics sub-steps per 100 ms cycle) in
// the default 1.5 m arena with 6 random obstacles. Every robot senses every cycle. Aim
// (issue 7): >= 5,000x for one robot.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/reference_controller.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace {

using namespace rc::sim;

constexpr int kCyclesPerRun = 600;  // one simulated minute

Scenario benchScenario() {
  Scenario scenario = defaultScenario();
  scenario.durationCycles = kCyclesPerRun;
  RandomObstacleRequest request;
  request.count = 6;
  request.seed = 7;
  // Room for a ring of 20 robots around the centre.
  request.startClearance = 0.4;
  scenario.randomObstaclesPlaced = placeRandomObstacles(scenario.arena, scenario.robotStart, request);
  return scenario;
}

void runRobots(benchmark::State& state, int robots) {
  const Scenario scenario = benchScenario();
  double simulatedSeconds = 0.0;
  for (auto _ : state) {
    Simulation simulation(scenario);
    std::vector<ReferenceController> controllers{ReferenceController(0)};
    for (int r = 1; r < robots; ++r) {
      // Robots on a 30 cm circle around the centre (9 cm apart), facing outwards.
      const double angle = 2.0 * std::numbers::pi * r / robots;
      const Pose start{scenario.robotStart.x + 0.3 * std::cos(angle), scenario.robotStart.y + 0.3 * std::sin(angle), angle};
      controllers.emplace_back(simulation.addRobot(start));
    }
    while (!simulation.finished()) {
      // Sense every robot every cycle, as a generated controller does, even once the
      // reference controller has stopped at the light and no longer looks.
      for (std::size_t r = 0; r < simulation.robotCount(); ++r) {
        benchmark::DoNotOptimize(simulation.proximity(r));
        benchmark::DoNotOptimize(simulation.light(r));
      }
      for (ReferenceController& controller : controllers) controller.control(simulation);
      simulation.step();
    }
    simulatedSeconds += simulation.time();
    benchmark::DoNotOptimize(simulation.records(0).back().pose.x);
  }
  // Simulated seconds of the whole arena per wall-clock second, and the same per robot.
  state.counters["realtime_factor"] = benchmark::Counter(simulatedSeconds, benchmark::Counter::kIsRate);
  state.counters["robot_realtime_factor"] =
      benchmark::Counter(simulatedSeconds * robots, benchmark::Counter::kIsRate);
  state.counters["robots"] = robots;
}

void BM_OneRobot(benchmark::State& state) { runRobots(state, 1); }
void BM_TwentyRobots(benchmark::State& state) { runRobots(state, 20); }

BENCHMARK(BM_OneRobot)->Unit(benchmark::kMillisecond)->UseRealTime();  // rates per wall-clock second
BENCHMARK(BM_TwentyRobots)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
