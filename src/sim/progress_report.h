// Progress of a long run, for `robochart simulate` to draw a bar on a terminal. The simulation
// runs inside the generated controller program, so the bar's data must cross a process
// boundary: simulate opens a pipe and names its write end in ROBOCHART_PROGRESS_FD; every
// Simulation then writes lines "CYCLE/TOTAL\n" to it, at most one per interval of wall-clock
// time. Without the variable nothing is written. The lines never reach the run's files, so the
// outputs stay byte-identical however fast the machine is.
#pragma once

#include <chrono>
#include <optional>

namespace rc::sim {

class ProgressReport {
 public:
  // No reporting.
  ProgressReport() = default;
  // Reports to an open file descriptor, at most once per `interval`.
  ProgressReport(int fd, std::chrono::milliseconds interval);
  // The descriptor of ROBOCHART_PROGRESS_FD, at most ten lines a second; none when unset or
  // not a number.
  static ProgressReport fromEnvironment();

  // Called after each cycle: `done` cycles of `total` are over. The first report comes one
  // interval after construction, so a short run writes nothing.
  void cycleDone(int done, int total);

 private:
  std::optional<int> fd_;
  std::chrono::milliseconds interval_{100};
  std::chrono::steady_clock::time_point next_{};
};

}  // namespace rc::sim
