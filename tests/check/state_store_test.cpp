#include "check/state_store.h"

#include <gtest/gtest.h>

#include <string>

namespace rc::check {
namespace {

std::string word(std::uint32_t n) { return std::string(reinterpret_cast<const char*>(&n), 4); }

TEST(StateStore, InsertsOnceWithStableIdsAndParents) {
  StateStore store(4);
  const auto a = store.insert(word(7), kNoState, kTau);
  const auto b = store.insert(word(9), a.id, 3);
  const auto again = store.insert(word(7), b.id, 5);
  EXPECT_TRUE(a.inserted);
  EXPECT_TRUE(b.inserted);
  EXPECT_FALSE(again.inserted);
  EXPECT_EQ(again.id, a.id);
  EXPECT_EQ(store.size(), 2u);
  EXPECT_EQ(store.parent(b.id), a.id);
  EXPECT_EQ(store.parentLabel(b.id), 3u);
  EXPECT_EQ(store.parent(a.id), kNoState);  // the duplicate insert did not overwrite it
  EXPECT_EQ(store.find(word(9)), b.id);
  EXPECT_EQ(store.find(word(8)), kNoState);
  EXPECT_EQ(store.state(b.id), word(9));
}

TEST(StateStore, KeepsEveryStateThroughGrowth) {
  StateStore store(4);
  constexpr std::uint32_t kCount = 100000;  // several table doublings
  for (std::uint32_t i = 0; i < kCount; ++i) {
    const auto result = store.insert(word(i * 2654435761u), i == 0 ? kNoState : i - 1, kTau);
    ASSERT_TRUE(result.inserted) << i;
    ASSERT_EQ(result.id, i);
  }
  for (std::uint32_t i = 0; i < kCount; ++i) ASSERT_EQ(store.find(word(i * 2654435761u)), i);
  const auto path = store.pathFromRoot(41);
  ASSERT_EQ(path.size(), 42u);
  EXPECT_EQ(path.front(), 0u);
  EXPECT_EQ(path.back(), 41u);
  // 4 bytes of state + 8 of parent + at most 8/0.375 of table, plus vector slack.
  EXPECT_LT(store.memoryBytes() / kCount, 64u);
}

TEST(StateStore, StoresStatesOfVaryingWidth) {
  StateStore store(0);
  const auto empty = store.insert("", kNoState, kTau);
  const auto ab = store.insert("ab", empty.id, 0);
  const auto abc = store.insert("abc", ab.id, 1);
  EXPECT_EQ(store.insert("ab", abc.id, 2).id, ab.id);
  EXPECT_EQ(store.state(empty.id), "");
  EXPECT_EQ(store.state(ab.id), "ab");
  EXPECT_EQ(store.state(abc.id), "abc");
  EXPECT_EQ(store.find("abc"), abc.id);
  EXPECT_EQ(store.find("a"), kNoState);
}

TEST(StateStore, HashDependsOnEveryByteAndLength) {
  EXPECT_NE(hashBytes("abcdefgh"), hashBytes("abcdefgi"));
  EXPECT_NE(hashBytes(std::string("\0", 1)), hashBytes(std::string("\0\0", 2)));
  EXPECT_EQ(hashBytes("same"), hashBytes("same"));
}

}  // namespace
}  // namespace rc::check
