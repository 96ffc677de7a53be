// `robochart verify PATH... [--assertions FILE...]`: runs the assertions of a project with the
// checks of src/check/ (decisions.md §5) and reports them as text or as the JSON of §6.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <thread>

#include "cli/commands.h"
#include "verify/assertions.h"
#include "cli/verify_junit.h"
#include "cli/verify_progress.h"
#include "verify/checks.h"
#include "cli/verify_project.h"
#include "cli/verify_report.h"
#include "cli/verify_side_by_side.h"
#include "sema/project.h"
#include "syntax/diagnostics.h"
#include "common/json_text.h"

namespace rc::cli {

namespace {

struct VerifyOptions {
  std::vector<std::string> paths;
  std::vector<std::string> assertionFiles;
  std::string format = "text";
  std::vector<std::string> sets;
  std::uint64_t maxStates = 0;
  std::string maxMemory;
  unsigned threads = 0;  // 0: one per core
  std::size_t minParallelBatch = 0;  // 0: the library's default (hidden option, for tests)
  bool oneAtATime = false;  // hidden, for tests: assertions one after the other, each on every thread
  bool noWarnings = false;
  bool allowEmpty = false;
  bool noReduction = false;
  bool noMoveCache = false;
  bool noPersistentSets = false;
  bool compactStates = false;
  std::vector<std::string> only;
};

// A usage problem: the message on stderr and, with --format json, an empty report saying why.
int usage(const std::string& message, bool json) {
  fmt::print(stderr, "robochart verify: error: {}\n", message);
  if (json) {
    auto out = renderJsonReport({}, 0.0);
    out["error"] = message;
    std::cout << jsonText(out, 2) << "\n";
  }
  return kExitUsage;
}

// One project. `label` is empty when the command line is one project; otherwise a header
// names the project, `--only` skips names the project does not have, and with `json` the
// report (or the model's diagnostics) goes to `jsonOut` instead of stdout; with `junit` the
// results are appended there for the one JUnit document of the command.
int verifyOne(const VerifyOptions& opt, const std::vector<std::string>& paths,
              const std::vector<std::string>& assertionFiles, const std::string& label,
              nlohmann::ordered_json* jsonOut, std::vector<JUnitProject>* junit = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  const bool json = opt.format == "json";
  std::string error;
  auto sets = parseSetPairs(opt.sets, error);
  if (!sets) return usage(error, json);
  std::size_t maxMemory = 0;
  if (!opt.maxMemory.empty()) {
    auto parsed = parseMemorySize(opt.maxMemory);
    if (!parsed)
      return usage(fmt::format("--max-memory expects a size such as 2G, 500M or 64K, got '{}'", opt.maxMemory), json);
    maxMemory = *parsed;
  }
  if (!label.empty() && !json && !junit) {
    std::cout << "project " << label << ":\n";
    std::cout.flush();
  }
  std::vector<std::string> loadPaths = paths;
  loadPaths.insert(loadPaths.end(), assertionFiles.begin(), assertionFiles.end());
  std::string modelJson;
  auto project = loadProjectForChecking(loadPaths, json, opt.noWarnings, jsonOut ? &modelJson : nullptr);
  if (!project) {
    if (jsonOut) {
      (*jsonOut)["project"] = label;
      if (!modelJson.empty()) {
        const nlohmann::ordered_json parsed = nlohmann::ordered_json::parse(modelJson);
        for (auto it = parsed.begin(); it != parsed.end(); ++it) (*jsonOut)[it.key()] = it.value();
      } else
        (*jsonOut)["error"] = "cannot load the project";
    }
    return kExitUsage;
  }

  std::vector<AssertionEntry> entries = collectAssertions(project->model, assertionFiles);
  if (entries.empty() && !opt.allowEmpty) {
    // Nothing verified is not a success: a wrong folder would otherwise look like a proof.
    std::string message = fmt::format(
        "no assertions to verify in {} (no .assertions file, or none with an assertion or a csp 'assert' "
        "line); pass --allow-empty to accept that",
        fmt::join(loadPaths, ", "));
    if (!jsonOut) return usage(message, json);
    fmt::print(stderr, "robochart verify: error: {}\n", message);
    (*jsonOut)["project"] = label;
    (*jsonOut)["error"] = message;
    return kExitUsage;
  }
  if (!opt.only.empty()) {
    std::set<std::string> known;
    for (const auto& e : entries) known.insert(e.name);
    for (const auto& name : opt.only)
      if (!known.count(name) && label.empty()) {
        std::vector<std::string> names(known.begin(), known.end());
        return usage(fmt::format("--only {}: no assertion has this name (the project has: {})", name,
                                 names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))),
                     json);
      }
    const std::set<std::string> wanted(opt.only.begin(), opt.only.end());
    std::erase_if(entries, [&](const AssertionEntry& e) { return !wanted.count(e.name); });
  }

  ProgressDisplay progress;
  std::vector<std::string> warnings;
  VerifySettings settings;
  settings.sets = *sets;
  settings.roots = rootFolders(paths);
  settings.maxStates = opt.maxStates;
  settings.maxMemoryBytes = maxMemory;
  settings.reduce = !opt.noReduction;
  settings.cacheMoves = !opt.noMoveCache;
  settings.persistentSets = !opt.noPersistentSets;
  settings.compactStates = opt.compactStates;
  settings.threads = opt.threads;
  settings.minParallelBatch = opt.minParallelBatch;
  settings.cancel = &installInterruptFlag();
  settings.progress = &progress;
  settings.warnings = &warnings;

  std::vector<AssertionResult> results;
  std::set<std::string> warned;
  // Each distinct instantiation warning once (the same --set applies to all).
  auto printWarnings = [&] {
    for (const auto& w : warnings)
      if (!opt.noWarnings && warned.insert(w).second) fmt::print(stderr, "{}\n", w);
    warnings.clear();
  };
  const unsigned threads = opt.threads != 0 ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  if (threads > 1 && entries.size() > 1 && !opt.oneAtATime) {
    // Several assertions: side by side, one per thread (verify.md "Threads").
    results = verifySideBySide(*project, entries, settings, threads, warnings);
    printWarnings();
  } else {
    for (const auto& entry : entries) {
      results.push_back(interrupted() ? skippedAssertion(entry) : verifyAssertion(*project, entry, settings));
      printWarnings();  // as it happens
    }
  }
  progress.end();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (junit) {
    junit->push_back(JUnitProject{label, results});
  } else if (jsonOut) {
    (*jsonOut)["project"] = label;
    const nlohmann::ordered_json report = renderJsonReport(results, seconds);
    for (auto it = report.begin(); it != report.end(); ++it) (*jsonOut)[it.key()] = it.value();
  } else if (json) {
    std::cout << jsonText(renderJsonReport(results, seconds), 2) << "\n";
  } else {
    std::cout << terminalSafe(renderTextReport(results, seconds));  // messages quote csp text
  }
  std::cout.flush();
  const bool allHold = std::all_of(results.begin(), results.end(),
                                   [](const AssertionResult& r) { return r.verdict == AssertionVerdict::Holds; });
  return allHold ? kExitOk : 1;
}

// A folder holding several Eclipse projects is several projects (verify.md): each is verified
// on its own; the exit status is the worst of them. An `--assertions` file joins the projects
// whose folder holds it (every project when none does).
int runVerify(const VerifyOptions& opt) {
  installInterruptFlag();  // before the project is read: a Ctrl-C then still gives the report
  const auto start = std::chrono::steady_clock::now();
  std::vector<sema::ProjectPaths> projects = sema::splitProjects(opt.paths);
  const bool json = opt.format == "json";
  std::vector<JUnitProject> junitProjects;
  std::vector<JUnitProject>* junit = opt.format == "junit" ? &junitProjects : nullptr;
  // JUnit is one document for the whole command, written when every project is done.
  auto printJUnit = [&](int status) {
    if (junit && (status != kExitUsage || !junitProjects.empty())) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << renderJUnitReport(junitProjects, seconds);
      std::cout.flush();
    }
    return status;
  };
  if (projects.size() == 1) return printJUnit(verifyOne(opt, opt.paths, opt.assertionFiles, "", nullptr, junit));
  auto holds = [](const std::string& folder, const std::string& file) {
    std::error_code ec1, ec2;
    auto dir = std::filesystem::weakly_canonical(folder, ec1);
    auto f = std::filesystem::weakly_canonical(file, ec2);
    if (ec1 || ec2) return false;
    auto [d, fi] = std::mismatch(dir.begin(), dir.end(), f.begin(), f.end());
    return d == dir.end();
  };
  int worst = kExitOk;
  nlohmann::ordered_json all;
  all["projects"] = nlohmann::ordered_json::array();
  for (const auto& p : projects) {
    std::vector<std::string> mine;
    for (const auto& a : opt.assertionFiles) {
      bool anywhere = false;
      for (const auto& q : projects)
        for (const auto& path : q.paths) anywhere = anywhere || holds(path, a);
      bool here = false;
      for (const auto& path : p.paths) here = here || holds(path, a);
      if (here || !anywhere) mine.push_back(a);
    }
    if (!opt.assertionFiles.empty() && mine.empty()) continue;
    nlohmann::ordered_json one;
    int status = verifyOne(opt, p.paths, mine, p.label, json ? &one : nullptr, junit);
    worst = std::max(worst, status);
    if (json) all["projects"].push_back(std::move(one));
  }
  if (json) std::cout << jsonText(all, 2) << "\n";
  return printJUnit(worst);
}

}  // namespace

void addVerifyCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand("verify", "Check the assertions of a project (deadlock, termination, reachability, …)");
  cmd->add_option("paths", opt->paths, "model files and folders")->required();
  cmd->add_option("--assertions", opt->assertionFiles, "check only these .assertions files (added to the project)");
  cmd->add_option("--format", opt->format, "output format")->check(CLI::IsMember({"text", "json", "junit"}));
  cmd->add_option("--set", opt->sets, "NAME=VALUE: a type bound (core_nat={0..3}) or a constant (Stm::c=2)");
  cmd->add_option("--max-states", opt->maxStates, "stop a check after this many states (verdict error)")
      ->check(nonNegativeCount());
  cmd->add_option("--max-memory", opt->maxMemory, "stop a check before the process's memory exceeds SIZE (2G, 500M)");
  cmd->add_option("--threads", opt->threads,
                  "N: search with N threads (default: one per core; 1: sequential); verdicts, state counts and "
                  "counter-examples do not depend on it")
      ->check(CLI::Range(1u, 1024u, "a thread count from 1 to 1024"));
  // Tests: expand even the smallest batches on several threads (results do not change).
  cmd->add_option("--min-parallel-batch", opt->minParallelBatch)->group("");
  // Tests: one assertion at a time, each check on every thread (not side by side).
  cmd->add_flag("--one-at-a-time", opt->oneAtATime)->group("");
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print warnings");
  cmd->add_flag("--no-reduction", opt->noReduction,
                "explore every state: no chasing of local internal steps, no persistent sets, no compression");
  cmd->add_flag("--no-persistent-sets", opt->noPersistentSets,
                "deadlock checks explore every interleaving (the other reductions stay; to compare)");
  cmd->add_flag("--no-move-cache", opt->noMoveCache,
                "compute every state's successors with the interpreter (no memoised machine moves; to compare)");
  cmd->add_flag("--compact-states", opt->compactStates,
                "store each machine's configuration once and states as their numbers: less memory, more time");
  cmd->add_option("--only", opt->only, "check only the assertions with these names");
  cmd->add_flag("--allow-empty", opt->allowEmpty, "a project without assertions succeeds (else exit 2)");
  cmd->callback([opt, &run] { run = [opt] { return runVerify(*opt); }; });
}

}  // namespace rc::cli
