// `robochart explore PATH... --target NAME [--timed] [--dot FILE]`: the size of an element's
// transition system (breadth-first over every reachable state), and its LTS in DOT when small.
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "check/explorer.h"
#include "cli/commands.h"
#include "verify/build.h"
#include "cli/verify_dot.h"
#include "cli/verify_progress.h"
#include "cli/verify_project.h"
#include "verify/target.h"

namespace rc::cli {

namespace {

struct ExploreOptions {
  std::vector<std::string> paths;
  std::string target;
  bool timed = false;
  std::vector<std::string> sets;
  std::string dotFile;
  std::uint64_t maxStates = 0;
  std::uint64_t maxDotStates = 2000;
  unsigned threads = 0;  // 0: one per core
  std::size_t minParallelBatch = 0;  // 0: the library's default (hidden option, for tests)
  bool noWarnings = false;
  bool noMoveCache = false;
};

int fail(const std::string& message, int status) {
  fmt::print(stderr, "robochart explore: error: {}\n", message);
  return status;
}

int runExplore(const ExploreOptions& opt) {
  installInterruptFlag();  // before the project is read
  std::string error;
  auto sets = parseSetPairs(opt.sets, error);
  if (!sets) return fail(error, kExitUsage);
  std::vector<std::string> projectPaths;
  auto project = loadProjectForChecking(opt.paths, false, opt.noWarnings, nullptr, opt.target, &projectPaths);
  if (!project) return kExitUsage;
  const ast::Decl* target = resolveTarget(project->model, opt.target, error);
  if (!target) return fail(error, kExitUsage);

  BuildRequest request;
  request.element = target;
  request.timed = opt.timed;
  request.cacheLocalMoves = !opt.noMoveCache;
  request.sets = *sets;
  request.roots = rootFolders(projectPaths);
  BuiltSystem built = buildElementSystem(*project, request);
  for (const auto& w : built.warnings) fmt::print(stderr, "{}\n", w);
  if (!built.system) return fail(built.error, 1);
  semantics::RoboChartSystem& system = *built.system;
  ThreadedBuild threaded(*project, request, built);

  ProgressDisplay progress;
  progress.begin(opt.target);
  check::CheckOptions options;
  options.maxStates = opt.maxStates;
  options.threads = opt.threads;
  if (opt.minParallelBatch != 0) options.minParallelBatch = opt.minParallelBatch;
  options.cancel = &installInterruptFlag();
  options.progress = [&progress](const check::Statistics& s) { progress.update(s); };
  check::Explorer explorer(threaded.system(), options);
  const bool wantDot = !opt.dotFile.empty();
  std::vector<DotEdge> edges;
  std::uint64_t deadlocked = 0, ticks = 0;
  const auto outcome = explorer.run([&](check::StateId id, std::span<const check::Successor> successors) {
    if (successors.empty()) ++deadlocked;
    for (const auto& s : successors) {
      if (s.label == check::kTick) ++ticks;
      if (wantDot && explorer.store().size() <= opt.maxDotStates) edges.push_back({id, s.target, s.label});
    }
    return false;
  });
  progress.end();
  const check::Statistics stats = explorer.statistics();
  if (outcome == check::Explorer::Outcome::Limited && !interrupted() && threaded.runtimeErrorMet())
    return fail(explorer.limitMessage(), 1);  // on several threads: the earliest state's error
  if (const auto& runtime = system.runtimeError()) return fail(*runtime, 1);
  if (outcome == check::Explorer::Outcome::Limited)
    return fail(interrupted() ? std::string("interrupted") : explorer.limitMessage(), 1);
  fmt::print("{} ({}): {} states, {} transitions, {} BFS levels, {} without transitions, {} ✓ transitions ({:.2f} s)\n",
             system.elementName(), opt.timed ? "timed" : "untimed", stats.states, stats.transitions, stats.plies,
             deadlocked, ticks, stats.seconds);
  if (!wantDot) return kExitOk;
  if (stats.states > opt.maxDotStates)
    return fail(fmt::format("not writing {}: the system has {} states, more than the {} a drawing stays readable "
                            "with (raise the limit with --max-dot-states)",
                            opt.dotFile, stats.states, opt.maxDotStates),
                1);
  std::ofstream out(opt.dotFile, std::ios::binary);
  out << renderDot(system, explorer.store(), edges);
  if (!out) return fail(fmt::format("{}: cannot write the file", opt.dotFile), kExitUsage);
  fmt::print("wrote {}\n", opt.dotFile);
  return kExitOk;
}

}  // namespace

void addExploreCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<ExploreOptions>();
  CLI::App* cmd = app.add_subcommand("explore", "Count the states and transitions of an element (and draw its LTS)");
  cmd->add_option("paths", opt->paths, "model files and folders")->required();
  cmd->add_option("--target", opt->target, "the state machine, operation, controller or module")->required();
  cmd->add_flag("--timed", opt->timed, "the timed (tock-CSP) semantics instead of the untimed one");
  cmd->add_option("--set", opt->sets, "NAME=VALUE: a type bound (core_nat={0..3}) or a constant (Stm::c=2)");
  cmd->add_option("--dot", opt->dotFile, "write the LTS in Graphviz DOT to FILE");
  cmd->add_option("--max-states", opt->maxStates, "stop after this many states");
  cmd->add_option("--threads", opt->threads, "N: explore with N threads (default: one per core; 1: sequential)")
      ->check(CLI::Range(1u, 1024u, "a thread count from 1 to 1024"));
  cmd->add_option("--min-parallel-batch", opt->minParallelBatch)->group("");  // tests
  cmd->add_option("--max-dot-states", opt->maxDotStates, "the largest system --dot draws (default 2000)");
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print the model's warnings");
  cmd->add_flag("--no-move-cache", opt->noMoveCache,
                "compute every state's successors with the interpreter (no memoised machine moves; to compare)");
  cmd->callback([opt, &run] { run = [opt] { return runExplore(*opt); }; });
}

}  // namespace rc::cli
