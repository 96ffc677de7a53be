#!/usr/bin/env bash
# The main job of `make run`: the case study checked and verified (later issues add generate
# and simulate).
set -uo pipefail
bin=${1:-build/src/cli/robochart}
cd "$(dirname "$0")/.."
status=0
echo "== robochart check examples/obstacle-avoidance"
"$bin" check examples/obstacle-avoidance || status=1
echo
echo "== robochart verify examples/obstacle-avoidance"
"$bin" verify examples/obstacle-avoidance --no-warnings || status=1
for example in examples/exploration-robot; do
  echo
  echo "== robochart check $example"
  "$bin" check "$example" --no-warnings || status=1
  echo
  echo "== robochart verify $example"
  "$bin" verify "$example" --no-warnings || status=1
done
exit $status
