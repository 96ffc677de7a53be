// The progress bar of `robochart simulate` on a terminal. The controller program does the
// simulating, so its progress comes over a pipe: the program's rc::sim::Simulation writes
// "CYCLE/TOTAL" lines to the descriptor named by ROBOCHART_PROGRESS_FD (sim/progress_report.h),
// at most ten a second, and the bar is redrawn on stderr for each. Only when stderr is a
// terminal: in a file or a pipe nothing is drawn, and the run's own files never change.
#pragma once

#include <string>

namespace rc::cli {

struct ProgressLabel {
  int trial = 0;   // 1-based trial number, 0 for the main run
  int trials = 0;  // how many trials
};

// Whether a bar would be drawn (stderr is a terminal).
bool progressBarWanted();

// One line of the bar, without the leading "\r" or the clearing: e.g.
// "simulate: trial 2/5 [##########----------] 300/600 cycles".
std::string progressBarText(const ProgressLabel& label, int cycle, int total);

// Runs `command` with /bin/sh as std::system does (output to /dev/null when `quiet`) and returns
// its exit status (128 when it did not exit normally). When a bar is wanted, the command gets a
// progress pipe and the bar is drawn while it runs and cleared when it ends.
int runWithProgress(const std::string& command, bool quiet, const ProgressLabel& label);

}  // namespace rc::cli
