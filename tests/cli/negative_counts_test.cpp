// A negative count is a usage error (issue 18, re-checked): CLI11 read `--max-states -1` into the
// unsigned option as its largest value, so the check ran without any limit and said nothing.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;

const std::string kExample = std::string(RC_SOURCE_DIR) + "/examples/obstacle-avoidance";

TEST(NegativeCounts, AreUsageErrorsInEveryCommandThatCounts) {
  for (std::string args : {"verify " + kExample + " --max-states -1", "verify " + kExample + " --max-states=-5",
                           "explore " + kExample + " --target StmMovement --max-states -1",
                           "explore " + kExample + " --target StmMovement --max-dot-states -2",
                           "conform " + kExample + " --target StmMovement --trace /nonexistent --max-states -1"}) {
    auto r = runRobochart(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("a count cannot be negative"), std::string::npos) << args << "\n" << r.output;
  }
  auto j = runStdout("verify --format json " + kExample + " --max-states -1");
  EXPECT_EQ(j.status, 2);
  auto json = nlohmann::json::parse(j.output, nullptr, false);
  ASSERT_FALSE(json.is_discarded()) << j.output;
  EXPECT_EQ(json["error"], "--max-states: a count cannot be negative (-1)");
  // Zero and positive counts are still counts.
  EXPECT_EQ(runRobochart("explore " + kExample + " --target StmMovement --max-states 0").output.find("negative"),
            std::string::npos);
}

}  // namespace
