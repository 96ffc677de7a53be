// `robochart animate PATH... --target NAME [--timed]`: step through an element's behaviour by
// hand, like FDR's animator — the configuration, the numbered enabled transitions, a choice
// read from stdin; `u` undoes, `r` restarts, `t` prints the trace, `q` (or end of input) quits.
// Reads plain lines, so scripts and tests can drive it through a pipe.
#include <fmt/format.h>

#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "check/check_result.h"
#include "cli/commands.h"
#include "verify/build.h"
#include "cli/verify_project.h"
#include "cli/verify_report.h"
#include "verify/target.h"
#include "syntax/diagnostics.h"

namespace rc::cli {

namespace {

struct AnimateOptions {
  std::vector<std::string> paths;
  std::string target;
  bool timed = false;
  std::vector<std::string> sets;  bool noWarnings = false;
};

struct Choice {
  check::Label label;
  std::string target;
};

class Animator {
 public:
  explicit Animator(semantics::RoboChartSystem& system) : system_(system) { restart(); }

  // Returns the exit status when the session ends.
  int loop() {
    for (;;) {
      if (const auto& runtime = system_.runtimeError()) {
        fmt::print("error: {}\n", terminalSafe(*runtime));
        return 1;
      }
      if (changed_) show();
      changed_ = false;
      fmt::print("> ");
      std::fflush(stdout);
      std::string line;
      if (!std::getline(std::cin, line)) {
        fmt::print("\n");
        return kExitOk;
      }
      const std::string command = trim(line);
      if (command == "q") return kExitOk;
      if (command.empty()) continue;
      if (command == "u") undo();
      else if (command == "r") restart();
      else if (command == "t") printTrace();
      else choose(command);
    }
  }

 private:
  static std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
  }

  const std::string& current() const { return history_.empty() ? initial_ : history_.back().target; }

  void restart() {
    history_.clear();
    system_.initialState(initial_);
    refresh();
  }

  void refresh() {
    changed_ = true;
    choices_.clear();
    const std::string state = current();  // a copy: the callback may not keep views
    system_.forEachSuccessor(state, [&](check::Label label, std::string_view target) {
      for (const auto& c : choices_)
        if (c.label == label && c.target == target) return;  // the same transition twice
      choices_.push_back({label, std::string(target)});
    });
  }

  void show() {
    fmt::print("\n{} ({}), step {}\n", system_.elementName(), system_.tockEvent() ? "timed" : "untimed", history_.size());
    for (const auto& m : system_.configuration(current())) fmt::print("  {}\n", terminalSafe(configurationLine(m)));
    if (choices_.empty()) {
      const bool terminated = !history_.empty() && history_.back().label == check::kTick;
      fmt::print("{}\n", terminated ? "terminated (✓): nothing more can happen" : "deadlock: no transition is enabled");
    } else {
      fmt::print("enabled:\n");
      for (std::size_t i = 0; i < choices_.size(); ++i)
        fmt::print("  {}. {}\n", i + 1, terminalSafe(name(choices_[i].label)));
    }
    fmt::print("(number: take it, u: undo, r: restart, t: trace, q: quit)\n");
  }

  std::string name(check::Label label) const {
    return label == check::kTau ? std::string("τ (internal)") : check::labelName(system_, label);
  }

  void choose(const std::string& command) {
    std::size_t used = 0;
    unsigned long n = 0;
    try {
      n = std::stoul(command, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != command.size() || n < 1 || n > choices_.size()) {
      if (choices_.empty()) fmt::print("nothing is enabled: u, r, t or q\n");
      else fmt::print("type a number from 1 to {}, or u, r, t, q\n", choices_.size());
      return;
    }
    history_.push_back(choices_[n - 1]);
    fmt::print("-> {}\n", terminalSafe(name(history_.back().label)));
    refresh();
  }

  void undo() {
    if (history_.empty()) {
      fmt::print("nothing to undo\n");
      return;
    }
    history_.pop_back();
    refresh();
  }

  void printTrace() const {
    std::vector<check::Label> visible;
    for (const auto& c : history_)
      if (c.label != check::kTau) visible.push_back(c.label);
    fmt::print("trace: {}\n", terminalSafe(check::formatTrace(system_, visible)));
  }

  semantics::RoboChartSystem& system_;
  std::string initial_;
  std::vector<Choice> history_;  // the transitions taken, each with the state it led to
  std::vector<Choice> choices_;  // enabled in the current state
  bool changed_ = true;          // the state changed since it was last shown
};

int fail(const std::string& message, int status) {
  fmt::print(stderr, "robochart animate: error: {}\n", terminalSafe(message));
  return status;
}

int runAnimate(const AnimateOptions& opt) {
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
  request.sets = *sets;
  request.roots = rootFolders(projectPaths);
  BuiltSystem built = buildElementSystem(*project, request);
  for (const auto& w : built.warnings) fmt::print(stderr, "{}\n", w);
  if (!built.system) return fail(built.error, 1);
  return Animator(*built.system).loop();
}

}  // namespace

void addAnimateCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<AnimateOptions>();
  CLI::App* cmd = app.add_subcommand("animate", "Step through an element's behaviour interactively");
  cmd->add_option("paths", opt->paths, "model files and folders")->required();
  cmd->add_option("--target", opt->target, "the state machine, operation, controller or module")->required();
  cmd->add_flag("--timed", opt->timed, "the timed (tock-CSP) semantics instead of the untimed one");
  cmd->add_option("--set", opt->sets, "NAME=VALUE: a type bound (core_nat={0..3}) or a constant (Stm::c=2)");
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print the model's warnings");
  cmd->callback([opt, &run] { run = [opt] { return runAnimate(*opt); }; });
}

}  // namespace rc::cli
