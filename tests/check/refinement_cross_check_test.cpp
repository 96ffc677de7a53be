// Refinement against an independent method on random tiny systems: both sides determinised
// (breadth-first over pairs of τ-closed state sets reached by the same trace), with the
// failures taken from the definitions — each implementation state's maximal refusal must be
// a refusal of some specification state, where a state that can do ✓ refuses every ordinary
// event (Roscoe), a stable one what it does not offer, and an unstable one nothing. The
// checker's side instead uses stable states only, normal nodes and minimal acceptances.
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "check/hand_made_systems.h"
#include "check/refinement.h"

namespace rc::check {
namespace {

using Mask = std::uint32_t;

struct Oracle {
  const ExplicitLts& spec;
  const ExplicitLts& impl;
  std::set<std::string> universe;  // every event name of either side, plus "✓"

  static std::string name(const ExplicitLts& lts, Label label) { return labelName(lts, label); }

  static Mask closure(const ExplicitLts& lts, Mask set) {
    for (bool grew = true; grew;) {
      grew = false;
      for (std::uint32_t s = 0; s < lts.stateCount(); ++s)
        if (set >> s & 1)
          for (const auto& t : lts.transitionsFrom(s))
            if (t.label == kTau && !(set >> t.target & 1)) set |= Mask{1} << t.target, grew = true;
    }
    return set;
  }
  static bool has(const ExplicitLts& lts, std::uint32_t s, Label label) {
    for (const auto& t : lts.transitionsFrom(s))
      if (t.label == label) return true;
    return false;
  }
  static bool divergent(const ExplicitLts& lts, Mask set) {
    // Some member reaches itself by one or more τ steps.
    for (std::uint32_t s = 0; s < lts.stateCount(); ++s) {
      if (!(set >> s & 1)) continue;
      Mask next = 0;
      for (const auto& t : lts.transitionsFrom(s))
        if (t.label == kTau) next |= Mask{1} << t.target;
      if (closure(lts, next) >> s & 1) return true;
    }
    return false;
  }
  // The maximal refusal of a state, as names; none when it is unstable and cannot terminate.
  std::optional<std::set<std::string>> refusal(const ExplicitLts& lts, std::uint32_t s) const {
    std::set<std::string> refused = universe;
    if (has(lts, s, kTick)) {
      refused.erase("✓");
      return refused;
    }
    if (has(lts, s, kTau)) return std::nullopt;
    for (const auto& t : lts.transitionsFrom(s)) refused.erase(name(lts, t.label));
    return refused;
  }
  Mask after(const ExplicitLts& lts, Mask set, const std::string& event) const {
    Mask next = 0;
    for (std::uint32_t s = 0; s < lts.stateCount(); ++s)
      if (set >> s & 1)
        for (const auto& t : lts.transitionsFrom(s))
          if (t.label != kTau && name(lts, t.label) == event) next |= Mask{1} << t.target;
    return closure(lts, next);
  }

  Verdict refines(RefinementModel model) const {
    std::set<std::pair<Mask, Mask>> seen;
    std::vector<std::pair<Mask, Mask>> queue{{closure(spec, 1), closure(impl, 1)}};
    seen.insert(queue.front());
    const bool fd = model == RefinementModel::FailuresDivergences;
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const auto [specSet, implSet] = queue[k];
      if (fd && divergent(spec, specSet)) continue;
      if (fd && divergent(impl, implSet)) return Verdict::Fails;
      for (const std::string& event : universe) {
        const Mask implNext = after(impl, implSet, event), specNext = after(spec, specSet, event);
        if (implNext == 0) continue;
        if (specNext == 0) return Verdict::Fails;
        // Nothing is observed after ✓.
        if (event != "✓" && seen.insert({specNext, implNext}).second) queue.push_back({specNext, implNext});
      }
      if (model == RefinementModel::Traces) continue;
      for (std::uint32_t q = 0; q < impl.stateCount(); ++q) {
        if (!(implSet >> q & 1)) continue;
        const auto implRefusal = refusal(impl, q);
        if (!implRefusal) continue;
        bool allowed = false;
        for (std::uint32_t p = 0; p < spec.stateCount() && !allowed; ++p) {
          if (!(specSet >> p & 1)) continue;
          const auto specRefusal = refusal(spec, p);
          allowed = specRefusal && std::includes(specRefusal->begin(), specRefusal->end(),
                                                 implRefusal->begin(), implRefusal->end());
        }
        if (!allowed) return Verdict::Fails;
      }
    }
    return Verdict::Holds;
  }
};

ExplicitLts randomLts(std::mt19937& random, bool extraEvent) {
  ExplicitLts lts;
  const std::vector<std::string> names = extraEvent ? std::vector<std::string>{"a", "b", "c"}
                                                    : std::vector<std::string>{"a", "b"};
  std::vector<std::string> order = names;
  std::shuffle(order.begin(), order.end(), random);  // ids differ between the two sides
  for (const std::string& event : order) lts.addEvent(event);
  const auto states = static_cast<std::uint32_t>(std::uniform_int_distribution<>(1, 4)(random));
  for (std::uint32_t i = 0; i < states; ++i) lts.addState();
  const int edges = std::uniform_int_distribution<>(0, 6)(random);
  for (int i = 0; i < edges; ++i) {
    const auto from = static_cast<std::uint32_t>(std::uniform_int_distribution<>(0, states - 1)(random));
    const auto to = static_cast<std::uint32_t>(std::uniform_int_distribution<>(0, states - 1)(random));
    const int kind = std::uniform_int_distribution<>(0, 9)(random);
    const Label label = kind < 3 ? kTau : kind == 3 ? kTick : static_cast<Label>(kind % lts.eventCount());
    lts.addTransition(from, label, to);
  }
  return lts;
}

TEST(RefinementCrossCheck, AgreesWithDeterminisingBothSides) {
  std::mt19937 random(20261213);
  int fails = 0, holds = 0;
  for (int round = 0; round < 3000; ++round) {
    ExplicitLts spec = randomLts(random, false);
    ExplicitLts impl = randomLts(random, round % 5 == 0);
    Oracle oracle{spec, impl, {"a", "b", "✓"}};
    if (impl.eventCount() == 3) oracle.universe.insert("c");
    for (RefinementModel model :
         {RefinementModel::Traces, RefinementModel::Failures, RefinementModel::FailuresDivergences}) {
      const CheckResult result = checkRefinement(spec, impl, model);
      const Verdict expected = oracle.refines(model);
      ASSERT_EQ(result.verdict, expected) << "round " << round << " model " << refinementModelName(model);
      if (result.verdict == Verdict::Fails) {
        ++fails;
        ASSERT_TRUE(result.counterExample);
        EXPECT_TRUE(testing::followsTransitions(impl, 0, result.counterExample->path.steps));
        EXPECT_TRUE(testing::followsTransitions(impl, ExplicitLts::decode(result.counterExample->path.lastState()),
                                                result.counterExample->loop));
      } else {
        ++holds;
      }
    }
  }
  // Both verdicts are well represented, so the comparison means something.
  EXPECT_GT(fails, 1000);
  EXPECT_GT(holds, 1000);
}

}  // namespace
}  // namespace rc::check
