// Exploration throughput of the RoboChart semantics engine on a scalable family of models:
// a controller with N machines in parallel, each with a counter `x : nat` (core_nat = {0..K})
// that a visible event `inc_i` increments while x < K and a triggerless transition resets to 0
// once x == K. The machines share no events, so the state space is the product of theirs.
//
// Untimed, one machine has K+2 states (at its initial junction, then stable with x = 0..K) and
// exactly one transition out of each, so the system has (K+2)^N states and N·(K+2)^N
// transitions.
//
// Timed, every machine also has a clock T, never reset, read by a guard that is always true
// (`since(T) < D \/ since(T) >= D`); the clock saturates at D+1, so it takes D+2 values, all
// machines' clocks being equal (time passes for all). At time 0 every untimed state is
// reachable: (K+2)^N. `tock` needs no τ anywhere (maximal progress): not at an initial
// junction and no x == K; after a tock every combination of x in 0..K is reachable again, so
// each later clock value adds (K+1)^N states. Transitions: one per machine per state, plus a
// tock from every state where all x < K and none is initial, K^N per clock value:
//   states = (K+2)^N + (D+1)·(K+1)^N,  transitions = N·states + (D+2)·K^N.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "check/explorer.h"
#include "sema/driver.h"
#include "semantics/instantiation.h"
#include "semantics/system.h"

namespace {

using namespace rc;

std::string modelText(int machines, int bound, bool timed, int clockBound) {
  std::string text = "package B\ncontroller C {\n";
  for (int i = 0; i < machines; ++i) text += "  event inc" + std::to_string(i) + "\n";
  const std::string k = std::to_string(bound), d = std::to_string(clockBound);
  for (int i = 0; i < machines; ++i) {
    text += "  stm M" + std::to_string(i) + " {\n    event inc\n    var x : nat\n";
    if (timed) text += "    clock T\n";
    text += "    initial i\n    state s {}\n    transition t0 { from i to s }\n";
    text += "    transition t1 { from s to s trigger inc condition x < " + k;
    if (timed) text += " /\\ (since(T) < " + d + " \\/ since(T) >= " + d + ")";
    text += " action x = x + 1 }\n";
    text += "    transition t2 { from s to s condition x == " + k + " action x = 0 }\n  }\n";
    text += "  connection C on inc" + std::to_string(i) + " to M" + std::to_string(i) + " on inc\n";
  }
  text += "}\n";
  return text;
}

struct Expected {
  double states, transitions;
};

Expected expected(int n, int k, bool timed, int d) {
  const double untimed = std::pow(k + 2, n);
  if (!timed) return {untimed, n * untimed};
  const double states = untimed + (d + 1) * std::pow(k + 1, n);
  return {states, n * states + (d + 2) * std::pow(k, n)};
}

struct Built {
  std::unique_ptr<sema::Project> project;
  std::unique_ptr<semantics::Instantiation> instantiation;
  std::unique_ptr<semantics::RoboChartSystem> system;
};

bool buildModel(Built& b, int n, int k, bool timed, int d, std::string& error) {
  b.project = sema::checkBuffers({{"bench.rct", modelText(n, k, timed, d)}});
  auto firstError = [&] {
    for (const auto& diag : b.project->diags.all())
      if (diag.severity == Severity::Error) return renderText(b.project->sources, diag);
    return std::string("unknown error");
  };
  if (b.project->diags.hasErrors()) {
    error = firstError();
    return false;
  }
  const ast::Decl* element = nullptr;
  for (const auto& [decl, name] : b.project->model.qualifiedName)
    if (name == "B::C") element = decl;
  if (!element) {
    error = "no controller B::C";
    return false;
  }
  semantics::InstantiationRequest request;
  request.timed = timed;
  request.sets = {{"core_nat", "{0.." + std::to_string(k) + "}"}};
  b.instantiation = semantics::instantiate(b.project->model, request, b.project->diags);
  if (!b.instantiation) {
    error = firstError();
    return false;
  }
  semantics::SystemOptions options;
  options.timed = timed;
  b.system = semantics::buildSystem(b.project->model, *element, *b.instantiation, options, b.project->diags);
  if (!b.system) {
    error = firstError();
    return false;
  }
  return true;
}

// Args: N machines, bound K, timed (0/1), clock bound D.
void BM_ExploreCounters(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const bool timed = state.range(2) != 0;
  const int d = static_cast<int>(state.range(3));
  for (auto _ : state) {
    state.PauseTiming();
    Built b;
    std::string error;
    if (!buildModel(b, n, k, timed, d, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    std::string initial;
    b.system->initialState(initial);
    state.ResumeTiming();
    check::CheckOptions options;
    check::Explorer explorer(*b.system, options);
    const std::clock_t start = std::clock();
    const auto outcome = explorer.run([](check::StateId, std::span<const check::Successor>) { return false; });
    const double cpuSeconds = double(std::clock() - start) / CLOCKS_PER_SEC;
    const check::Statistics stats = explorer.statistics();
    const Expected want = expected(n, k, timed, d);
    state.counters["N"] = n;
    state.counters["K"] = k;
    state.counters["timed"] = timed ? 1 : 0;
    state.counters["D"] = d;
    state.counters["expected_states"] = want.states;
    state.counters["states"] = static_cast<double>(stats.states);
    state.counters["expected_transitions"] = want.transitions;
    state.counters["transitions"] = static_cast<double>(stats.transitions);
    state.counters["states_per_s"] = static_cast<double>(stats.states) / stats.seconds;
    // Per second of this process's CPU time: the wall-clock rate suffers on a shared machine.
    state.counters["states_per_cpu_s"] = static_cast<double>(stats.states) / cpuSeconds;
    state.counters["bytes_per_state"] =
        static_cast<double>(explorer.store().memoryBytes()) / static_cast<double>(explorer.store().size());
    state.counters["state_vector_bytes"] = static_cast<double>(initial.size());
    if (outcome != check::Explorer::Outcome::Exhausted || b.system->runtimeError())
      state.SkipWithError(b.system->runtimeError() ? b.system->runtimeError()->c_str() : "not exhausted");
    else if (static_cast<double>(stats.states) != want.states ||
             static_cast<double>(stats.transitions) != want.transitions)
      state.SkipWithError("state or transition count differs from the theory");
  }
}
BENCHMARK(BM_ExploreCounters)
    ->ArgNames({"N", "K", "timed", "D"})
    ->Args({2, 200, 0, 0})
    ->Args({4, 12, 0, 0})
    ->Args({6, 6, 0, 0})
    ->Args({8, 3, 0, 0})
    ->Args({4, 8, 1, 3})
    ->Args({6, 4, 1, 2})
    // Smaller sets, measured before the engine's copies and allocations were removed
    // (states/s per CPU-s then: 211k, 77k, 40k, 165k, 85k; bytes/state 100, 107, 135, 86, 108).
    ->Args({4, 6, 0, 0})
    ->Args({6, 4, 0, 0})
    ->Args({10, 1, 0, 0})
    ->Args({4, 6, 1, 3})
    ->Args({6, 3, 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
