#include "semantics/replay_file.h"

namespace rc::semantics {

FileReplay replayTraceFile(RoboChartSystem& system, TraceReader& trace, const ReplayOptions& options) {
  FileReplay out;
  TraceReplay replay(system, options);
  if (replay.start())
    for (TraceEvent e; trace.next(e);) {
      ++out.events;
      if (e.event == "tock") ++out.tocks;
      if (!replay.step(e.event)) {
        out.rejected = std::move(e);
        break;
      }
    }
  out.readError = trace.error();
  out.result = replay.finish();
  return out;
}

FileReplay replayTraceFile(RoboChartSystem& system, const std::string& path, const ReplayOptions& options) {
  TraceReader trace;
  if (!trace.open(path)) {
    FileReplay out;
    out.readError = trace.error();
    return out;
  }
  return replayTraceFile(system, trace, options);
}

}  // namespace rc::semantics
