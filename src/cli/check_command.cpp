// `robochart check PATH...`: the front end with compiler-style diagnostics.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "sema/driver.h"
#include "sema/project.h"
#include "common/json_text.h"

namespace rc::cli {

namespace {
struct CheckOptions {
  std::vector<std::string> paths;
  std::string format = "text";
  bool noWarnings = false;
  bool allowEmpty = false;
};

// One project: its diagnostics and summary (text) or its JSON object. Returns the exit status.
int checkOne(const CheckOptions& opt, const std::vector<std::string>& paths, const std::string& label,
             std::string* json) {
  auto project = sema::checkPaths(paths);
  if (!project->ioErrors.empty()) {
    for (const auto& e : project->ioErrors) fmt::print(stderr, "robochart: error: {}\n", e);
    *json = jsonText(failureJson(project->ioErrors.front()));
    return kExitUsage;
  }
  size_t files = 0;
  for (const auto& f : project->model.files)
    if (!project->model.isBuiltin(f.get())) ++files;
  if (files == 0 && !opt.allowEmpty) {
    // Nothing checked is not a pass: a mistyped folder would otherwise look like a clean model.
    std::string message = fmt::format(
        "no model files (.rct, .assertions) found in {}; nothing was checked (pass --allow-empty to accept "
        "an empty project)",
        fmt::join(paths, ", "));
    *json = jsonText(failureJson(message));
    fmt::print(stderr, "robochart check: error: {}\n", message);
    return kExitUsage;
  }
  const auto& diags = project->diags;
  if (opt.format == "json") {
    std::vector<Diagnostic> shown;
    for (const auto& d : diags.all())
      if (!(opt.noWarnings && d.severity == Severity::Warning)) shown.push_back(d);
    *json = renderJson(project->sources, shown);
  } else {
    if (!label.empty()) fmt::print(stderr, "project {}:\n", label);
    bool color = isatty(fileno(stderr));
    for (const auto& d : diags.all()) {
      if (opt.noWarnings && d.severity == Severity::Warning) continue;
      std::fputs(renderText(project->sources, d, color).c_str(), stderr);
    }
    fmt::print(stderr, "{}: {} ({} file{} checked{})\n", diags.hasErrors() ? "check failed" : "check passed",
               renderSummary(diags.errorCount(), diags.warningCount()), files, files == 1 ? "" : "s",
               label.empty() ? "" : " in " + label);
  }
  return diags.hasErrors() ? kExitModelErrors : kExitOk;
}

// A folder holding several Eclipse projects is several projects (check.md): each is checked on
// its own, with its own diagnostics and summary; the exit status is the worst of them.
int runCheck(const CheckOptions& opt) {
  std::vector<sema::ProjectPaths> projects = sema::splitProjects(opt.paths);
  if (projects.size() == 1) {
    std::string json;
    int status = checkOne(opt, projects[0].paths, "", &json);
    if (opt.format == "json") std::cout << json << "\n";
    return status;
  }
  int worst = kExitOk;
  size_t failed = 0;
  nlohmann::ordered_json all;
  all["projects"] = nlohmann::ordered_json::array();
  size_t errors = 0, warnings = 0;
  for (const auto& p : projects) {
    std::string json;
    int status = checkOne(opt, p.paths, p.label, &json);
    worst = std::max(worst, status);
    if (status != kExitOk) ++failed;
    if (opt.format == "json") {
      nlohmann::ordered_json one;
      one["project"] = p.label;
      if (status == kExitUsage) {
        one["error"] = nlohmann::ordered_json::parse(json).value("error", std::string("cannot read the project"));
      } else {
        auto parsed = nlohmann::ordered_json::parse(json);
        for (auto it = parsed.begin(); it != parsed.end(); ++it) one[it.key()] = it.value();
        errors += parsed.value("errors", 0u);
        warnings += parsed.value("warnings", 0u);
      }
      all["projects"].push_back(std::move(one));
    }
  }
  if (opt.format == "json") {
    all["errors"] = errors;
    all["warnings"] = warnings;
    std::cout << jsonText(all) << "\n";
  } else {
    fmt::print(stderr, "{} projects checked: {} passed, {} failed\n", projects.size(), projects.size() - failed,
               failed);
  }
  return worst;
}
}  // namespace

void addCheckCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check", "Parse and validate a project (files and folders)");
  cmd->add_option("paths", opt->paths, "model files (.rct, .assertions) and folders")->required();
  cmd->add_option("--format", opt->format, "output format")->check(CLI::IsMember({"text", "json"}));
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print warnings");
  cmd->add_flag("--allow-empty", opt->allowEmpty, "a project without model files passes (else exit 2)");
  cmd->callback([opt, &run] { run = [opt] { return runCheck(*opt); }; });
}

}  // namespace rc::cli
