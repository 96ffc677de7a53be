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
rm -f "$out"
