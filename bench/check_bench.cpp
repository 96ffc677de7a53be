// Exploration throughput of the check library on a synthetic product: N counters modulo M in
// interleaving (event inc_i increments counter i; one byte per counter). Every combination is
// reachable, so the expected state count is M^N and the transition count N·M^N; both are
// printed beside the measured ones, with states/s and visited-set bytes per state.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include "check/checks.h"

namespace {

using namespace rc::check;

class InterleavedCounters final : public TransitionSystem {
 public:
  InterleavedCounters(int counters, int modulus) : counters_(counters), modulus_(modulus) {
    for (int i = 0; i < counters; ++i) names_.push_back("inc_" + std::to_string(i));
  }
  std::size_t eventCount() const override { return names_.size(); }
  std::string_view eventName(EventId event) const override { return names_[event]; }
  std::optional<EventId> tockEvent() const override { return std::nullopt; }
  std::size_t stateWidth() const override { return static_cast<std::size_t>(counters_); }
  void initialState(std::string& out) override { out.assign(static_cast<std::size_t>(counters_), '\0'); }
  void forEachSuccessor(std::string_view state, SuccessorCallback callback) override {
    scratch_.assign(state.data(), state.size());
    for (int i = 0; i < counters_; ++i) {
      const char old = scratch_[i];
      scratch_[i] = static_cast<char>((old + 1) % modulus_);
      callback(static_cast<EventId>(i), scratch_);
      scratch_[i] = old;
    }
  }

 private:
  int counters_, modulus_;
  std::vector<std::string> names_;
  std::string scratch_;
};

void report(benchmark::State& state, const CheckResult& result, double cpuSeconds, int counters,
            int modulus) {
  const double expected = std::pow(modulus, counters);
  state.counters["states"] = static_cast<double>(result.stats.states);
  state.counters["expected_states"] = expected;
  state.counters["transitions"] = static_cast<double>(result.stats.transitions);
  state.counters["expected_transitions"] = expected * counters;
  state.counters["states_per_s"] = static_cast<double>(result.stats.states) / result.stats.seconds;
  // Per second of this process's CPU time: the wall-clock rate suffers on a shared machine.
  state.counters["states_per_cpu_s"] = static_cast<double>(result.stats.states) / cpuSeconds;
  state.counters["bytes_per_state"] =
      static_cast<double>(result.stats.memoryBytes) / static_cast<double>(result.stats.states);
  if (result.verdict != Verdict::Holds) state.SkipWithError("unexpected verdict");
}

// Full exploration: the deadlock check (F model) visits every state of a deadlock-free system.
void BM_DeadlockFreeExploration(benchmark::State& state) {
  const int counters = static_cast<int>(state.range(0)), modulus = static_cast<int>(state.range(1));
  for (auto _ : state) {
    InterleavedCounters system(counters, modulus);
    const std::clock_t start = std::clock();
    const CheckResult result = checkDeadlockFree(system, {}, Model::Failures);
    report(state, result, double(std::clock() - start) / CLOCKS_PER_SEC, counters, modulus);
  }
}
BENCHMARK(BM_DeadlockFreeExploration)->Args({4, 10})->Args({6, 12})->Args({10, 4})->Unit(benchmark::kMillisecond)->Iterations(1);

// The FD deadlock check also records τ edges and runs Tarjan at the end (none here).
void BM_DivergenceFree(benchmark::State& state) {
  const int counters = static_cast<int>(state.range(0)), modulus = static_cast<int>(state.range(1));
  for (auto _ : state) {
    InterleavedCounters system(counters, modulus);
    const std::clock_t start = std::clock();
    const CheckResult result = checkDivergenceFree(system);
    report(state, result, double(std::clock() - start) / CLOCKS_PER_SEC, counters, modulus);
  }
}
BENCHMARK(BM_DivergenceFree)->Args({6, 12})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
