#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer target with clang and runs it, seeded with the corpus models.
# FUZZ_SECONDS (default 60) bounds the run; new interesting inputs go to fuzz-corpus/ (ignored by git).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ is not installed (apt-get install clang libclang-rt-14-dev); skipping" >&2
  exit 0
fi
gen=$(command -v ninja >/dev/null && echo "-G Ninja" || true)
CXX=clang++ cmake -S . -B build-fuzz $gen -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRC_FUZZ=ON \
  -DRC_BUILD_TESTS=OFF -DRC_BUILD_BENCH=OFF -DRC_SANITIZE=ON >/dev/null
cmake --build build-fuzz --target fuzz_frontend -j "$(nproc)"
mkdir -p fuzz-corpus
seeds=()
[ -d ../shared/corpus ] && seeds+=(../shared/corpus)
seeds+=(examples)
exec build-fuzz/fuzz/fuzz_frontend fuzz-corpus "${seeds[@]}" -max_total_time="${FUZZ_SECONDS:-60}" \
  -max_len=65536 -timeout=10 -rss_limit_mb=4096 -print_final_stats=1
