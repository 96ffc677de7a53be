// Progress of long checks on stderr (only when stderr is a terminal, at most once a second) and
// Ctrl-C: the first SIGINT sets a flag that every check polls (CheckOptions::cancel), so the
// command stops cleanly and still prints a complete report; a second one kills the process.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

#include "check/check_result.h"
#include "verify/progress.h"

namespace rc::cli {

// Installs the SIGINT and SIGTERM handler (once) and returns the flag it sets. Commands that
// poll the flag install it first thing, so a Ctrl-C during set-up is seen too.
const std::atomic<bool>& installInterruptFlag();
bool interrupted();

class ProgressDisplay final : public verify::CheckProgress {
 public:
  ProgressDisplay();  // enabled iff stderr is a terminal
  // What is being checked, e.g. "A1 (timed)"; clears the previous line.
  void begin(std::string what) override;
  // The callback for CheckOptions::progress.
  void update(const check::Statistics& stats) override;
  // Erases the progress line, if any was drawn.
  void end() override;

 private:
  bool enabled_;
  bool drawn_ = false;
  std::string what_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace rc::cli
