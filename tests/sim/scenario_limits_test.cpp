// issue 18 (16): scenario limits. A number a double cannot hold is a located error (it was an
// internal error), a run longer than the records can hold is refused, and an input's value is
// a scalar.
#include <gtest/gtest.h>

#include "sim/scenario.h"

namespace {

using rc::sim::parseScenario;

TEST(ScenarioLimits, AnOverflowingNumberIsALocatedError) {
  const auto load = parseScenario("{\n  \"name\": \"x\",\n  \"duration\": 1e999\n}\n", "s.json");
  ASSERT_FALSE(load.scenario);
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].line, 3);
  EXPECT_EQ(load.errors[0].column, 15);
  EXPECT_NE(load.errors[0].message.find("too large"), std::string::npos) << load.errors[0].message;
}

TEST(ScenarioLimits, ANumberInsideAStringIsNotMistakenForOne) {
  const auto load = parseScenario("{\"name\": \"1e999\", \"robot\": {\"x\": -1e999}}", "s.json");
  ASSERT_FALSE(load.scenario);
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_EQ(load.errors[0].column, 34);
}

TEST(ScenarioLimits, ARunLongerThanTheRecordsCanHoldIsRefused) {
  auto load = parseScenario("{\"duration\": 100000000}", "s.json");
  ASSERT_FALSE(load.scenario);
  EXPECT_NE(load.errors.at(0).toString().find("duration"), std::string::npos) << load.errors.at(0).toString();
  load = parseScenario("{\"duration\": " + std::to_string(rc::sim::kMaxDurationCycles) + "}", "s.json");
  EXPECT_TRUE(load.scenario);
}

TEST(ScenarioLimits, AnInputValueIsAScalar) {
  auto load = parseScenario(R"({"inputs": [{"cycle": 1, "event": "turn", "value": [1, 2]}]})", "s.json");
  ASSERT_FALSE(load.scenario);
  EXPECT_NE(load.errors.at(0).toString().find("/inputs/0/value"), std::string::npos) << load.errors.at(0).toString();
  load = parseScenario(R"({"inputs": [{"cycle": 1, "event": "turn", "value": 0.5}]})", "s.json");
  EXPECT_TRUE(load.scenario);
}

}  // namespace
