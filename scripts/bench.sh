#!/usr/bin/env bash
# `make bench`: runs the benchmarks and prints each figure beside its target.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
out=$(mktemp)
"$build/bench/bench_frontend" --benchmark_format=json --benchmark_min_time=0.5 >"$out"
python3 - "$out" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
for b in data["benchmarks"]:
    if b["name"].startswith("BM_LexParse"):
        mbs = b["bytes_per_second"] / 1e6
        print(f"lex+parse: {mbs:8.1f} MB/s over {int(b['files'])} files   (target >= 50 MB/s: {mbs/50:.1f}x the target)")
    if b["name"].startswith("BM_CheckWholeCorpus"):
        s = b["real_time"] / 1000.0
        print(f"check whole corpus: {s*1000:8.1f} ms for {int(b['projects'])} projects   (target < 500 ms: {0.5/s:.1f}x faster than the target)")
PY
"$build/bench/bench_semantics" --benchmark_format=json >"$out"
python3 - "$out" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
print("semantics engine: N machines with counters 0..K in parallel (product state space)")
for b in data["benchmarks"]:
    if not b["name"].startswith("BM_ExploreCounters"):
        continue
    if b.get("error_occurred"):
        print(f"  {b['name']}: ERROR {b.get('error_message', '')}")
        continue
    rate = b["states_per_cpu_s"]
    bps = b["bytes_per_state"]
    print(f"  N={int(b['N']):2d} K={int(b['K']):3d} {'timed  ' if b['timed'] else 'untimed'} D={int(b['D'])}: "
          f"states {int(b['states'])} (expected {int(b['expected_states'])}), "
          f"transitions {int(b['transitions'])} (expected {int(b['expected_transitions'])}), "
          f"state vector {int(b['state_vector_bytes'])} B")
    print(f"      {rate/1e6:6.3f} M states/s per CPU-s (target >= 2 M: {rate/2e6:.2f}x the target), "
          f"{bps:5.1f} B/state visited set (target <= 32 B: {32/bps:.2f}x the target)")
PY
"$build/bench/bench_refinement" --benchmark_format=json --benchmark_filter=BM_Refinement >"$out"
python3 - "$out" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
print("refinement: spec with ~10^5 normal nodes against an implementation with ~10^6 states")
for b in data["benchmarks"]:
    if not b["name"].startswith("BM_Refinement"):
        continue
    rate = b["pairs_per_cpu_s"]
    print(f"  {b['name']}: {int(b['pairs'])} pairs (expected {int(b['expected_pairs'])}), "
          f"{rate/1e6:.2f} M pairs/s per CPU-s (target >= 1 M: {rate/1e6:.2f}x the target), "
          f"{b['bytes_per_pair']:.1f} B/pair")
PY
"$build/bench/bench_sim" --benchmark_format=json --benchmark_min_time=0.5 >"$out"
python3 - "$out" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
print("simulator: simulated seconds per wall-clock second (10 physics sub-steps per 100 ms cycle)")
for b in data["benchmarks"]:
    f = b["realtime_factor"]
    extra = f", {b['robot_realtime_factor']:.0f} robot-seconds/s" if b["robots"] > 1 else ""
    aim = f"   (aim >= 5000x: {f/5000:.2f}x the aim)" if b["robots"] == 1 else ""
    print(f"  {int(b['robots'])} robot{'s' if b['robots'] > 1 else ''}: {f:.0f}x real time{extra}{aim}")
PY
scripts/bench-case-study.sh "$build/src/cli/robochart"
scripts/bench-checker.sh "$build"
scripts/bench-codegen.sh "$build"
rm -f "$out"
