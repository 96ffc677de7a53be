#!/usr/bin/env bash
# The main job of `make run`: the case study checked (later issues add verify, generate, simulate).
set -uo pipefail
bin=${1:-build/src/cli/robochart}
cd "$(dirname "$0")/.."
echo "== robochart check examples/obstacle-avoidance"
"$bin" check examples/obstacle-avoidance
