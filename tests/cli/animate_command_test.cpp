// `robochart animate` driven through a pipe, as a script would drive it.
//
// These need the semantics engine of src/semantics/ (they failed against its placeholder):
// ShowsConfigurationAndEnabledEvents, StepsUndoesAndPrintsTheTrace, EndOfInputQuits,
// BadInputIsExplainedNotFatal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cli/run_command.h"

namespace fs = std::filesystem;
using rc::testing::runRobochart;

namespace {

struct AnimateProject {
  fs::path dir;
  AnimateProject() {
    dir = fs::temp_directory_path() / ("rc-animate-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    // A single state with a triggered self-transition.
    std::ofstream(dir / "m.rct") << R"(package p
interface I { event e }
stm Loop { uses I initial i0 state A { } transition t0 { from i0 to A } transition t1 { from A to A trigger e } }
)";
  }
  ~AnimateProject() { fs::remove_all(dir); }
  std::string path() const { return dir.string(); }
};

// Feeds `input` (printf escapes) to animate's stdin through a pipe, as a script would.
rc::testing::CommandResult animatePiped(const AnimateProject& p, const std::string& input) {
  std::string cmd = "printf '" + input + "' | " + std::string(RC_ROBOCHART_BIN) + " animate " + p.path() +
                    " --target p::Loop 2>&1";
  rc::testing::CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return r;
}

TEST(AnimateCommand, UnknownTargetIsAUsageError) {
  AnimateProject p;
  auto r = runRobochart("animate " + p.path() + " --target Nope < /dev/null");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("p::Loop"), std::string::npos) << r.output;
  EXPECT_EQ(runRobochart("animate " + p.path() + " < /dev/null").status, 2) << "--target is required";
}

TEST(AnimateCommand, ShowsConfigurationAndEnabledEvents) {
  AnimateProject p;
  auto r = animatePiped(p, "q\\n");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("p::Loop"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1. "), std::string::npos) << "numbered transitions:\n" << r.output;
}

TEST(AnimateCommand, StepsUndoesAndPrintsTheTrace) {
  AnimateProject p;
  // Take the first enabled transition until e is taken: the initial transition may be τ, so
  // take transition 1 a few times (each state of Loop has exactly one transition), print the
  // trace, undo once, print it again.
  auto r = animatePiped(p, "1\\n1\\n1\\nt\\nu\\nt\\nq\\n");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("trace: <"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("p::Loop::e.in"), std::string::npos) << r.output;
}

TEST(AnimateCommand, EndOfInputQuits) {
  AnimateProject p;
  auto r = animatePiped(p, "1\\n");
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST(AnimateCommand, BadInputIsExplainedNotFatal) {
  AnimateProject p;
  auto r = animatePiped(p, "zzz\\n99\\nq\\n");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("type a number"), std::string::npos) << r.output;
}

}  // namespace
