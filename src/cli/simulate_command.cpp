// `robochart simulate PATH... --scenario FILE -o DIR [--module NAME] [--platform DIR] [--set N=V]`:
// generates the module's controller code, compiles it with the platform code (by default the
// project's `platform/` folder) and the embedded simulator (src/sim, Box2D) into one program —
// cached: an unchanged project is not rebuilt — runs it on the scenario, and writes the files of
// decisions.md §9 into DIR: trace.txt (checked at once with the concrete replay of `conform`),
// run.csv, trajectory.svg, timeline.svg and summary.json.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/simulate_progress.h"
#include "cli/simulator_sources.h"
#include "verify/build.h"
#include "cli/verify_progress.h"
#include "cli/verify_project.h"
#include "verify/target.h"
#include "codegen/codegen.h"
#include "semantics/replay.h"
#include "sim/scenario.h"
#include "syntax/diagnostics.h"
#include "common/json_text.h"

namespace fs = std::filesystem;

namespace rc::cli {

namespace {

struct SimulateOptions {
  std::vector<std::string> paths;
  std::string scenario;
  std::string output;
  std::string module;
  std::string platform;
  std::vector<std::string> sets;
  bool noWarnings = false;
  int trials = 0;
};

int fail(const std::string& message, int status) {
  fmt::print(stderr, "robochart simulate: error: {}\n", message);
  return status;
}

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

// Runs the controller program on `scenario` for `cycles` cycles, writing its files into `dir`
// (trace.txt from the program, the others from the simulator at its end); its exit status. On a
// terminal a progress bar shows the cycles run (simulate_progress.h).
int runController(const fs::path& program, const fs::path& scenario, const fs::path& dir, int cycles, bool quiet,
                  const ProgressLabel& label = {}) {
  return runWithProgress(fmt::format("ROBOCHART_SCENARIO={} ROBOCHART_OUT={} {} --fast --quiet --cycles {} --trace {}",
                                quote(fs::absolute(scenario).string()), quote(dir.string()), quote(program.string()),
                                cycles, quote((dir / "trace.txt").string())),
                         quiet, label);
}

// The events of a trace file, one per line.
std::vector<std::string> readEvents(const fs::path& trace) {
  std::vector<std::string> events;
  std::ifstream in(trace);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) events.push_back(line);
  return events;
}

// --- trials: one run per seed, and a table -------------------------------------------------

struct TrialContext {
  const SimulateOptions& opt;
  semantics::RoboChartSystem& model;  // the module's timed semantics, concrete values
  fs::path program;
  fs::path out;
  bool interrupted = false;  // set by runTrials when Ctrl-C or SIGTERM stopped it
};

// A controller run that ended because the user interrupted it (std::system ignores SIGINT in
// this process while the controller runs, so the controller's own death is the sign).
bool stoppedByUser(int status) {
  return status == 128 + SIGINT || status == 128 + SIGTERM || interrupted();
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct TrialRow {
  int seed = 0;
  bool found = false;
  int foundCycle = -1;
  int collisions = 0;
  int headOnCollisions = 0;  // driving forward into an obstacle, wall or robot (R3 says: never)
  int cmdCycle = -1;
  int cyclesToStop = -1;  // from the cmd cycle to the first cycle with both wheels still
  bool conforms = false;
};

// The first cycle at or after `from` in which both wheels stand still (run.csv columns 6, 7).
int firstStillCycle(const std::string& csv, int from) {
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream cell(line);
    for (std::string c; std::getline(cell, c, ',');) cells.push_back(c);
    if (cells.size() < 8) continue;
    const int cycle = std::atoi(cells[0].c_str());
    if (cycle >= from && std::atof(cells[6].c_str()) == 0.0 && std::atof(cells[7].c_str()) == 0.0) return cycle;
  }
  return -1;
}

bool runTrials(TrialContext& t) {
  nlohmann::json base = nlohmann::json::parse(readFile(t.opt.scenario), nullptr, false);
  if (base.is_discarded()) return false;  // (it parsed before; the file changed meanwhile)
  std::vector<TrialRow> rows;
  const bool tty = progressBarWanted();
  for (int seed = 1; seed <= t.opt.trials; ++seed) {
    if (interrupted()) {
      t.interrupted = true;
      break;
    }
    if (tty) fmt::print(stderr, "\rsimulate: trial {}/{}", seed, t.opt.trials);
    // The seed moves the random obstacles and the noise; explicit obstacles stay.
    nlohmann::json scenario = base;
    scenario["seed"] = seed;
    if (scenario.contains("obstacles"))
      for (auto& o : scenario["obstacles"])
        if (o.contains("random")) o["random"]["seed"] = seed;
    const fs::path dir = t.out / "trials" / fmt::format("seed-{}", seed);
    std::error_code ec;
    fs::create_directories(dir, ec);
    std::ofstream(dir / "scenario.json") << jsonText(scenario, 2) << "\n";
    const int cycles = scenario.value("duration", 600);
    const int status = runController(t.program, dir / "scenario.json", dir, cycles, true, {seed, t.opt.trials});
    if (stoppedByUser(status)) {
      t.interrupted = true;  // this trial did not finish: the table holds the ones that did
      break;
    }
    TrialRow row;
    row.seed = seed;
    semantics::ReplayResult replay = semantics::replayTrace(t.model, readEvents(dir / "trace.txt"));
    row.conforms = status == 0 && replay.error.empty() && replay.conforms;
    nlohmann::json summary = nlohmann::json::parse(readFile(dir / "summary.json"), nullptr, false);
    if (!summary.is_discarded() && summary.contains("robots") && !summary["robots"].empty()) {
      const auto& robot = summary["robots"][0];
      row.collisions = robot.value("collisions", 0);
      row.headOnCollisions = robot.value("head_on_collisions", 0);
      if (robot.contains("events")) {
        const auto& ev = robot["events"];
        if (ev.contains("found")) {
          row.found = true;
          row.foundCycle = ev["found"].value("first_cycle", -1);
        }
        if (ev.contains("cmd")) row.cmdCycle = ev["cmd"].value("first_cycle", -1);
      }
    }
    if (row.cmdCycle >= 0) {
      const int still = firstStillCycle(readFile(dir / "run.csv"), row.cmdCycle);
      row.cyclesToStop = still < 0 ? -1 : still - row.cmdCycle;
    }
    rows.push_back(row);
  }
  if (tty) fmt::print(stderr, "\r\033[K");
  std::string csv =
      "seed,found,found_cycle,collisions,head_on_collisions,cmd_cycle,cycles_from_cmd_to_stop,trace_conforms\n";
  int found = 0, collisions = 0, headOn = 0, conforming = 0, worstStop = -1;
  long foundCycles = 0;
  for (const auto& r : rows) {
    csv += fmt::format("{},{},{},{},{},{},{},{}\n", r.seed, r.found ? "yes" : "no", r.foundCycle, r.collisions,
                       r.headOnCollisions, r.cmdCycle, r.cyclesToStop, r.conforms ? "yes" : "no");
    if (r.found) {
      ++found;
      foundCycles += r.foundCycle;
    }
    collisions += r.collisions;
    headOn += r.headOnCollisions;
    if (r.conforms) ++conforming;
    worstStop = std::max(worstStop, r.cyclesToStop);
  }
  std::ofstream(t.out / "trials.csv") << csv;
  fmt::print("simulate: {} trials: station found in {} (mean cycle {}), {} collision{} ({} head-on), cmd to standstill "
             "at most {} cycle{}, {} of {} traces conform\n",
             rows.size(), found, found ? std::to_string(foundCycles / found) : std::string("-"), collisions,
             collisions == 1 ? "" : "s", headOn, worstStop, worstStop == 1 ? "" : "s", conforming, rows.size());
  fmt::print("wrote {}\n", (t.out / "trials.csv").string());
  return conforming == static_cast<int>(rows.size());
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

int runSimulate(const SimulateOptions& opt) {
  std::string error;
  auto cliSets = parseSetPairs(opt.sets, error);
  if (!cliSets) return fail(error, kExitUsage);
  rc::sim::ScenarioLoad scenario = rc::sim::loadScenarioFile(opt.scenario);
  if (!scenario.scenario) {
    for (const auto& e : scenario.errors) fmt::print(stderr, "{}\n", e.toString());
    return kExitUsage;
  }
  std::vector<std::string> projectPaths;
  auto project = loadProjectForChecking(opt.paths, false, opt.noWarnings, nullptr, opt.module, &projectPaths);
  if (!project) return kExitUsage;
  const ast::Decl* module =
      opt.module.empty() ? onlyModule(project->model, error) : resolveTarget(project->model, opt.module, error);
  if (!module) return fail(error, kExitUsage);

  // Constants: the scenario's, then --set (decisions.md §9).
  std::vector<std::pair<std::string, std::string>> sets;
  for (const auto& [name, value] : scenario.scenario->constants.items()) sets.emplace_back(name, constantText(value));
  sets.insert(sets.end(), cliSets->begin(), cliSets->end());

  // The module's timed semantics with concrete values: the scenario's inputs must be its events,
  // and the run's trace is replayed on it.
  BuildRequest request;
  request.element = module;
  request.timed = true;
  request.sets = sets;
  request.roots = rootFolders(projectPaths);
  request.domain = semantics::DomainKind::Concrete;
  BuiltSystem built = buildElementSystem(*project, request);
  if (!built.system) return fail(built.error, kExitUsage);
  if (!checkScenarioInputs(opt.scenario, *scenario.scenario, *built.system)) return kExitUsage;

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
  options.platformDir = fs::absolute(platform).lexically_normal().string();
  codegen::GeneratedProject generated;
  DiagnosticEngine diags;
  const bool ok = codegen::generateModule(project->model, *module, options, generated, diags);
  for (const auto& d : diags.all())
    if (d.severity == Severity::Error || !opt.noWarnings) std::fputs(renderText(project->sources, d, false).c_str(), stderr);
  if (!ok) return kExitModelErrors;
  for (auto& f : generated.files)
    if (f.path == "CMakeLists.txt") f.text += simulatorCMake(generated.programName);
  for (const auto& [name, text] : simulatorSources())
    generated.files.push_back({"simulator/" + std::string(name), std::string(text), false});

  // The program, built in a cache folder named by the hash of everything it is made of (the
  // generated files, the simulator, the platform code): an unchanged project is not rebuilt,
  // whichever output folder the run writes to.
  std::error_code ec;
  fs::create_directories(opt.output, ec);
  const fs::path out = fs::absolute(opt.output).lexically_normal();
  const fs::path cache = cacheFolder() / fmt::format("{}-{:016x}", generated.programName, contentHash(generated, options.platformDir));
  const fs::path source = cache / "src";
  const fs::path binary = cache / "bin";
  std::vector<std::string> written, kept, errors;
  // The cache is robochart's own folder (made by older versions without the manifest too).
  codegen::writeProject(generated, source.string(), codegen::WriteOptions{.force = true}, written, kept, errors);
  for (const auto& e : errors) fmt::print(stderr, "robochart simulate: error: {}\n", e);
  if (!errors.empty()) return kExitUsage;
  if (!fs::exists(binary / "CMakeCache.txt")) {
    fmt::print(stderr, "simulate: configuring the controller program ({})\n", binary.string());
    if (runCommand(fmt::format("cmake -S {} -B {} -DCMAKE_BUILD_TYPE=Release", quote(source.string()), quote(binary.string())),
                   true) != 0)
      return fail(fmt::format("configuring {} failed: run `cmake -S {} -B {}` to see why", source.string(),
                              source.string(), binary.string()),
                  kExitModelErrors);
  }
  fmt::print(stderr, "simulate: building {} ({} generated file{} changed)\n", generated.programName, written.size(),
             written.size() == 1 ? "" : "s");
  const unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  if (runCommand(fmt::format("cmake --build {} --parallel {}", quote(binary.string()), jobs), true) != 0)
    return fail(fmt::format("building the controller failed: run `cmake --build {}` to see the compiler's messages",
                            binary.string()),
                kExitModelErrors);

  // The run.
  const fs::path trace = out / "trace.txt";
  const int cycles = scenario.scenario->durationCycles;
  fmt::print(stderr, "simulate: running {} cycles of {:.0f} ms\n", cycles, scenario.scenario->cycleSeconds * 1000);
  installInterruptFlag();  // Ctrl-C between trials is seen at once
  const int status = runController(binary / generated.programName, opt.scenario, out, cycles, false);
  if (stoppedByUser(status)) return fail("interrupted during the run", kExitInterrupted);
  if (status == 2 || status >= 128) return fail(fmt::format("the controller program stopped (status {})", status), kExitModelErrors);

  // The trace, replayed on the module's timed semantics with concrete values.
  const std::vector<std::string> events = readEvents(trace);
  semantics::ReplayResult replay = semantics::replayTrace(*built.system, events);
  const bool conforms = replay.error.empty() && replay.conforms;
  const auto tocks = std::count(events.begin(), events.end(), std::string("tock"));
  fmt::print("simulate: {} cycles run, {} events; the trace {}\n", tocks, events.size() - tocks,
             conforms ? "is a trace of the model (robochart conform)"
                      : replay.error.empty()
                            ? fmt::format("does NOT conform: event {} '{}' is not allowed there", replay.accepted + 1,
                                          replay.rejected)
                            : "could not be checked: " + replay.error);
  if (status == 1) fmt::print("simulate: the controller reported missed deadlines (see above)\n");
  if (status == 3) fmt::print("simulate: the controller stopped on a livelock (too many steps in one cycle)\n");
  fmt::print("wrote {}\n", (out / "trace.txt").string());
  for (const char* f : {"run.csv", "trajectory.svg", "timeline.svg", "summary.json"})
    if (fs::exists(out / f)) fmt::print("wrote {}\n", (out / f).string());
  bool allGood = conforms && status == 0;
  if (opt.trials > 0) {
    TrialContext context{opt, *built.system, binary / generated.programName, out};
    allGood = runTrials(context) && allGood;
    if (context.interrupted) {
      fmt::print(stderr, "simulate: interrupted; trials.csv holds the trials that finished\n");
      return kExitInterrupted;
    }
  }
  return allGood ? kExitOk : kExitModelErrors;
}

}  // namespace

void addSimulateCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run a module's generated controller on the simulated robot");
  cmd->add_option("paths", opt->paths, "model files and folders")->required();
  cmd->add_option("--scenario", opt->scenario, "the scenario (JSON, docs/simulate.md)")->required();
  cmd->add_option("-o,--output", opt->output, "the folder for trace.txt, run.csv and the pictures")->required();
  cmd->add_option("--module", opt->module, "the module (default: the project's only module)");
  cmd->add_option("--platform", opt->platform, "the platform code (default: the project's platform/ folder)");
  cmd->add_option("--set", opt->sets, "NAME=VALUE: a constant, after the scenario's");
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print the model's warnings");
  cmd->add_option("--trials", opt->trials, "also run seeds 1..N (random obstacles, noise) and write trials.csv")
      ->check(CLI::Range(0, 100000));
  cmd->callback([opt, &run] { run = [opt] { return runSimulate(*opt); }; });
}

}  // namespace rc::cli
