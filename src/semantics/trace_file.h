// Trace files (decisions.md §8, docs/conform.md "Trace files"): one visible event per line, and
// before the first event a header of comment lines that says what run recorded it — the
// project, the module, the type mode and the constants — so that `robochart conform` can replay
// the trace with no more flags than `--trace`. The header is written by generated code (its text
// decided by `generate`, traceHeaderLines) and read back here, by conform, simulate and report.
//
// TraceReader reads a trace line by line through a fixed buffer: memory does not grow with the
// length of the trace, and a line that cannot be an event is reported as soon as it is read.
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rc::semantics {

struct TraceHeader {
  bool present = false;               // the trace began with `# robochart trace`
  std::vector<std::string> projects;  // `# project: PATH`, one line per path
  std::string module;                 // `# module: Pkg::Mod`
  std::string types;                  // `# types: native|exact` (empty: not said)
  // `# set: NAME=VALUE`: what the run was generated with (scenario constants, --set), in order;
  // replaying applies them as --set values, before the command line's own.
  std::vector<std::pair<std::string, std::string>> sets;
  // `# constant: Pkg::Stm::c=VALUE`: every constant the code reads, with the value it ran with
  // (as an event spells values). A record, compared with what the replay instantiates.
  std::vector<std::pair<std::string, std::string>> constants;
};

// The header's lines (without newlines), in the order above. A value holding a line break is
// left out rather than written as two lines.
std::vector<std::string> traceHeaderLines(const TraceHeader& header);

// Reads one comment line's `KEY: VALUE` into `header` (a line of the header block); false when
// it is not a header line robochart knows (a plain comment).
bool readTraceHeaderLine(const std::string& comment, TraceHeader& header);

struct TraceEvent {
  std::string event;     // the event, surrounding blanks removed
  std::size_t line = 0;  // 1-based line of the file
};

class TraceReader {
 public:
  // Lines longer than this are not events (a binary file, a file with no line breaks).
  static constexpr std::size_t kMaxLineBytes = 1 << 20;

  TraceReader();
  ~TraceReader();
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  // Opens `path` (a regular file: a device or a pipe could be read for ever) and reads its
  // header, up to and including the first event. False with `error()` set when the file cannot
  // be read or its first event line is not one event.
  bool open(const std::string& path);
  const TraceHeader& header() const { return header_; }

  // The next event: false at the end of the file or on a line that is not one event (then
  // `error()` is set: "FILE:LINE:COL: …").
  bool next(TraceEvent& out);
  const std::string& error() const { return error_; }
  // Lines read so far.
  std::size_t lines() const { return line_; }

 private:
  enum class Line { Text, End, Error };
  Line readLine(std::string& text);
  // One line classified: an event (true), or a blank or comment line (false, `comment` says).
  bool lineEvent(const std::string& text, TraceEvent& out, bool& comment);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::unique_ptr<char[]> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // unread bytes of buffer_
  std::size_t line_ = 0;
  TraceHeader header_;
  bool pending_ = false;  // the first event, read with the header
  TraceEvent first_;
  std::string error_;
};

}  // namespace rc::semantics
