// One scenario on the simulated robot, shared by `robochart simulate` and `robochart report
// --scenario`: the module's controller generated with the scenario's constants, compiled with
// the platform code and the embedded simulator (cached by the hash of its inputs), run, and its
// trace replayed on the module's timed semantics with concrete values, as `conform` does.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/simulate_progress.h"
#include "sema/driver.h"
#include "semantics/replay_file.h"
#include "sim/scenario.h"
#include "verify/build.h"

namespace rc::cli {

struct SimulationRequest {
  std::vector<std::string> paths;  // the project
  std::string scenario;            // the scenario file (JSON, docs/sim-library.md)
  std::string module;              // empty: the project's only module
  std::string platform;            // empty: the project's `platform/` folder
  std::vector<std::pair<std::string, std::string>> sets;  // --set, after the scenario's constants
  bool noWarnings = false;
  std::string command = "simulate";  // names the messages: "robochart simulate: error: …"
};

// Everything before a run: the scenario read and checked, the module's semantics (concrete
// values), the controller program built.
struct PreparedSimulation {
  rc::sim::Scenario scenario;
  std::unique_ptr<sema::Project> project;
  verify::BuiltSystem built;          // the module's timed semantics, concrete values
  std::filesystem::path program;      // the controller program
};

// Prepares `request`; messages are printed on stderr. Returns kExitOk, kExitUsage (a bad
// scenario, an unknown module, input or constant, no platform code) or kExitModelErrors (the
// module cannot be generated or the program does not build).
int prepareSimulation(const SimulationRequest& request, PreparedSimulation& out);

// Runs the controller program on `scenario` for `cycles` cycles, writing its files into `dir`
// (trace.txt from the program, the others from the simulator at its end); its exit status. On a
// terminal a progress bar shows the cycles run (simulate_progress.h).
int runController(const std::filesystem::path& program, const std::filesystem::path& scenario,
                  const std::filesystem::path& dir, int cycles, bool quiet, const ProgressLabel& label = {});

// A controller run that ended because the user interrupted it.
bool stoppedByUser(int status);

struct SimulationRun {
  int status = 0;                 // the controller program's exit status (1 missed deadlines, 3 livelock)
  semantics::FileReplay replay;   // DIR/trace.txt replayed on the module
  bool conforms = false;          // read completely, replayed without error, conforming
};

// One run of the prepared program on its scenario into `dir` (created), its trace replayed.
SimulationRun runSimulation(PreparedSimulation& prepared, const std::string& scenarioFile,
                            const std::filesystem::path& dir, bool quiet = false);

}  // namespace rc::cli
