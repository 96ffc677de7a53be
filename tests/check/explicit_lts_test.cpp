#include "check/explicit_lts.h"

#include <gtest/gtest.h>

#include "check/hand_made_systems.h"

namespace rc::check {
namespace {

using testing::makeLts;

TEST(ExplicitLts, EncodesStatesAsFourBytes) {
  EXPECT_EQ(ExplicitLts::encode(0x01020304u), std::string("\x04\x03\x02\x01", 4));
  EXPECT_EQ(ExplicitLts::decode(ExplicitLts::encode(123456789u)), 123456789u);
}

TEST(ExplicitLts, EnumeratesSuccessorsInInsertionOrder) {
  ExplicitLts lts = makeLts(3, {"a", "tock"}, {{0, 0, 1}, {0, kTau, 2}, {1, kTick, 2}});
  lts.setTock(1);
  EXPECT_EQ(lts.tockEvent(), 1u);
  EXPECT_EQ(lts.findEvent("a"), 0u);
  EXPECT_FALSE(lts.findEvent("b").has_value());
  std::vector<std::pair<Label, ExplicitLts::StateIndex>> seen;
  lts.forEachSuccessor(ExplicitLts::encode(0), [&](Label label, std::string_view target) {
    seen.push_back({label, ExplicitLts::decode(target)});
  });
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], std::make_pair(Label{0}, 1u));
  EXPECT_EQ(seen[1], std::make_pair(kTau, 2u));
  EXPECT_EQ(lts.describeState(ExplicitLts::encode(2)), "s2");
  EXPECT_EQ(labelName(lts, kTau), "τ");
  EXPECT_EQ(labelName(lts, kTick), "✓");
  EXPECT_EQ(labelName(lts, 0), "a");
}

TEST(ExplicitLts, ExplicateKeepsOnlyReachableStatesInBfsOrder) {
  // 0 -a-> 2 -b-> 1, state 3 unreachable: BFS numbers 0, 2, 1 as 0, 1, 2.
  ExplicitLts source = makeLts(4, {"a", "b"}, {{0, 0, 2}, {2, 1, 1}, {3, 0, 0}});
  source.setStateName(2, "middle");
  Explicated explicated = explicate(source);
  EXPECT_EQ(explicated.result.verdict, Verdict::Holds);
  EXPECT_EQ(explicated.result.stats.states, 3u);
  EXPECT_EQ(explicated.result.stats.transitions, 2u);
  EXPECT_EQ(explicated.result.stats.plies, 3u);
  const ExplicitLts& lts = explicated.lts;
  ASSERT_EQ(lts.stateCount(), 3u);
  EXPECT_EQ(lts.transitionCount(), 2u);
  ASSERT_EQ(lts.transitionsFrom(0).size(), 1u);
  EXPECT_EQ(lts.transitionsFrom(0)[0].target, 1u);
  EXPECT_EQ(lts.describeState(ExplicitLts::encode(1)), "middle");
  EXPECT_EQ(lts.describeState(ExplicitLts::encode(2)), "s1");
}

TEST(ExplicitLts, ExplicateStopsAtTheStateLimit) {
  // A chain of 10 states.
  ExplicitLts chain;
  chain.addEvent("a");
  for (int i = 0; i < 10; ++i) chain.addState();
  for (ExplicitLts::StateIndex i = 0; i + 1 < 10; ++i) chain.addTransition(i, 0, i + 1);
  CheckOptions options;
  options.maxStates = 4;
  Explicated explicated = explicate(chain, options);
  EXPECT_EQ(explicated.result.verdict, Verdict::Error);
  EXPECT_NE(explicated.result.message.find("the limit is 4"), std::string::npos);
  EXPECT_NE(explicated.result.message.find("--max-states"), std::string::npos);
}

}  // namespace
}  // namespace rc::check
