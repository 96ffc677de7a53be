// Every robochart command, as the hostile-input suite runs it on one case: the arguments, the
// input it reads (animate's script, conform's trace, simulate's scenario) and what its output
// must be (JSON when asked).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hostile/hostile_models.h"

namespace rc::hostile {

struct Invocation {
  std::string label;              // "verify --format json", for messages
  std::vector<std::string> argv;  // argv[0] is the robochart binary
  std::string stdinPath;          // empty: /dev/null
  bool json = false;              // stdout must be one JSON object
  bool printsModelText = false;   // `format` prints the model back, control characters and all
};

// The folders of one case: the project, the inputs the commands read, and their outputs.
struct CaseFolders {
  std::filesystem::path root, project, inputs, outputs;
  explicit CaseFolders(std::filesystem::path r)
      : root(r), project(r / "project"), inputs(r / "inputs"), outputs(r / "outputs") {}
};

// Writes the inputs (trace, animate script, scenario) into `folders.inputs` and returns every
// command on `c`, searches bounded (--max-states, --max-memory, --threads 2) as a careful user
// would run them, so that a run that still exceeds the limits is a defect.
std::vector<Invocation> everyCommand(const HostileCase& c, const CaseFolders& folders, const std::string& robochart);

}  // namespace rc::hostile
