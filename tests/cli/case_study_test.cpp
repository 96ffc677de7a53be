// The case study (issue 5): the exploration robot's final design satisfies every property of its
// properties file; the earlier design breaks R3 (odometer read for ever: a divergence) and R4
// with the counter-example of the paper; and each property can fail — a design changed in the
// one way a property forbids is caught by that property.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;

const std::string kFinal = "examples/exploration-robot";
const std::string kEarlier = "examples/exploration-robot-v1";

std::string verdictOf(const nlohmann::json& report, const std::string& name) {
  const auto* a = findAssertion(report, name);
  return a ? (*a)["verdict"].get<std::string>() : "missing";
}

TEST(CaseStudy, FinalDesignSatisfiesEveryProperty) {
  int status = -1;
  auto j = verifyJson(std::string(RC_SOURCE_DIR) + "/" + kFinal, &status);
  EXPECT_EQ(status, 0) << j.dump(2);
  ASSERT_GE(j["assertions"].size(), 12u);
  for (const auto& a : j["assertions"]) EXPECT_EQ(a["verdict"], "holds") << a.dump(2);
  for (const char* name : {"NoDivergence", "NoDeadlock", "NoTimedDeadlock", "NoTimelock", "R1Stop", "R2FlashAndStop",
                           "R3AvoidObstacles", "R4ReadOdometer"})
    EXPECT_EQ(verdictOf(j, name), "holds") << name;
}

TEST(CaseStudy, EarlierDesignBreaksR3AndR4AsThePaperSays) {
  int status = -1;
  auto j = verifyJson(std::string(RC_SOURCE_DIR) + "/" + kEarlier, &status);
  EXPECT_EQ(status, 1);
  for (const auto& a : j["assertions"]) {
    std::string name = a["name"];
    EXPECT_EQ(a["verdict"], name == "R3AvoidObstacles" || name == "R4ReadOdometer" ? "fails" : "holds") << a.dump(2);
  }
  // R4: after MoveForward and an obstacle, ChangeDirection is called before any odometer reading,
  // while the machine is in Avoiding (its Watch sub-state).
  const auto* r4 = findAssertion(j, "R4ReadOdometer");
  ASSERT_NE(r4, nullptr);
  const auto& cx = (*r4)["counterexample"];
  std::vector<std::string> trace = cx["trace"];
  ASSERT_EQ(trace.size(), 3u) << cx.dump(2);
  EXPECT_EQ(trace[0], "ExplorationRobotV1::Movement::MoveForwardCall");
  EXPECT_EQ(trace[1], "ExplorationRobotV1::Movement::obstacle.in.ExplorationRobotV1_Loc_left");
  EXPECT_EQ(trace[2], "ExplorationRobotV1::Movement::ChangeDirectionCall.ExplorationRobotV1_Loc_left");
  const auto& last = cx["steps"].back()["configuration"]["ExplorationRobotV1::Movement"];
  ASSERT_TRUE(last.is_object()) << cx["steps"].back().dump(2);
  std::vector<std::string> states = last["states"];
  EXPECT_NE(std::find(states.begin(), states.end(), "Searching::Avoiding"), states.end()) << last.dump();
  // R3 (odometer hidden): the Watch self-transition reads the odometer for ever, a divergence.
  const auto* r3 = findAssertion(j, "R3AvoidObstacles");
  ASSERT_NE(r3, nullptr);
  EXPECT_NE((*r3)["counterexample"]["failure"].get<std::string>().find("divergence"), std::string::npos)
      << r3->dump(2);
}

// The final design with `from` replaced by `to` (once), checked for one property.
std::string verdictWhenChanged(const std::string& from, const std::string& to, const std::string& property,
                               nlohmann::json* result = nullptr) {
  std::string model = readSource(kFinal + "/exploration-robot.rct");
  auto at = model.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "not changed";
  model.replace(at, from.size(), to);
  TempProject p(Files{{"m.rct", model}, {"p.assertions", readSource(kFinal + "/properties.assertions")}}, "rc-case");
  auto j = verifyJson(p.path() + " --only " + property);
  if (result && findAssertion(j, property)) *result = *findAssertion(j, property);
  return verdictOf(j, property);
}

TEST(CaseStudy, EachPropertyCatchesTheFaultItForbids) {
  // R2: no flash on finding the station.
  EXPECT_EQ(verdictWhenChanged("entry flash ; Stop()", "entry Stop()", "R2FlashAndStop"), "fails");
  // R2: stopping one time unit late.
  EXPECT_EQ(verdictWhenChanged("entry flash ; Stop()", "entry flash ; wait(1) ; Stop()", "R2FlashAndStop"), "fails");
  // R3: getting out without reversing.
  EXPECT_EQ(verdictWhenChanged("entry Reverse()", "entry skip", "R3AvoidObstacles"), "fails");
  // R4: an odometer read without its zero deadline can be late.
  nlohmann::json r4;
  EXPECT_EQ(verdictWhenChanged("entry odometer ? d0 <{ 0 }", "entry odometer ? d0", "R4ReadOdometer", &r4), "fails");
  if (r4.contains("counterexample")) {
    EXPECT_EQ(r4["counterexample"]["trace"].back(), "tock") << r4.dump(2);
  }
  // Timelock: a deadline that expires stops time.
  EXPECT_EQ(verdictWhenChanged("entry Reverse()", "entry wait(1) <{ 0 }", "NoTimelock"), "fails");
  // Deadlock: after the command the robot stops but never terminates (nothing can happen).
  EXPECT_EQ(verdictWhenChanged("transition t2 { from Finish to f0 }", "", "NoDeadlock"), "fails");
  EXPECT_EQ(verdictWhenChanged("transition t2 { from Finish to f0 }", "", "NoTimedDeadlock"), "fails");
}

}  // namespace
