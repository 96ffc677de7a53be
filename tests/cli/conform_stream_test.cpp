// `conform` reads its trace as a stream (issue 18 item 14; docs/conform.md, "Trace files"): the
// memory it needs does not grow with the trace. Before, a 50 MB trace whose first line was wrong
// took about 1 GB (the whole file as strings) before the first event was looked at. Measured
// here as the child's peak resident memory (wait4's ru_maxrss), a bound, not a time.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_test_support.h"

extern char** environ;

namespace {

using namespace rc::testing;

// Waits for `go?n`, then sends out!(n + 1): `tock` after `tock` is a trace of it, for ever.
const char* kIdle = R"(package p
interface I { event go : int event out : int }
stm Count {
  uses I
  var n : int
  initial i0
  state Wait { }
  state Send { entry out!(n + 1) }
  transition t0 { from i0 to Wait }
  transition t1 { from Wait to Send trigger go ? n }
  transition t2 { from Send to Wait }
}
)";

struct Measured {
  int status = -1;
  long peakKiB = 0;
};

// `robochart conform … --trace FILE` with its output dropped: exit status and peak memory.
Measured conformMeasured(const TempProject& p, const std::string& trace) {
  const std::string bin = RC_ROBOCHART_BIN, model = p.path() + "/m.rct", file = p.path() + "/" + trace;
  std::vector<std::string> args{bin, "conform", model, "--no-warnings", "--target", "p::Count", "--trace", file};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  Measured m;
  pid_t pid = 0;
  if (posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ) == 0) {
    int raw = 0;
    rusage usage{};
    if (wait4(pid, &raw, 0, &usage) == pid) {
      m.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
      m.peakKiB = usage.ru_maxrss;  // KiB on Linux
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  return m;
}

void writeLines(const std::filesystem::path& file, const std::string& first, const std::string& line, long count) {
  std::ofstream out(file, std::ios::binary);
  out << first;
  std::string block;
  for (int i = 0; i < 1000; ++i) block += line;
  for (long i = 0; i < count / 1000; ++i) out << block;
}

TEST(ConformStream, ABadFirstLineOfAFiftyMegabyteTraceIsRejectedAtOnce) {
  TempProject p(Files{{"m.rct", kIdle}}, "rc-conform-stream");
  writeLines(p.dir / "big.trace", "p::Count::bogus\n", "tock\n", 10'000'000);  // 50 MB
  ASSERT_GE(std::filesystem::file_size(p.dir / "big.trace"), 50'000'000u);
  writeLines(p.dir / "small.trace", "p::Count::bogus\n", "tock\n", 0);
  const Measured m = conformMeasured(p, "big.trace");
  const Measured baseline = conformMeasured(p, "small.trace");
  EXPECT_EQ(m.status, 1);
  EXPECT_EQ(baseline.status, 1);
  // Compared with the same bad line alone (so that a sanitizer build's own memory cancels out):
  // the whole file held as lines would be far beyond this (about 1 GB before streaming).
  EXPECT_LT(m.peakKiB, baseline.peakKiB + 32 * 1024)
      << "peak resident memory " << m.peakKiB << " KiB, " << baseline.peakKiB << " KiB with the first line alone";
  auto r = runRobochart("conform " + p.path() + "/m.rct --no-warnings --target p::Count --trace " + p.path() +
                        "/big.trace --format json 2>/dev/null");
  auto j = nlohmann::json::parse(r.output, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.output;
  EXPECT_EQ(j["rejected"]["line"], 1);
  EXPECT_EQ(j["events"], 1) << "nothing after the rejected event is read";
}

TEST(ConformStream, ALongValidTraceReplaysInBoundedMemory) {
  TempProject p(Files{{"m.rct", kIdle}}, "rc-conform-stream");
  writeLines(p.dir / "short.trace", "", "tock\n", 100'000);
  writeLines(p.dir / "long.trace", "", "tock\n", 1'000'000);  // 5 MB, 10 times as long
  const Measured shortRun = conformMeasured(p, "short.trace");
  const Measured longRun = conformMeasured(p, "long.trace");
  EXPECT_EQ(shortRun.status, 0);
  EXPECT_EQ(longRun.status, 0);
  // A million events held in memory took about 110 MB (20 MB for the short one); streamed, the
  // long run needs what the short one needs. Not under AddressSanitizer: its quarantine keeps
  // freed memory (up to 256 MB), so a longer run's resident memory grows with what it freed.
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "resident memory is not the program's under AddressSanitizer (its quarantine); the Release "
                  "build checks it";
#endif
  EXPECT_LT(longRun.peakKiB, shortRun.peakKiB + 16 * 1024)
      << "short " << shortRun.peakKiB << " KiB, long " << longRun.peakKiB << " KiB";
  std::cout << "peak resident memory: 100,000 events " << shortRun.peakKiB << " KiB, 1,000,000 events "
            << longRun.peakKiB << " KiB\n";
}

}  // namespace
