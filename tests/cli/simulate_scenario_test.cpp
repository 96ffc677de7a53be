// issue 18 (16): a scenario's inputs and constants are checked against the module before
// anything is generated or built: an unknown event or constant is a usage error (exit 2) that
// names it, never ignored.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_test_support.h"

namespace fs = std::filesystem;

namespace {

using namespace rc::testing;

std::string example() { return (fs::path(RC_SOURCE_DIR) / "examples" / "exploration-robot").string(); }

TEST(SimulateScenario, AnInputThatIsNotAnEventOfTheModuleIsAnError) {
  TempProject p(Files{{"s.json", R"({"duration": 10, "inputs": [{"cycle": 2, "event": "cmnd"}]})"}});
  auto r = runRobochart("simulate " + example() + " --scenario " + (p.dir / "s.json").string() + " -o " +
                        (p.dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'cmnd' is not an event of module"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cmd"), std::string::npos) << r.output;
}

TEST(SimulateScenario, AnUnknownConstantIsAnError) {
  TempProject p(Files{{"s.json", R"({"duration": 10, "constants": {"noSuchConstant": 3}})"}});
  auto r = runRobochart("simulate " + example() + " --scenario " + (p.dir / "s.json").string() + " -o " +
                        (p.dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("noSuchConstant"), std::string::npos) << r.output;
}

}  // namespace
