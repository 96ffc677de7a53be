// `simulate`'s run, shared with `report --scenario` (simulation_run.h): from the project and a
// scenario to the controller program (generated, cached, built), and from one run of it to its
// files and the replay of its trace.
#include "cli/simulation_run.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/simulator_sources.h"
#include "cli/verify_progress.h"
#include "cli/verify_project.h"
#include "codegen/codegen.h"
#include "syntax/diagnostics.h"
#include "verify/target.h"

namespace fs = std::filesystem;

namespace rc::cli {

namespace {

// The only module of the project (when --module is not given).
const ast::Decl* onlyModule(const sema::Model& model, std::string& error) {
  std::vector<const ast::Decl*> modules;
  for (const auto& [decl, name] : model.qualifiedName)
    if (decl && decl->kind == ast::ItemKind::Module && !model.isBuiltin(model.fileOf.count(decl) ? model.fileOf.at(decl) : nullptr))
      modules.push_back(decl);
  if (modules.size() == 1) return modules.front();
  error = modules.empty() ? "the project declares no module to simulate"
                          : "the project declares several modules: choose one with --module";
  return nullptr;
}

// A scenario constant as `--set` spells it: numbers and booleans as JSON prints them.
std::string constantText(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

int runCommand(const std::string& command, bool quiet) {
  const std::string line = quiet ? command + " >/dev/null 2>&1" : command;
  int raw = std::system(line.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

// ROBOCHART_CACHE, else $XDG_CACHE_HOME/robochart, else ~/.cache/robochart, else the temporary folder.
fs::path cacheFolder() {
  if (const char* c = std::getenv("ROBOCHART_CACHE"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "robochart";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "robochart";
  return fs::temp_directory_path() / "robochart-cache";
}

// FNV-1a over the project's files and the platform folder's sources (names and contents).
std::uint64_t contentHash(const codegen::GeneratedProject& project, const std::string& platformDir) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::string_view text) {
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xFF) * 1099511628211ull;  // a separator, so that ("ab","c") differs from ("a","bc")
  };
  for (const auto& f : project.files) {
    mix(f.path);
    mix(f.text);
  }
  std::vector<fs::path> platform;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(platformDir, ec))
    if (e.is_regular_file()) platform.push_back(e.path());
  std::sort(platform.begin(), platform.end());
  for (const auto& p : platform) {
    std::ifstream in(p, std::ios::binary);
    mix(p.filename().string());
    mix(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
  return h;
}

// The lines the simulated program adds to the generated CMake project.
std::string simulatorCMake(const std::string& program) {
  return fmt::format(R"(
# Added by `robochart simulate`: the embedded simulator (src/sim) and Box2D.
find_package(box2d REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
file(GLOB ROBOCHART_SIM_SOURCES "${{CMAKE_CURRENT_SOURCE_DIR}}/simulator/sim/*.cpp")
target_sources({0} PRIVATE ${{ROBOCHART_SIM_SOURCES}})
target_include_directories({0} PRIVATE simulator)
target_link_libraries({0} PRIVATE box2d::box2d nlohmann_json::nlohmann_json fmt::fmt)
set_target_properties({0} PROPERTIES CXX_STANDARD 20)
)",
                     program);
}

// Every scheduled input names an event of the module (`cmd` for `Pkg::Mod::cmd`): an input the
// platform code would never see is a mistake in the scenario, not something to ignore.
bool checkScenarioInputs(const std::string& file, const rc::sim::Scenario& scenario,
                         const semantics::RoboChartSystem& system) {
  std::set<std::string> events;
  for (const std::string& channel : system.channelNames()) {
    const std::size_t colon = channel.rfind("::");
    events.insert(colon == std::string::npos ? channel : channel.substr(colon + 2));
  }
  events.erase("tock");
  bool ok = true;
  // The scenario's own order (inputs are sorted by cycle after reading, so say which by name).
  for (const auto& input : scenario.inputs)
    if (!events.count(input.event)) {
      fmt::print(stderr, "{}: input at cycle {}: '{}' is not an event of module {} (its events: {})\n", file,
                 input.cycle, input.event, system.elementName(), fmt::join(events, ", "));
      ok = false;
    }
  return ok;
}

}  // namespace

int runController(const fs::path& program, const fs::path& scenario, const fs::path& dir, int cycles, bool quiet,
                  const ProgressLabel& label) {
  return runWithProgress(fmt::format("ROBOCHART_SCENARIO={} ROBOCHART_OUT={} {} --fast --quiet --cycles {} --trace {}",
                                quote(fs::absolute(scenario).string()), quote(dir.string()), quote(program.string()),
                                cycles, quote((dir / "trace.txt").string())),
                         quiet, label);
}


// std::system ignores SIGINT in this process while the controller runs, so the controller's
// own death is the sign.
bool stoppedByUser(int status) {
  return status == 128 + SIGINT || status == 128 + SIGTERM || interrupted();
}


int prepareSimulation(const SimulationRequest& opt, PreparedSimulation& prepared) {
  const std::string who = "robochart " + opt.command;
  auto fail = [&](const std::string& message, int status) {
    fmt::print(stderr, "{}: error: {}\n", who, message);
    return status;
  };
  std::string error;
  rc::sim::ScenarioLoad scenario = rc::sim::loadScenarioFile(opt.scenario);
  if (!scenario.scenario) {
    for (const auto& e : scenario.errors) fmt::print(stderr, "{}\n", e.toString());
    return kExitUsage;
  }
  prepared.scenario = *scenario.scenario;
  std::vector<std::string> projectPaths;
  prepared.project = loadProjectForChecking(opt.paths, false, opt.noWarnings, nullptr, opt.module, &projectPaths);
  if (!prepared.project) return kExitUsage;
  const sema::Project& project = *prepared.project;
  const ast::Decl* module =
      opt.module.empty() ? onlyModule(project.model, error) : resolveTarget(project.model, opt.module, error);
  if (!module) return fail(error, kExitUsage);

  // Constants: the scenario's, then --set (decisions.md §9).
  std::vector<std::pair<std::string, std::string>> sets;
  for (const auto& [name, value] : scenario.scenario->constants.items()) sets.emplace_back(name, constantText(value));
  sets.insert(sets.end(), opt.sets.begin(), opt.sets.end());

  // The module's timed semantics with concrete values: the scenario's inputs must be its events,
  // and the run's trace is replayed on it.
  BuildRequest request;
  request.element = module;
  request.timed = true;
  request.sets = sets;
  request.roots = rootFolders(projectPaths);
  request.domain = semantics::DomainKind::Concrete;
  prepared.built = buildElementSystem(project, request);
  if (!prepared.built.system) return fail(prepared.built.error, kExitUsage);
  if (!checkScenarioInputs(opt.scenario, *scenario.scenario, *prepared.built.system)) return kExitUsage;

  std::string platform = opt.platform;
  if (platform.empty()) {
    const std::vector<std::string> roots = rootFolders(projectPaths);
    if (roots.empty()) return fail("give --platform DIR: the platform code of the robot to simulate", kExitUsage);
    platform = (fs::path(roots.front()) / "platform").string();
  }
  if (!fs::is_directory(platform))
    return fail(fmt::format("{}: no platform code there (give --platform DIR)", platform), kExitUsage);

  codegen::GenerateOptions options;
  options.sets = sets;
  options.roots = rootFolders(projectPaths);
  for (const auto& path : projectPaths)  // the trace header names the project (conform reads it)
    options.projectPaths.push_back(fs::absolute(path).lexically_normal().string());
  options.platformDir = fs::absolute(platform).lexically_normal().string();
  codegen::GeneratedProject generated;
  DiagnosticEngine diags;
  const bool ok = codegen::generateModule(project.model, *module, options, generated, diags);
  for (const auto& d : diags.all())
    if (d.severity == Severity::Error || !opt.noWarnings) std::fputs(renderText(project.sources, d, false).c_str(), stderr);
  if (!ok) return kExitModelErrors;
  for (auto& f : generated.files)
    if (f.path == "CMakeLists.txt") f.text += simulatorCMake(generated.programName);
  for (const auto& [name, text] : simulatorSources())
    generated.files.push_back({"simulator/" + std::string(name), std::string(text), false});

  // The program, built in a cache folder named by the hash of everything it is made of (the
  // generated files, the simulator, the platform code): an unchanged project is not rebuilt,
  // whichever output folder the run writes to.
  const fs::path cache = cacheFolder() / fmt::format("{}-{:016x}", generated.programName, contentHash(generated, options.platformDir));
  const fs::path source = cache / "src";
  const fs::path binary = cache / "bin";
  std::vector<std::string> written, kept, errors;
  // The cache is robochart's own folder (made by older versions without the manifest too).
  codegen::writeProject(generated, source.string(), codegen::WriteOptions{.force = true}, written, kept, errors);
  for (const auto& e : errors) fmt::print(stderr, "{}: error: {}\n", who, e);
  if (!errors.empty()) return kExitUsage;
  if (!fs::exists(binary / "CMakeCache.txt")) {
    fmt::print(stderr, "{}: configuring the controller program ({})\n", opt.command, binary.string());
    if (runCommand(fmt::format("cmake -S {} -B {} -DCMAKE_BUILD_TYPE=Release", quote(source.string()), quote(binary.string())),
                   true) != 0)
      return fail(fmt::format("configuring {} failed: run `cmake -S {} -B {}` to see why", source.string(),
                              source.string(), binary.string()),
                  kExitModelErrors);
  }
  fmt::print(stderr, "{}: building {} ({} generated file{} changed)\n", opt.command, generated.programName,
             written.size(), written.size() == 1 ? "" : "s");
  const unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  if (runCommand(fmt::format("cmake --build {} --parallel {}", quote(binary.string()), jobs), true) != 0)
    return fail(fmt::format("building the controller failed: run `cmake --build {}` to see the compiler's messages",
                            binary.string()),
                kExitModelErrors);
  prepared.program = binary / generated.programName;
  return kExitOk;
}

SimulationRun runSimulation(PreparedSimulation& prepared, const std::string& scenarioFile, const fs::path& dir,
                            bool quiet) {
  SimulationRun run;
  std::error_code ec;
  fs::create_directories(dir, ec);
  run.status = runController(prepared.program, scenarioFile, dir, prepared.scenario.durationCycles, quiet);
  if (stoppedByUser(run.status) || run.status == 2 || run.status >= 128) return run;
  // The trace, replayed on the module's timed semantics with concrete values.
  run.replay = semantics::replayTraceFile(*prepared.built.system, (dir / "trace.txt").string());
  run.conforms = run.replay.readError.empty() && run.replay.result.error.empty() && run.replay.result.conforms;
  return run;
}

}  // namespace rc::cli
