#!/usr/bin/env bash
# The case study's whole properties file verified, timed: the best of five runs of
# `robochart verify examples/exploration-robot` (parse, check, build every system, every
# assertion). The paper reports "a couple of seconds" per property with FDR; our aim is under
# one second for the whole file.
set -euo pipefail
bin=${1:-build/src/cli/robochart}
cd "$(dirname "$0")/.."
python3 - "$bin" <<'PY'
import json, subprocess, sys, time
bin = sys.argv[1]
for example in ["examples/exploration-robot", "examples/exploration-robot-v1"]:
    best = None
    for _ in range(5):
        start = time.perf_counter()
        run = subprocess.run([bin, "verify", example, "--format", "json"], capture_output=True, text=True)
        elapsed = time.perf_counter() - start
        best = elapsed if best is None else min(best, elapsed)
    report = json.loads(run.stdout)
    s = report["summary"]
    n = len(report["assertions"])
    print(f"verify {example}: {best:.2f} s wall for {n} assertions ({s['holds']} hold, {s['fails']} fail), "
          f"{best / n * 1000:.0f} ms per property   (aim < 1 s for the file: {1.0 / best:.1f}x faster than the aim)")
print("(The paper's FDR figure, ~2 s per property, is for its own model, constants and machine: a yardstick,")
print(" not a like-for-like ratio.)")
PY
