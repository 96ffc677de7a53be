// Persistent sets for "S is reachable" (check::checkNoReachableStateObserving): only moves of
// instances whose machine does not have S are chosen, and the explorer's cycle proviso expands
// in full a state whose persistent set leads back to a stored state. Hand-made models whose
// answers follow from their text, then random controllers against the full search.
#include <gtest/gtest.h>

// GCC 12 at -O3 warns wrongly about `"…" + std::string` (its bug 105329); this file builds
// model text that way.
#pragma GCC diagnostic ignored "-Wrestrict"

#include <random>
#include <string>

#include "check/checks.h"
#include "semantics/semantics_util.h"

namespace rc::semantics {
namespace {

using testing::build;
using testing::findElement;

check::CheckResult reachability(testing::Built& b, const std::string& state, bool persistent,
                                unsigned threads = 1) {
  const ast::Decl* node = findElement(b.project->model, state);
  EXPECT_NE(node, nullptr) << state;
  check::CheckOptions options;
  options.persistentSets = persistent;
  options.threads = threads;
  options.minParallelBatch = 1;
  return check::checkNoReachableStateObserving(
      *b.system, [&](std::string_view s) { return b.system->isEntered(s, node); }, b.system->instancesWith(node),
      options);
}

// A loops on its own event for ever (one state: every persistent set of A leads back to where
// it was), while B walks s0 → s1 → s2 on its own event; B never enters u. A comes first, so A's
// moves are the persistent set wherever B is not observed — without the cycle proviso B would
// never move and s2 would look unreachable.
const char* kLoopAndWalk = R"(package P
controller C {
  event a
  event b
  stm A {
    event a
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger a }
  }
  stm B {
    event b
    var n : nat = 0
    initial i
    state s0 {}
    state s1 {}
    state s2 {}
    state u {}
    transition t0 { from i to s0 }
    transition t1 { from s0 to s1 trigger b }
    transition t2 { from s1 to s2 trigger b }
    transition t3 { from s2 to s0 trigger b condition n > 5 }
  }
  connection C on a to A on a
  connection C on b to B on b
}
)";

TEST(PersistentReachability, TheCycleProvisoKeepsTheObservedMachineMoving) {
  auto b = build(kLoopAndWalk, "P::C", false, {}, false, true);
  ASSERT_TRUE(b.system) << b.errors;
  const auto found = reachability(b, "P::C::B::s2", true);
  EXPECT_EQ(found.verdict, check::Verdict::Fails) << "s2 is reachable: b, b";
  ASSERT_TRUE(found.counterExample);
  EXPECT_EQ(found.counterExample->path.visibleTrace().size(), 2u) << "a shortest path (the full search's)";
  EXPECT_FALSE(found.stats.persistentSets) << "found: the full search gave the path";
}

TEST(PersistentReachability, AnUnreachableStateIsDecidedOnFewerStates) {
  // Two counters to 3 beside B: without the reduction their 4 × 4 values multiply B's states;
  // with it the counters run up one after the other, and B moves once both have stopped. (On
  // counters that wrap around, the cycle proviso expands nearly every state in full.)
  const std::string model = R"(package P
controller C {
  event a
  event c
  event b
  stm A {
    event a
    var x : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger a condition x < 3 action x = x + 1 }
  }
  stm D {
    event c
    var y : nat = 0
    initial i
    state s {}
    transition t0 { from i to s }
    transition t1 { from s to s trigger c condition y < 3 action y = y + 1 }
  }
  stm B {
    event b
    initial i
    state s0 {}
    state s1 {}
    state u {}
    transition t0 { from i to s0 }
    transition t1 { from s0 to s1 trigger b }
    transition t2 { from s1 to s0 trigger b }
  }
  connection C on a to A on a
  connection C on c to D on c
  connection C on b to B on b
}
)";
  auto full = build(model, "P::C", false, {}, false, true);
  auto reduced = build(model, "P::C", false, {}, false, true);
  ASSERT_TRUE(full.system && reduced.system) << full.errors;
  const auto a = reachability(full, "P::C::B::u", false);
  const auto r = reachability(reduced, "P::C::B::u", true);
  EXPECT_EQ(a.verdict, check::Verdict::Holds) << "u is never entered";
  EXPECT_EQ(r.verdict, check::Verdict::Holds);
  EXPECT_EQ(a.stats.states, 4u * 4u * 2u) << "x, y and B's two states";
  EXPECT_TRUE(r.stats.persistentSets);
  EXPECT_LT(r.stats.states, a.stats.states);
  // A state of a counter is observed: that counter is never the persistent set, and the
  // answer is still the full search's.
  const auto s = reachability(reduced, "P::C::A::s", true);
  EXPECT_EQ(s.verdict, check::Verdict::Fails);
}

// Random controllers (as in persistent_sets_random_test.cpp, with a loop of their own in some
// machines): for every state of every machine, reachable with persistent sets iff reachable
// in full, with the same shortest path, on one thread and on two.
std::string randomController(std::mt19937& rng) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const int machines = 2 + pick(2);
  std::string body, connections, events;
  for (int m = 0; m < machines; ++m) {
    const int states = 2 + pick(3);
    const std::string mm = std::to_string(m);
    std::string stm = "  stm M" + mm + " {\n    event e" + mm + "\n";
    const bool sends = m + 1 < machines, receives = m > 0;
    if (sends) stm += "    event c" + mm + "\n";
    if (receives) stm += "    event c" + std::to_string(m - 1) + "\n";
    stm += "    initial i\n";
    for (int s = 0; s < states; ++s) stm += "    state s" + std::to_string(s) + " {}\n";
    stm += "    transition t0 { from i to s0 }\n";
    int t = 1;
    for (int s = 0; s < states; ++s) {
      const int out = pick(3);
      for (int k = 0; k < out; ++k) {
        int kind = pick(4);
        if (kind == 1 && !sends) kind = 0;
        if (kind == 2 && !receives) kind = 0;
        std::string tr = "    transition t" + std::to_string(t++) + " { from s" + std::to_string(s) + " to s" +
                         std::to_string(pick(states));
        if (kind == 0) tr += " trigger e" + mm;
        if (kind == 1) tr += " action c" + mm;
        if (kind == 2) tr += " trigger c" + std::to_string(m - 1);
        stm += tr + " }\n";
      }
    }
    stm += "  }\n";
    body += stm;
    events += "  event e" + mm + "\n";
    connections += "  connection C on e" + mm + " to M" + mm + " on e" + mm + "\n";
    if (sends)
      connections += "  connection M" + mm + " on c" + mm + " to M" + std::to_string(m + 1) + " on c" + mm + "\n";
  }
  return "package P\ncontroller C {\n" + events + body + connections + "}\n";
}

std::string describe(const check::CheckResult& r) {
  std::string text = r.verdict == check::Verdict::Holds ? "unreachable" : r.verdict == check::Verdict::Fails ? "reachable" : "error " + r.message;
  if (r.counterExample) {
    text += " after";
    for (check::Label l : r.counterExample->path.visibleTrace()) text += " " + std::to_string(l);
    text += " in " + std::to_string(r.counterExample->path.steps.size()) + " steps";
  }
  return text;
}

TEST(PersistentReachabilityRandom, VerdictsAndPathsAreThoseOfTheFullSearch) {
  std::mt19937 rng(20261222);
  int built = 0, unreachableReduced = 0, smaller = 0, reachable = 0;
  for (int n = 0; n < 150; ++n) {
    const std::string text = randomController(rng);
    SCOPED_TRACE(text);
    auto full = build(text, "P::C", false, {}, false, true);
    auto reduced = build(text, "P::C", false, {}, false, true);
    if (!full.system || !reduced.system) continue;
    ++built;
    for (int m = 0; m < 4; ++m)
      for (int s = 0; s < 4; ++s) {
        const std::string state = "P::C::M" + std::to_string(m) + "::s" + std::to_string(s);
        if (!findElement(full.project->model, state)) continue;
        const auto a = reachability(full, state, false);
        const auto b = reachability(reduced, state, true);
        EXPECT_EQ(describe(b), describe(a)) << state;
        if (a.verdict == check::Verdict::Fails) ++reachable;
        if (b.verdict == check::Verdict::Holds && b.stats.persistentSets) {
          ++unreachableReduced;
          if (b.stats.states < a.stats.states) ++smaller;
        }
        if (n % 10 == 0) {
          const auto two = reachability(reduced, state, true, 2);
          EXPECT_EQ(describe(two), describe(b)) << state << " on two threads";
          EXPECT_EQ(two.stats.states, b.stats.states) << state << " on two threads";
        }
      }
  }
  EXPECT_GT(built, 120);
  EXPECT_GT(reachable, 200);
  EXPECT_GT(unreachableReduced, 30) << "the comparison must cover reduced searches that decide";
  std::cout << built << " controllers, " << reachable << " reachable states, " << unreachableReduced
            << " unreachable ones decided on persistent sets (" << smaller << " on fewer states)\n";
}

}  // namespace
}  // namespace rc::semantics
