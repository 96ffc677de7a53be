#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer target with clang and runs it, seeded with the corpus models.
# FUZZ_SECONDS (default 60) bounds the whole run; new interesting inputs go to fuzz-corpus/TARGET/
# (ignored by git). Targets: the front end, the CSP dialect, the scenario reader, the trace replay.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ is not installed (apt-get install clang libclang-rt-14-dev); skipping" >&2
  exit 0
fi
gen=$(command -v ninja >/dev/null && echo "-G Ninja" || true)
CXX=clang++ cmake -S . -B build-fuzz $gen -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRC_FUZZ=ON \
  -DRC_BUILD_TESTS=OFF -DRC_BUILD_BENCH=OFF -DRC_SANITIZE=ON >/dev/null
cmake --build build-fuzz --target fuzz_frontend fuzz_csp fuzz_scenario fuzz_trace -j "$(nproc)"
# Each target gets a quarter of FUZZ_SECONDS and a corpus folder of its own.
seconds=$(( ${FUZZ_SECONDS:-60} / 4 ))
[ "$seconds" -lt 1 ] && seconds=1
shared=()
[ -d ../shared/corpus ] && shared+=(../shared/corpus)
run() {  # run TARGET SEED...
  local target=$1; shift
  mkdir -p "fuzz-corpus/$target"
  build-fuzz/fuzz/fuzz_$target "fuzz-corpus/$target" "$@" -max_total_time="$seconds" \
    -max_len=65536 -timeout=10 -rss_limit_mb=4096 -print_final_stats=1
}
run frontend "${shared[@]}" examples
run csp fuzz/seeds/csp "${shared[@]}"
run scenario examples
run trace fuzz/seeds/trace
