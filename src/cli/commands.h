// Each subcommand registers itself on the CLI11 app and sets `run` to its action.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace rc::verify {}

namespace rc::cli {

// The commands are front ends of the verification pipeline (src/verify/) and use its names
// (AssertionResult, buildElementSystem, resolveTarget, ...) as their own.
using namespace rc::verify;

// The action of the subcommand the user chose; returns the process exit status.
using Action = std::function<int()>;

void addCheckCommand(CLI::App& app, Action& run);
void addFormatCommand(CLI::App& app, Action& run);
void addVerifyCommand(CLI::App& app, Action& run);
void addExploreCommand(CLI::App& app, Action& run);
void addAnimateCommand(CLI::App& app, Action& run);
void addGenerateCommand(CLI::App& app, Action& run);
void addConformCommand(CLI::App& app, Action& run);
void addSimulateCommand(CLI::App& app, Action& run);
void addDiagramCommand(CLI::App& app, Action& run);
void addReportCommand(CLI::App& app, Action& run);

// What `--format json` prints when a command cannot do its job at all (a usage or I/O problem):
// the shape of `check`'s report, empty, with the reason in "error" (docs/check.md).
nlohmann::ordered_json failureJson(const std::string& message);

// For options that count (--max-states): CLI11 reads "-1" into an unsigned option as the
// largest value, so a negative count would silently mean "no limit". Refused instead.
inline CLI::Validator nonNegativeCount() {
  return CLI::Validator(
      [](std::string& value) {
        return !value.empty() && value.front() == '-' ? "a count cannot be negative (" + value + ")" : std::string();
      },
      "");
}

// Exit statuses shared by the commands (decisions.md §2).
inline constexpr int kExitOk = 0;
inline constexpr int kExitModelErrors = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInterrupted = 130;  // simulate stopped by Ctrl-C or SIGTERM (128 + SIGINT)

}  // namespace rc::cli
