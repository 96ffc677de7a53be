// Trace headers (docs/conform.md, "Trace files"): `simulate` (through the generated code) writes
// the project, module, types and constants at the top of its trace, and `conform --trace FILE`
// alone replays it; what the command line gives overrides the header; a trace without a
// header needs the paths and --target as before.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;

std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TraceHeader, SimulateThenConformWithNoOtherFlags) {
  const std::string robot = std::string(RC_SOURCE_DIR) + "/examples/exploration-robot";
  TempProject p(Files{}, "rc-trace-header");
  // The default scenario (as `make run`): its constants are not the model's, so before headers
  // this replay failed unless they were typed again with --set.
  auto sim = runRobochart("simulate " + robot + " --no-warnings --scenario " + robot + "/scenarios/default.json -o " +
                          p.path() + "/run");
  ASSERT_EQ(sim.status, 0) << sim.output;
  const std::string trace = p.path() + "/run/trace.txt";
  const std::string text = fileText(trace);
  EXPECT_EQ(text.rfind("# robochart trace\n# project: ", 0), 0u) << text.substr(0, 400);
  EXPECT_NE(text.find("\n# module: ExplorationRobot::VCModule\n# types: native\n"), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("\n# set: turningPeriod=8\n"), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("\n# constant: ExplorationRobot::Movement::turningPeriod=8\n"), std::string::npos)
      << text.substr(0, 600);

  // From another folder, nothing but the trace.
  auto conform = runRobochart("conform --no-warnings --trace " + trace);
  EXPECT_EQ(conform.status, 0) << conform.output;
  EXPECT_NE(conform.output.find("are a trace of ExplorationRobot::VCModule"), std::string::npos) << conform.output;

  // The command line wins, and a constant replayed with another value than it ran with says so.
  auto other = runRobochart("conform --no-warnings --trace " + trace + " --set turningPeriod=3");
  EXPECT_NE(other.output.find("the trace was recorded with ExplorationRobot::Movement::turningPeriod = 8; it is "
                              "replayed with 3"),
            std::string::npos)
      << other.output;
  auto wrongTarget = runRobochart("conform --no-warnings --trace " + trace + " --target Movement");
  EXPECT_EQ(wrongTarget.status, 1) << wrongTarget.output;
  EXPECT_NE(wrongTarget.output.find("is not an event of ExplorationRobot::Movement"), std::string::npos)
      << wrongTarget.output;
}

// K sends its constant k once; nothing else.
const char* kConstantModel = R"(package p
interface I { event out : int }
stm K {
  uses I
  const k : int
  initial i0
  state S { entry out!k }
  transition t0 { from i0 to S }
}
)";

TEST(TraceHeader, HandWrittenHeaderWithARelativeProjectAndSetLines) {
  const std::string header = "# robochart trace\n# project: model/m.rct\n# module: p::K\n# set: k=7\n";
  TempProject p(Files{{"model/m.rct", kConstantModel},
                      {"seven.trace", header + "p::K::out.out.7\ntock\n"},
                      {"plain.trace", "p::K::out.out.7\n"},
                      {"keyless.trace", "# module: p::K\n# set: k=7\np::K::out.out.7\n"}},
                "rc-trace-header-hand");
  // The project beside the trace, the module and k = 7 from the header.
  auto seven = runRobochart("conform --no-warnings --trace " + p.path() + "/seven.trace");
  EXPECT_EQ(seven.status, 0) << seven.output;
  // --set after the header's: k = 8, so out.7 is not allowed.
  auto eight = runRobochart("conform --no-warnings --trace " + p.path() + "/seven.trace --set k=8");
  EXPECT_EQ(eight.status, 1) << eight.output;
  EXPECT_NE(eight.output.find("p::K::out.out.8"), std::string::npos) << eight.output;
  // Without a header: the paths and the target are needed, and k is 0.
  auto plain = runRobochart("conform --no-warnings --trace " + p.path() + "/plain.trace");
  EXPECT_EQ(plain.status, 2) << plain.output;
  EXPECT_NE(plain.output.find("the trace's header names no project"), std::string::npos) << plain.output;
  auto noTarget = runRobochart("conform " + p.path() + "/model --no-warnings --trace " + p.path() + "/plain.trace");
  EXPECT_EQ(noTarget.status, 2) << noTarget.output;
  EXPECT_NE(noTarget.output.find("give --target"), std::string::npos) << noTarget.output;
  auto old = runRobochart("conform " + p.path() + "/model --no-warnings --target p::K --set k=7 --trace " + p.path() +
                          "/plain.trace");
  EXPECT_EQ(old.status, 0) << old.output;
  // Comments that look like keys, without the magic line, are only comments.
  auto keyless = runRobochart("conform " + p.path() + "/model --no-warnings --target p::K --trace " + p.path() +
                              "/keyless.trace");
  EXPECT_EQ(keyless.status, 1) << keyless.output;
  EXPECT_NE(keyless.output.find("p::K::out.out.0"), std::string::npos) << keyless.output;
}

}  // namespace
