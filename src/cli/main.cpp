// The `robochart` command: one binary, one subcommand per job.
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "common/json_text.h"

namespace {

// Did the user ask for `--format json`? Then even a failure before the command runs (a bad
// option, an internal error) prints one JSON object on stdout.
bool wantsJson(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--format=json") == 0) return true;
    if (std::strcmp(argv[i], "--format") == 0 && i + 1 < argc && std::strcmp(argv[i + 1], "json") == 0) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"robochart — parse, validate, verify, generate and simulate RoboChart models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "robochart 0.1");
  rc::cli::Action run;
  rc::cli::addCheckCommand(app, run);
  rc::cli::addFormatCommand(app, run);
  rc::cli::addVerifyCommand(app, run);
  rc::cli::addExploreCommand(app, run);
  rc::cli::addAnimateCommand(app, run);
  rc::cli::addGenerateCommand(app, run);
  rc::cli::addConformCommand(app, run);
  rc::cli::addSimulateCommand(app, run);
  rc::cli::addDiagramCommand(app, run);
  rc::cli::addReportCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int status = app.exit(e);
    if (status != 0 && wantsJson(argc, argv)) std::cout << rc::jsonText(rc::cli::failureJson(e.what())) << "\n";
    return status == 0 ? 0 : rc::cli::kExitUsage;
  }
  try {
    return run ? run() : rc::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robochart: internal error: %s\n", e.what());
    if (wantsJson(argc, argv)) std::cout << rc::jsonText(rc::cli::failureJson(std::string("internal error: ") + e.what())) << "\n";
    return 3;
  }
}
