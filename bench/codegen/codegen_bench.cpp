// Nanoseconds per control cycle of the exploration robot's Movement machine (issue 6): the code
// `robochart generate` writes, a hand-written enum/switch version and a Boost.Statechart version,
// all driven with the same seeded input through the same counting no-op platform. Before timing,
// the three must have done the same work (same operation calls, in the same cycles, with the
// same arguments); otherwise the program stops with status 1. Aim: generated within 1.5x of the
// switch, and at least 10x faster than Boost.Statechart. A fourth run makes only the platform
// calls every variant makes each cycle: the platform's share, so the script can also compare
// what each machine costs on its own.
#include <benchmark/benchmark.h>

#include <cinttypes>
#include <cstdio>

#include "movement_variants.h"

namespace {

using namespace rc::bench;

const std::vector<Mission>& missions() {
  static const std::vector<Mission> all = makeMissions(kInputSeed);
  return all;
}

void printLog(const char* name, const CallLog& log) {
  std::fprintf(stderr,
               "%-10s cycles %" PRIu64 " sense %" PRIu64 " actuate %" PRIu64 " operations %" PRIu64
               " terminations %" PRIu64 " reports %" PRIu64 " checksum %016" PRIx64 " (polls %" PRIu64 ")\n",
               name, log.cycles, log.senses, log.actuates, log.operations, log.terminations, log.reports,
               log.checksum, log.polls);
}

// The variants agree, and the input exercised the machine: every mission ended on `cmd`, and
// some entries missed their deadline (no odometer reading).
bool variantsAgree() {
  const CallLog generated = runGenerated(missions());
  const CallLog handWritten = runSwitch(missions());
  const CallLog statechart = runStatechart(missions());
  const bool agree = generated.sameWorkAs(handWritten) && generated.sameWorkAs(statechart) &&
                     generated.terminations == missions().size() && generated.reports > 0;
  if (!agree) {
    std::fprintf(stderr, "bench_codegen: the three variants did different work:\n");
    printLog("generated", generated);
    printLog("switch", handWritten);
    printLog("statechart", statechart);
  } else {
    printLog("all agree:", generated);
  }
  return agree;
}

template <CallLog (*Run)(const std::vector<Mission>&)>
void runVariant(benchmark::State& state) {
  CallLog last;
  for (auto _ : state) {
    last = Run(missions());
    benchmark::DoNotOptimize(last.checksum);
  }
  state.counters["cycles"] = static_cast<double>(last.cycles);  // per iteration
  state.counters["operations"] = static_cast<double>(last.operations);
  state.counters["polls"] = static_cast<double>(last.polls);
  state.counters["ns_per_cycle"] = benchmark::Counter(static_cast<double>(last.cycles),
                                                      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK_TEMPLATE(runVariant, runGenerated)->Name("BM_Movement/generated");
BENCHMARK_TEMPLATE(runVariant, runSwitch)->Name("BM_Movement/switch");
BENCHMARK_TEMPLATE(runVariant, runStatechart)->Name("BM_Movement/statechart");
BENCHMARK_TEMPLATE(runVariant, runPlatform)->Name("BM_Movement/platform");

}  // namespace

int main(int argc, char** argv) {
  if (!variantsAgree()) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
