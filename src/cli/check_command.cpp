// `robochart check PATH...`: the front end with compiler-style diagnostics.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "sema/driver.h"

namespace rc::cli {

namespace {
struct CheckOptions {
  std::vector<std::string> paths;
  std::string format = "text";
  bool noWarnings = false;
};

int runCheck(const CheckOptions& opt) {
  auto project = sema::checkPaths(opt.paths);
  if (!project->ioErrors.empty()) {
    for (const auto& e : project->ioErrors) fmt::print(stderr, "robochart: error: {}\n", e);
    return kExitUsage;
  }
  const auto& diags = project->diags;
  if (opt.format == "json") {
    std::vector<Diagnostic> shown;
    for (const auto& d : diags.all())
      if (!(opt.noWarnings && d.severity == Severity::Warning)) shown.push_back(d);
    std::cout << renderJson(project->sources, shown) << "\n";
  } else {
    bool color = isatty(fileno(stderr));
    for (const auto& d : diags.all()) {
      if (opt.noWarnings && d.severity == Severity::Warning) continue;
      std::fputs(renderText(project->sources, d, color).c_str(), stderr);
    }
    size_t files = 0;
    for (const auto& f : project->model.files)
      if (!project->model.isBuiltin(f.get())) ++files;
    fmt::print(stderr, "{}: {} ({} file{} checked)\n", diags.hasErrors() ? "check failed" : "check passed",
               renderSummary(diags.errorCount(), diags.warningCount()), files, files == 1 ? "" : "s");
  }
  return diags.hasErrors() ? kExitModelErrors : kExitOk;
}
}  // namespace

void addCheckCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check", "Parse and validate a project (files and folders)");
  cmd->add_option("paths", opt->paths, "model files (.rct, .assertions) and folders")->required();
  cmd->add_option("--format", opt->format, "output format")->check(CLI::IsMember({"text", "json"}));
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print warnings");
  cmd->callback([opt, &run] { run = [opt] { return runCheck(*opt); }; });
}

}  // namespace rc::cli
