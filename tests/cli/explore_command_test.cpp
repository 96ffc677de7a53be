// `robochart explore`: target names, usage errors, counts and the DOT drawing.
//
// These need the semantics engine of src/semantics/ (they failed against its placeholder):
// CountsStatesAndTransitions, WritesDot, RefusesLargeDotDrawings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/run_command.h"

namespace fs = std::filesystem;
using rc::testing::runRobochart;

namespace {

struct ExploreProject {
  fs::path dir;
  ExploreProject() {
    dir = fs::temp_directory_path() / ("rc-explore-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    // Two machines named Stm in different packages make the simple name ambiguous.
    std::ofstream(dir / "m.rct") << R"(package p
interface I { event e }
stm Loop { uses I initial i0 state A { } transition t0 { from i0 to A } transition t1 { from A to A trigger e } }
stm Stm { uses I initial i0 state A { } transition t0 { from i0 to A } }
)";
    std::ofstream(dir / "q.rct") << R"(package q
stm Stm { initial i0 state A { } transition t0 { from i0 to A } }
)";
  }
  ~ExploreProject() { fs::remove_all(dir); }
  std::string path() const { return dir.string(); }
};

TEST(ExploreCommand, UsageErrors) {
  ExploreProject p;
  EXPECT_EQ(runRobochart("explore").status, 2);
  EXPECT_EQ(runRobochart("explore " + p.path()).status, 2) << "--target is required";
  auto unknown = runRobochart("explore " + p.path() + " --target Nope");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("p::Loop"), std::string::npos) << "lists the candidates:\n" << unknown.output;
  auto ambiguous = runRobochart("explore " + p.path() + " --target Stm");
  EXPECT_EQ(ambiguous.status, 2) << ambiguous.output;
  EXPECT_NE(ambiguous.output.find("ambiguous"), std::string::npos) << ambiguous.output;
  EXPECT_NE(ambiguous.output.find("p::Stm"), std::string::npos) << ambiguous.output;
  EXPECT_NE(ambiguous.output.find("q::Stm"), std::string::npos) << ambiguous.output;
}

TEST(ExploreCommand, QualifiedNamesResolve) {
  ExploreProject p;
  // Whatever the engine says, a resolved name is not a usage error.
  EXPECT_NE(runRobochart("explore " + p.path() + " --target q::Stm").status, 2);
  EXPECT_NE(runRobochart("explore " + p.path() + " --target Loop").status, 2);
}

TEST(ExploreCommand, CountsStatesAndTransitions) {
  ExploreProject p;
  auto r = runRobochart("explore " + p.path() + " --target p::Loop");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(" states, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" transitions"), std::string::npos) << r.output;
  auto timed = runRobochart("explore " + p.path() + " --target p::Loop --timed");
  EXPECT_EQ(timed.status, 0) << timed.output;
  EXPECT_NE(timed.output.find("(timed)"), std::string::npos) << timed.output;
}

TEST(ExploreCommand, WritesDot) {
  ExploreProject p;
  const fs::path dot = p.dir / "loop.dot";
  auto r = runRobochart("explore " + p.path() + " --target p::Loop --dot " + dot.string());
  EXPECT_EQ(r.status, 0) << r.output;
  std::ifstream in(dot);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().rfind("digraph", 0), 0u) << text.str();
  EXPECT_NE(text.str().find("p::Loop::e.in"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("->"), std::string::npos) << text.str();
}

TEST(ExploreCommand, RefusesLargeDotDrawings) {
  ExploreProject p;
  const fs::path dot = p.dir / "loop.dot";
  auto r = runRobochart("explore " + p.path() + " --target p::Loop --max-dot-states 1 --dot " + dot.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("--max-dot-states"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dot));
}

}  // namespace
