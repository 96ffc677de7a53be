// A trace file replayed as it is read (conform, simulate, report): TraceReader's events fed to
// TraceReplay one at a time, so memory stays that of the states followed, whatever the trace's
// length, and the reading stops at the first event the model does not allow.
#pragma once

#include <cstddef>
#include <string>

#include "semantics/replay.h"
#include "semantics/trace_file.h"

namespace rc::semantics {

struct FileReplay {
  ReplayResult result;
  std::size_t events = 0;        // events read (up to and including a rejected one)
  std::size_t tocks = 0;         // of which `tock`
  TraceEvent rejected;           // the rejected event and its line (when it does not conform)
  std::string readError;         // the file stopped being a trace there (TraceReader::error)
};

// Replays the events `trace` (opened) has left on `system`.
FileReplay replayTraceFile(RoboChartSystem& system, TraceReader& trace, const ReplayOptions& options = {});

// The same for a file by its path; readError says when it cannot be opened.
FileReplay replayTraceFile(RoboChartSystem& system, const std::string& path, const ReplayOptions& options = {});

}  // namespace rc::semantics
