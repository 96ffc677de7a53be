// The per-run files of decisions.md §9 that the simulator itself can produce: run.csv,
// trajectory.svg, timeline.svg and summary.json (trace.txt belongs to the generated code).
// Each writer returns the file's text so tests can compare bytes; writeRunOutputs saves them.
#pragma once

#include <string>
#include <vector>

#include "sim/simulation.h"

namespace rc::sim {

std::string runCsv(const Simulation& simulation);
std::string trajectorySvg(const Simulation& simulation);
std::string timelineSvg(const Simulation& simulation, std::size_t robot = 0);
std::string summaryJson(const Simulation& simulation);

// Writes the four files into directory (created if needed). Returns the paths written; on a
// failure, error says which file could not be written and the list holds those written before.
struct WrittenOutputs {
  std::vector<std::string> paths;
  std::string error;
};
WrittenOutputs writeRunOutputs(const Simulation& simulation, const std::string& directory);

}  // namespace rc::sim
