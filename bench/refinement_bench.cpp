// Refinement throughput on synthetic systems (pairs explored per second and bytes per pair).
//
// Specification: K counters modulo M (one byte each) and a phase byte. In phase 0 the process
// chooses internally between phase 1, which offers inc_0..inc_K (inc_K leaves the counters
// alone), and phase 2, which offers inc_0..inc_{K-1} only; each event returns to phase 0. So
// it has 3·M^K states and M^K normal nodes of three states each (the subset construction
// merges the phases), each with the minimal acceptance {inc_0..inc_{K-1}}.
// Implementation: K+1 interleaved counters modulo M (inc_K increments the last one), M^(K+1)
// states, deterministic and always offering everything: it refines the specification in
// every model, and each of its states pairs with exactly one normal node, so the expected pair
// count is M^(K+1), printed beside the measured one.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include "check/refinement.h"

namespace {

using namespace rc::check;

std::vector<std::string> counterEvents(int count) {
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) names.push_back("inc_" + std::to_string(i));
  return names;
}

class PhasedCounters final : public TransitionSystem {
 public:
  PhasedCounters(int counters, int modulus)
      : counters_(counters), modulus_(modulus), names_(counterEvents(counters + 1)) {}
  std::size_t eventCount() const override { return names_.size(); }
  std::string_view eventName(EventId event) const override { return names_[event]; }
  std::optional<EventId> tockEvent() const override { return std::nullopt; }
  std::size_t stateWidth() const override { return static_cast<std::size_t>(counters_) + 1; }
  void initialState(std::string& out) override { out.assign(stateWidth(), '\0'); }
  void forEachSuccessor(std::string_view state, SuccessorCallback callback) override {
    scratch_.assign(state.data(), state.size());
    char& phase = scratch_[static_cast<std::size_t>(counters_)];
    if (phase == 0) {
      phase = 1;
      callback(kTau, scratch_);
      phase = 2;
      callback(kTau, scratch_);
      return;
    }
    const bool offersLast = phase == 1;
    phase = 0;
    for (int i = 0; i < counters_; ++i) {
      const char old = scratch_[i];
      scratch_[i] = static_cast<char>((old + 1) % modulus_);
      callback(static_cast<EventId>(i), scratch_);
      scratch_[i] = old;
    }
    if (offersLast) callback(static_cast<EventId>(counters_), scratch_);
  }

 private:
  int counters_, modulus_;
  std::vector<std::string> names_;
  std::string scratch_;
};

class InterleavedCounters final : public TransitionSystem {
 public:
  InterleavedCounters(int counters, int modulus)
      : counters_(counters), modulus_(modulus), names_(counterEvents(counters)) {}
  std::size_t eventCount() const override { return names_.size(); }
  std::string_view eventName(EventId event) const override { return names_[event]; }
  std::optional<EventId> tockEvent() const override { return std::nullopt; }
  std::size_t stateWidth() const override { return static_cast<std::size_t>(counters_); }
  void initialState(std::string& out) override { out.assign(stateWidth(), '\0'); }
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

void BM_Refinement(benchmark::State& state) {
  const int counters = static_cast<int>(state.range(0)), modulus = static_cast<int>(state.range(1));
  const auto model = static_cast<RefinementModel>(state.range(2));
  for (auto _ : state) {
    PhasedCounters spec(counters, modulus);
    InterleavedCounters impl(counters + 1, modulus);
    const std::clock_t start = std::clock();
    const CheckResult result = checkRefinement(spec, impl, model);
    const double cpuSeconds = double(std::clock() - start) / CLOCKS_PER_SEC;
    const auto pairs = static_cast<double>(result.stats.states);
    state.counters["pairs"] = pairs;
    state.counters["expected_pairs"] = std::pow(modulus, counters + 1);
    state.counters["normal_nodes_expected"] = std::pow(modulus, counters);
    state.counters["pairs_per_s"] = pairs / result.stats.seconds;
    // Per second of this process's CPU time: the wall-clock rate suffers on a shared machine.
    state.counters["pairs_per_cpu_s"] = pairs / cpuSeconds;
    // Pair store plus specification graph and normal form, per pair.
    state.counters["bytes_per_pair"] = static_cast<double>(result.stats.memoryBytes) / pairs;
    state.SetLabel(std::string(refinementModelName(model)));
    if (result.verdict != Verdict::Holds) state.SkipWithError("unexpected verdict");
  }
}
BENCHMARK(BM_Refinement)
    ->Args({3, 10, static_cast<int>(RefinementModel::Failures)})
    ->Args({5, 10, static_cast<int>(RefinementModel::Traces)})
    ->Args({5, 10, static_cast<int>(RefinementModel::Failures)})
    ->Args({5, 10, static_cast<int>(RefinementModel::FailuresDivergences)})
    ->Args({5, 10, static_cast<int>(RefinementModel::TickTock)})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The part of the above spent exploring the specification into its graph: against STOP only
// the initial normal node is built, so this is SpecGraph::build for 3·M^K states.
void BM_SpecificationExplorationOnly(benchmark::State& state) {
  const int counters = static_cast<int>(state.range(0)), modulus = static_cast<int>(state.range(1));
  for (auto _ : state) {
    PhasedCounters spec(counters, modulus);
    InterleavedCounters stop(0, modulus);
    const CheckResult result = checkRefinement(spec, stop, RefinementModel::Traces);
    state.counters["spec_states"] = 3 * std::pow(modulus, counters);
    state.counters["seconds"] = result.stats.seconds;
    if (result.verdict != Verdict::Holds) state.SkipWithError("unexpected verdict");
  }
}
BENCHMARK(BM_SpecificationExplorationOnly)->Args({5, 10})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
