// The suite's oracle must see each kind of defect it exists for: these feed it commands that
// crash, report an internal error, hang, allocate without end, print raw control characters or
// print no JSON, and check that each is named as a problem (and that a clean run is not).
#include <gtest/gtest.h>
#include <unistd.h>

#include "hostile/clean_outcome.h"
#include "hostile/limited_child.h"

namespace {

namespace fs = std::filesystem;
using namespace rc::hostile;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("rc-limited-child-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

ChildOutcome shell(const std::string& script, const Scratch& s, double seconds = 20,
                   unsigned long long memory = 2ull << 30) {
  ChildLimits limits;
  limits.wallSeconds = seconds;
  limits.graceSeconds = 1;
  limits.memoryBytes = memory;
  return runLimited({"/bin/sh", "-c", script}, "", s.dir, limits);
}

std::string problemOf(const std::string& script, bool json = false, double seconds = 20) {
  Scratch s;
  Invocation inv;
  inv.label = script;
  inv.json = json;
  return problemWith(inv, shell(script, s, seconds));
}

TEST(LimitedChild, ACleanRunIsClean) {
  EXPECT_EQ(problemOf("echo '{\"a\": 1}'; echo 'a message' >&2; exit 1", true), "");
  Scratch s;
  auto o = shell("read line; echo \"got $line\"; echo err >&2; exit 2", s);
  EXPECT_TRUE(o.exited);
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.out, "got \n");  // stdin is /dev/null
  EXPECT_EQ(o.err, "err\n");
}

TEST(LimitedChild, EachDefectIsAProblem) {
  EXPECT_NE(problemOf("kill -SEGV $$").find("died of signal 11"), std::string::npos);
  EXPECT_NE(problemOf("exit 3").find("internal error"), std::string::npos);
  EXPECT_NE(problemOf("echo 'robochart: internal error: std::bad_alloc' >&2; exit 2").find("internal error"),
            std::string::npos);
  EXPECT_NE(problemOf("exit 4").find("undocumented status 4"), std::string::npos);
  EXPECT_NE(problemOf("echo '==7==ERROR: AddressSanitizer: heap-buffer-overflow' >&2; exit 1").find("sanitizer"),
            std::string::npos);
  EXPECT_NE(problemOf("echo 'a.cpp:3:5: runtime error: signed integer overflow' >&2; exit 1").find("sanitizer"),
            std::string::npos);
  EXPECT_NE(problemOf("echo 'not json'", true).find("no JSON"), std::string::npos);
  EXPECT_NE(problemOf("printf 'a\\342\\200\\256b' >&2").find("U+202E"), std::string::npos);
  EXPECT_NE(problemOf("printf '\\033[2J'").find("U+001B"), std::string::npos);
}

TEST(LimitedChild, AProgramThatCannotBeRunIsNotAnExitStatus) {
  Scratch s;
  ChildLimits limits;
  auto o = runLimited({"/nonexistent-program"}, "", s.dir, limits);
  EXPECT_FALSE(o.started);
  Invocation inv;
  inv.label = "missing";
  EXPECT_NE(problemWith(inv, o).find("could not be started (No such file or directory)"), std::string::npos);
  // An argument longer than the kernel takes (128 KiB) fails the same way, not as exit 127.
  auto big = runLimited({"/bin/true", std::string(200000, 'x')}, "", s.dir, limits);
  EXPECT_FALSE(big.started);
}

TEST(LimitedChild, AHangIsStoppedAtTheTimeLimit) {
  Scratch s;
  // Ignores SIGTERM: stopped by SIGKILL a second after the limit, with its whole group.
  auto o = shell("trap '' TERM; sleep 30 & sleep 30; wait", s, 1);
  EXPECT_TRUE(o.timedOut);
  EXPECT_LT(o.seconds, 10);
  Invocation inv;
  inv.label = "hang";
  EXPECT_NE(problemWith(inv, o).find("time limit"), std::string::npos);
}

TEST(LimitedChild, MemoryBeyondTheLimitStopsTheChild) {
  Scratch s;
  // A string that doubles for ever: refused past 256 MiB of address space (or killed past 256 MiB
  // resident under the sanitizers), instead of filling the machine.
  auto o = shell("exec awk 'BEGIN { s = \"a\"; while (1) s = s s }'", s, 60, 256ull << 20);
  EXPECT_FALSE(o.timedOut) << o.seconds;
  EXPECT_TRUE(o.overMemory || !o.exited || o.status != 0) << o.status;
}

}  // namespace
