// The control cycle of a generated program: command-line options, the wall clock, and the
// report of what went wrong during a run (missed deadlines, livelocks).
//
// One cycle is one time unit (`tock`): Sense (the platform delivers this cycle's input events),
// Execute (every machine runs until nothing more can happen without new input or time
// passing), Actuate, then `tock` is recorded and clocks advance.
#pragma once

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "machine.h"

namespace robochart {

struct RunOptions {
  std::uint64_t cycles = 0;          // 0: run until the module terminates (or forever)
  std::uint64_t cycleMillis = 100;   // length of a control cycle
  bool fast = false;                 // as fast as possible instead of against the wall clock
  const char* script = nullptr;      // scripted platform input; null: the user's platform
  const char* trace = nullptr;       // trace file ("-": standard output)
  std::uint64_t maxSteps = 100000;   // moves per cycle before a livelock is reported
  bool quiet = false;                // no reports on standard error
};

inline void printUsage(const char* program) {
  std::fprintf(stderr,
               "usage: %s [--cycles N] [--cycle-ms MS] [--fast] [--script FILE] [--trace FILE]\n"
               "          [--max-steps N] [--quiet]\n"
               "  --cycles N     number of control cycles (default: until the module terminates)\n"
               "  --cycle-ms MS  length of a cycle in milliseconds (default 100)\n"
               "  --fast         do not wait for the wall clock between cycles\n"
               "  --script FILE  run the scripted platform: one line of input events per cycle\n"
               "  --trace FILE   record the trace of visible events (- for standard output)\n"
               "  --max-steps N  moves per cycle before a livelock is reported (default 100000)\n",
               program);
}

// False (after a message) on a bad option; `exitNow` for --help.
inline bool parseRunOptions(int argc, char** argv, RunOptions& o, bool& exitNow) {
  exitNow = false;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    // A whole number of at least `least`: strtoull alone would take "-5" as a huge number.
    auto number = [&](std::uint64_t& out, std::uint64_t least) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: %s needs a number\n", argv[0], a);
        return false;
      }
      const char* v = argv[++i];
      char* end = nullptr;
      errno = 0;
      const unsigned long long n = std::strtoull(v, &end, 10);
      if (*v < '0' || *v > '9' || !end || *end != '\0' || errno == ERANGE || n < least) {
        std::fprintf(stderr, "%s: %s '%s': give a whole number%s\n", argv[0], a, v,
                     least > 0 ? " of at least 1" : "");
        return false;
      }
      out = n;
      return true;
    };
    auto text = [&](const char*& out) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: %s needs a file name\n", argv[0], a);
        return false;
      }
      out = argv[++i];
      return true;
    };
    bool ok = true;
    if (std::strcmp(a, "--cycles") == 0) ok = number(o.cycles, 1);
    else if (std::strcmp(a, "--cycle-ms") == 0) ok = number(o.cycleMillis, 0);
    else if (std::strcmp(a, "--max-steps") == 0) ok = number(o.maxSteps, 1);
    else if (std::strcmp(a, "--script") == 0) ok = text(o.script);
    else if (std::strcmp(a, "--trace") == 0) ok = text(o.trace);
    else if (std::strcmp(a, "--fast") == 0) o.fast = true;
    else if (std::strcmp(a, "--quiet") == 0) o.quiet = true;
    else if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0) {
      printUsage(argv[0]);
      exitNow = true;
      return true;
    } else {
      std::fprintf(stderr, "%s: unknown option '%s'\n", argv[0], a);
      ok = false;
    }
    if (!ok) {
      printUsage(argv[0]);
      return false;
    }
  }
  return true;
}

// Reports on standard error, with the cycle they happened in; counts them for the exit status.
class CycleReporter final : public Reporter {
 public:
  void report(const char* machine, const char* what, const char* where) override {
    ++count_;
    if (quiet_) return;
    if (where && *where)
      std::fprintf(stderr, "cycle %llu: %s: %s (%s)\n", static_cast<unsigned long long>(cycle_), machine, what, where);
    else  // (a data fault of the module: no state to name)
      std::fprintf(stderr, "cycle %llu: %s: %s\n", static_cast<unsigned long long>(cycle_), machine, what);
  }
  void setCycle(std::uint64_t c) { cycle_ = c; }
  void setQuiet(bool q) { quiet_ = q; }
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t cycle_ = 0;
  std::uint64_t count_ = 0;
  bool quiet_ = false;
};

// Waits for the start of the next cycle against a steady clock (no drift accumulates).
class CycleClock {
 public:
  explicit CycleClock(std::uint64_t millis) : period_(millis), next_(std::chrono::steady_clock::now()) {}
  void waitNext() {
    next_ += period_;
    std::this_thread::sleep_until(next_);
  }

 private:
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point next_;
};

}  // namespace robochart
