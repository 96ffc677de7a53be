// The trace a run records (decisions.md §8): one visible event per line, in the names the
// robochart semantics gives the module's events (`Pkg::Mod::e.in.3`, `Pkg::Mod::opCall`,
// `tock`), so that `robochart conform` can replay it. Lines are assembled in a fixed buffer:
// recording allocates nothing once the file is open.
#pragma once

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace robochart {

// One event name being assembled: the channel, then `.in`/`.out`, then `.value` per component.
class EventText {
 public:
  explicit EventText(const char* channel) {
    text_[0] = '\0';
    append(channel);
  }
  EventText& append(const char* text) {
    for (; *text && length_ + 1 < sizeof text_; ++text) text_[length_++] = *text;
    text_[length_] = '\0';
    return *this;
  }
  EventText& value(const char* text) {
    append(".");
    return append(text);
  }
  EventText& value(bool b) { return value(b ? "true" : "false"); }
  EventText& value(std::int64_t n) { return append(".").number(n); }
  EventText& value(std::uint64_t n) { return append(".").number(n); }
  EventText& value(double d) { return append(".").number(d); }
  EventText& number(std::int64_t n) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%" PRId64, n);
    return append(buf);
  }
  EventText& number(std::uint64_t n) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%" PRIu64, n);
    return append(buf);
  }
  // As the semantics prints reals: integral values without a fraction, otherwise the shortest
  // spelling that reads back to the same double.
  EventText& number(double d) {
    char buf[64];
    if (d == static_cast<double>(static_cast<std::int64_t>(d)) && d > -1e15 && d < 1e15) {
      std::snprintf(buf, sizeof buf, "%" PRId64, static_cast<std::int64_t>(d));
    } else {
      std::snprintf(buf, sizeof buf, "%.17g", d);
      for (int prec = 1; prec <= 17; ++prec) {
        char probe[64];
        std::snprintf(probe, sizeof probe, "%.*g", prec, d);
        if (std::strtod(probe, nullptr) == d) {
          std::memcpy(buf, probe, sizeof probe);
          break;
        }
      }
    }
    return append(buf);
  }
  const char* str() const { return text_; }

 private:
  char text_[512];  // not zeroed: append() keeps it terminated
  std::size_t length_ = 0;
};

// An event without data.
struct Signal {};

// A value's spelling inside an event name (without the leading dot); generated code adds
// overloads for enumerations and records, data.h for tuples, sequences and sets.
inline void writeValue(EventText&, Signal) {}
inline void writeValue(EventText& e, bool v) { e.append(v ? "true" : "false"); }
inline void writeValue(EventText& e, std::int64_t v) { e.number(v); }
inline void writeValue(EventText& e, std::uint64_t v) { e.number(v); }
inline void writeValue(EventText& e, double v) { e.number(v); }

// The `.value` parts of an event name; data.h adds the other types.
inline void appendValue(EventText&, Signal) {}
inline void appendValue(EventText& e, bool v) { e.value(v); }
inline void appendValue(EventText& e, std::int64_t v) { e.value(v); }
inline void appendValue(EventText& e, std::uint64_t v) { e.value(v); }
inline void appendValue(EventText& e, double v) { e.value(v); }

class TraceRecorder {
 public:
  TraceRecorder() = default;
  ~TraceRecorder() { close(); }
  TraceRecorder(const TraceRecorder&) = delete;
  TraceRecorder& operator=(const TraceRecorder&) = delete;

  // "-" writes to standard output; an empty path records nothing.
  bool open(const char* path) {
    close();
    if (!path || !*path) return true;
    if (std::strcmp(path, "-") == 0) {
      file_ = stdout;
      return true;
    }
    file_ = std::fopen(path, "w");
    owned_ = file_ != nullptr;
    return file_ != nullptr;
  }
  // False when some of the trace could not be written (a full disk, /dev/full, a closed pipe):
  // the run must then not claim success.
  bool close() {
    bool ok = true;
    if (file_) {
      ok = std::fflush(file_) == 0 && !std::ferror(file_);
      if (owned_) ok = std::fclose(file_) == 0 && ok;
    }
    file_ = nullptr;
    owned_ = false;
    return ok;
  }
  void record(const char* event) {
    ++events_;
    if (!file_) return;
    std::fputs(event, file_);
    std::fputc('\n', file_);
  }
  void record(const EventText& e) { record(e.str()); }
  // A header line (`# …`): not an event, so not counted.
  void comment(const char* line) {
    if (!file_) return;
    std::fputs(line, file_);
    std::fputc('\n', file_);
  }
  // Generated code builds an event's text only when it is recorded.
  bool recording() const { return file_ != nullptr; }
  std::uint64_t events() const { return events_; }

 private:
  std::FILE* file_ = nullptr;
  bool owned_ = false;
  std::uint64_t events_ = 0;
};

}  // namespace robochart
