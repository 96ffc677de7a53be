// Cross-checks on random small LTSs (fixed seeds): each BFS check against a naive method that
// shares no code with it — recursive search for deadlock, bounded τ-path search for divergence,
// subset construction (normalisation) for determinism — and every counter-example is replayed
// against the LTS.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "check/checks.h"
#include "check/hand_made_systems.h"

namespace rc::check {
namespace {

using testing::followsTransitions;
using StateIndex = ExplicitLts::StateIndex;

constexpr int kSystems = 400;

// 1..8 states, events a b c, each state 0..3 transitions with labels drawn from {a, b, c, τ, ✓}
// (✓ rarer). Targets of ✓ are forced to have no transitions, as CSP's Ω.
ExplicitLts randomLts(std::mt19937& random) {
  ExplicitLts lts;
  for (const char* name : {"a", "b", "c"}) lts.addEvent(name);
  const int states = std::uniform_int_distribution<int>(1, 8)(random);
  for (int i = 0; i < states; ++i) lts.addState();
  std::vector<bool> terminal(states, false);
  std::vector<std::tuple<StateIndex, Label, StateIndex>> edges;
  for (int s = 0; s < states; ++s) {
    const int out = std::uniform_int_distribution<int>(0, 3)(random);
    for (int k = 0; k < out; ++k) {
      const int pick = std::uniform_int_distribution<int>(0, 9)(random);
      const Label label = pick < 6 ? Label(pick % 3) : pick < 9 ? kTau : kTick;
      const auto target = static_cast<StateIndex>(std::uniform_int_distribution<int>(0, states - 1)(random));
      edges.emplace_back(s, label, target);
      if (label == kTick) terminal[target] = true;
    }
  }
  for (const auto& [from, label, to] : edges)
    if (!terminal[from]) lts.addTransition(from, label, to);
  return lts;
}

std::set<StateIndex> reachableRecursively(const ExplicitLts& lts) {
  std::set<StateIndex> seen;
  std::function<void(StateIndex)> visit = [&](StateIndex s) {
    if (!seen.insert(s).second) return;
    for (const auto& t : lts.transitionsFrom(s)) visit(t.target);
  };
  visit(lts.initial());
  return seen;
}

// Shortest distance (in transitions) from the initial state, by repeated relaxation.
std::map<StateIndex, int> distances(const ExplicitLts& lts) {
  std::map<StateIndex, int> distance{{lts.initial(), 0}};
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [s, d] : std::map<StateIndex, int>(distance))
      for (const auto& t : lts.transitionsFrom(s))
        if (!distance.count(t.target) || distance[t.target] > d + 1) {
          distance[t.target] = d + 1;
          changed = true;
        }
  }
  return distance;
}

// Whether a τ-path of length 1..n leads from s back to s.
bool onTauCycle(const ExplicitLts& lts, StateIndex s) {
  std::function<bool(StateIndex, std::size_t)> search = [&](StateIndex at, std::size_t depth) {
    if (depth == 0) return false;
    for (const auto& t : lts.transitionsFrom(at))
      if (t.label == kTau && (t.target == s || search(t.target, depth - 1))) return true;
    return false;
  };
  return search(s, lts.stateCount());
}

// Determinism by subset construction: for each τ-closed set of states reached by a trace,
// check that no event is both possible (from some member) and refusable (by a stable member,
// or by any member that can do ✓, for ordinary events).
bool deterministicBySubsets(const ExplicitLts& lts) {
  auto close = [&](std::set<StateIndex> set) {
    for (bool grew = true; grew;) {
      grew = false;
      for (StateIndex s : std::set<StateIndex>(set))
        for (const auto& t : lts.transitionsFrom(s))
          if (t.label == kTau) grew = set.insert(t.target).second || grew;
    }
    return set;
  };
  std::set<std::set<StateIndex>> seen;
  std::vector<std::set<StateIndex>> work{close({lts.initial()})};
  while (!work.empty()) {
    const std::set<StateIndex> set = work.back();
    work.pop_back();
    if (!seen.insert(set).second) continue;
    std::set<Label> possible;
    for (StateIndex s : set)
      for (const auto& t : lts.transitionsFrom(s))
        if (t.label != kTau) possible.insert(t.label);
    for (Label a : possible) {
      for (StateIndex q : set) {
        bool stable = true, tick = false, hasA = false;
        for (const auto& t : lts.transitionsFrom(q)) {
          stable = stable && t.label != kTau;
          tick = tick || t.label == kTick;
          hasA = hasA || t.label == a;
        }
        const bool refuses = a == kTick ? stable && !tick : tick || (stable && !hasA);
        if (refuses) return false;
      }
      std::set<StateIndex> next;
      for (StateIndex s : set)
        for (const auto& t : lts.transitionsFrom(s))
          if (t.label == a) next.insert(t.target);
      work.push_back(close(next));
    }
  }
  return true;
}

TEST(CrossCheck, DeadlockAgreesWithRecursiveSearchAndIsShortest) {
  std::mt19937 random(20240601);
  int deadlocking = 0;
  for (int n = 0; n < kSystems; ++n) {
    ExplicitLts lts = randomLts(random);
    const std::set<StateIndex> reachable = reachableRecursively(lts);
    const auto distance = distances(lts);
    int shortest = -1;
    for (StateIndex s : reachable)
      if (lts.transitionsFrom(s).empty() && (shortest < 0 || distance.at(s) < shortest)) shortest = distance.at(s);
    const CheckResult result = checkDeadlockFree(lts, {}, Model::Failures);
    ASSERT_EQ(result.verdict, shortest < 0 ? Verdict::Holds : Verdict::Fails) << "system " << n;
    if (shortest < 0) {
      EXPECT_EQ(result.stats.states, reachable.size()) << "system " << n;  // explored everything
      continue;
    }
    ++deadlocking;
    const Path& path = result.counterExample->path;
    ASSERT_EQ(static_cast<int>(path.steps.size()), shortest) << "system " << n;
    ASSERT_TRUE(followsTransitions(lts, lts.initial(), path.steps)) << "system " << n;
    ASSERT_TRUE(lts.transitionsFrom(ExplicitLts::decode(path.lastState())).empty()) << "system " << n;
  }
  // The generator must exercise both outcomes.
  EXPECT_GT(deadlocking, kSystems / 10);
  EXPECT_LT(deadlocking, kSystems * 9 / 10);
}

TEST(CrossCheck, DivergenceAgreesWithBruteForceCycleSearch) {
  std::mt19937 random(7);
  int divergent = 0;
  for (int n = 0; n < kSystems; ++n) {
    ExplicitLts lts = randomLts(random);
    const std::set<StateIndex> reachable = reachableRecursively(lts);
    bool expected = false;
    for (StateIndex s : reachable) expected = expected || onTauCycle(lts, s);
    const CheckResult result = checkDivergenceFree(lts);
    ASSERT_EQ(result.verdict, expected ? Verdict::Fails : Verdict::Holds) << "system " << n;
    if (!expected) continue;
    ++divergent;
    const CounterExample& example = *result.counterExample;
    ASSERT_TRUE(followsTransitions(lts, lts.initial(), example.path.steps)) << "system " << n;
    const StateIndex entry = ExplicitLts::decode(example.path.lastState());
    ASSERT_FALSE(example.loop.empty());
    ASSERT_TRUE(followsTransitions(lts, entry, example.loop)) << "system " << n;
    for (const Step& step : example.loop) ASSERT_EQ(step.label, kTau) << "system " << n;
    ASSERT_EQ(ExplicitLts::decode(example.loop.back().state), entry) << "system " << n;
    // The stem is a shortest path to a state on a τ-cycle.
    const auto distance = distances(lts);
    int shortest = -1;
    for (StateIndex s : reachable)
      if (onTauCycle(lts, s) && (shortest < 0 || distance.at(s) < shortest)) shortest = distance.at(s);
    ASSERT_EQ(static_cast<int>(example.path.steps.size()), shortest) << "system " << n;
  }
  EXPECT_GT(divergent, kSystems / 10);
  EXPECT_LT(divergent, kSystems * 9 / 10);
}

TEST(CrossCheck, DeterminismAgreesWithSubsetConstruction) {
  std::mt19937 random(99);
  int deterministic = 0;
  for (int n = 0; n < kSystems; ++n) {
    ExplicitLts lts = randomLts(random);
    if (checkDivergenceFree(lts).verdict != Verdict::Holds) continue;  // covered above
    const bool expected = deterministicBySubsets(lts);
    const CheckResult result = checkDeterministic(lts);
    ASSERT_EQ(result.verdict, expected ? Verdict::Holds : Verdict::Fails) << "system " << n;
    if (expected) {
      ++deterministic;
      continue;
    }
    const CounterExample& example = *result.counterExample;
    ASSERT_TRUE(example.other && example.event);
    ASSERT_TRUE(followsTransitions(lts, lts.initial(), example.path.steps)) << "system " << n;
    ASSERT_TRUE(followsTransitions(lts, lts.initial(), example.other->steps)) << "system " << n;
    // Same visible trace, then the other behaviour does the event.
    std::vector<Label> otherTrace = example.other->visibleTrace();
    ASSERT_EQ(otherTrace.back(), *example.event);
    otherTrace.pop_back();
    ASSERT_EQ(otherTrace, example.path.visibleTrace()) << "system " << n;
  }
  EXPECT_GT(deterministic, 10);
}

TEST(CrossCheck, ExplicateThenCheckGivesTheSameVerdicts) {
  std::mt19937 random(3);
  for (int n = 0; n < kSystems / 4; ++n) {
    ExplicitLts lts = randomLts(random);
    Explicated copy = explicate(lts);
    ASSERT_EQ(copy.result.verdict, Verdict::Holds);
    EXPECT_EQ(checkDeadlockFree(lts).verdict, checkDeadlockFree(copy.lts).verdict) << n;
    EXPECT_EQ(checkDeterministic(lts).verdict, checkDeterministic(copy.lts).verdict) << n;
    EXPECT_EQ(checkTerminates(lts).verdict, checkTerminates(copy.lts).verdict) << n;
  }
}

}  // namespace
}  // namespace rc::check
