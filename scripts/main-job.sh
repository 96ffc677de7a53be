#!/usr/bin/env bash
# The main job of `make run`: the case study checked and verified, drawn, then its controller
# generated and simulated, then all of it in one HTML report (its path is the last line).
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
# The earlier, faulty design: R3 and R4 must FAIL (exit 1), with the paper's counter-example.
echo
echo "== robochart verify examples/exploration-robot-v1   (expected: R3 and R4 fail)"
"$bin" verify examples/exploration-robot-v1 --no-warnings
v1=$?
if [ "$v1" -eq 1 ]; then
  echo "(as expected: the earlier design breaks R3 and R4)"
else
  echo "UNEXPECTED: verify of the earlier design exited with $v1 (expected 1: some properties fail)"
  status=1
fi
# The pictures of the case study's machines, operation, controller and module.
echo
echo "== robochart diagram examples/exploration-robot -o build/diagrams"
"$bin" diagram examples/exploration-robot -o build/diagrams --no-warnings || status=1
# The controller on the simulated e-puck: generate, build (cached), run, check the trace.
echo
echo "== robochart simulate examples/exploration-robot --scenario examples/exploration-robot/scenarios/default.json -o build/simulation"
"$bin" simulate examples/exploration-robot --scenario examples/exploration-robot/scenarios/default.json \
  -o build/simulation --no-warnings || status=1
# One page with all of it: both designs' diagrams, verdicts and counter-examples, the code, and
# the simulation of the default scenario. Its path is the last line, to open in a browser.
echo
echo "== robochart report examples/exploration-robot examples/exploration-robot-v1 -o build/report --scenario examples/exploration-robot/scenarios/default.json"
report=$("$bin" report examples/exploration-robot examples/exploration-robot-v1 -o build/report \
  --scenario examples/exploration-robot/scenarios/default.json 2>/dev/null) || status=1
echo "the case study's report (diagrams, verdicts, counter-examples, code, simulation; opens offline):"
echo "${report:-build/report/index.html (not written)}"
exit $status
