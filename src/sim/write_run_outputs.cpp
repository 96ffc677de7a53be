#include <filesystem>
#include <fstream>
#include <system_error>

#include "sim/run_outputs.h"

namespace rc::sim {

WrittenOutputs writeRunOutputs(const Simulation& simulation, const std::string& directory) {
  WrittenOutputs written;
  std::error_code failure;
  std::filesystem::create_directories(directory, failure);
  if (failure) {
    written.error = directory + ": cannot create the output directory: " + failure.message();
    return written;
  }
  const std::pair<const char*, std::string> files[] = {
      {"run.csv", runCsv(simulation)},
      {"trajectory.svg", trajectorySvg(simulation)},
      {"timeline.svg", timelineSvg(simulation)},
      {"summary.json", summaryJson(simulation)},
  };
  for (const auto& [name, text] : files) {
    const std::string path = (std::filesystem::path(directory) / name).string();
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) {
      written.error = path + ": cannot write the file";
      return written;
    }
    written.paths.push_back(path);
  }
  return written;
}

}  // namespace rc::sim
