// Running one command in a child process under a memory and a wall-time limit, and telling how
// it ended: the hostile-input suite must see a crash, a hang or a runaway allocation as a test
// failure of that one command, not as a dead or swapping test machine.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rc::hostile {

struct ChildLimits {
  // Address space of the child (RLIMIT_AS); 0: none. Sanitizer builds reserve terabytes of
  // shadow memory, so there the limit is on resident memory instead (polled).
  unsigned long long memoryBytes = 2ull << 30;
  double wallSeconds = 60;
  double graceSeconds = 5;  // from SIGTERM at the limit to SIGKILL
  // Run as the user nobody (to make chmod 000 mean something to a test run as root).
  bool asNobody = false;
};

struct ChildOutcome {
  bool started = false;
  std::string startError;    // why it could not be started (execve's error)
  bool exited = false;       // ended by exit(), not by a signal
  int status = -1;           // its exit status when exited
  int signal = 0;            // the signal that killed it otherwise
  bool timedOut = false;     // still running at the wall-time limit (then stopped by us)
  bool overMemory = false;   // resident memory above the limit (then killed by us)
  double seconds = 0;
  std::string out, err;      // what it wrote on stdout and stderr
};

// Runs `argv` (argv[0] a path) with stdin from `stdinPath` (/dev/null if empty), stdout and
// stderr captured through files in `scratch`, in a process group of its own (a compiler it
// starts is stopped with it), with extra environment `env` ("NAME=VALUE").
ChildOutcome runLimited(const std::vector<std::string>& argv, const std::string& stdinPath,
                        const std::filesystem::path& scratch, const ChildLimits& limits,
                        const std::vector<std::string>& env = {});

// Whether this test binary, and so the robochart built beside it, has AddressSanitizer.
bool builtWithAddressSanitizer();

}  // namespace rc::hostile
