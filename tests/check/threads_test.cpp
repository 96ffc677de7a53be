// Searches on two threads (CheckOptions::threads, docs/check-library.md "Threads") give what one
// thread gives: the same verdicts, state, transition and level counts, messages and
// counter-examples (the same shortest one). minParallelBatch = 1 makes even the smallest batch
// of states expand on both threads, so tiny systems take the parallel path.
#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <string>

#include "check/checks.h"
#include "check/explorer.h"
#include "check/hand_made_systems.h"
#include "check/refinement.h"

namespace rc::check {
namespace {

using testing::makeLts;
using testing::pathStates;
using testing::stepLabels;
using StateIndex = ExplicitLts::StateIndex;

CheckOptions threads(unsigned n) {
  CheckOptions options;
  options.threads = n;
  options.minParallelBatch = 1;
  return options;
}

std::string describe(const TransitionSystem& system, const CheckResult& r) {
  std::string out(verdictName(r.verdict));
  out += " states=";
  out += std::to_string(r.stats.states);
  out += " transitions=";
  out += std::to_string(r.stats.transitions);
  out += " plies=";
  out += std::to_string(r.stats.plies);
  out += " message=";
  out += r.message;
  if (r.counterExample) {
    out += '\n';
    out += formatCounterExample(system, *r.counterExample);
  }
  return out;
}

void expectSamePath(const Path& a, const Path& b) {
  EXPECT_EQ(a.initial, b.initial);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].label, b.steps[i].label) << "step " << i;
    EXPECT_EQ(a.steps[i].state, b.steps[i].state) << "step " << i;
  }
}

// Everything but the time.
void expectSame(const TransitionSystem& system, const CheckResult& one, const CheckResult& two,
                const std::string& what) {
  SCOPED_TRACE(what + "\none thread: " + describe(system, one) + "\ntwo threads: " + describe(system, two));
  EXPECT_EQ(one.verdict, two.verdict);
  EXPECT_EQ(one.message, two.message);
  EXPECT_EQ(one.stats.states, two.stats.states);
  EXPECT_EQ(one.stats.transitions, two.stats.transitions);
  EXPECT_EQ(one.stats.plies, two.stats.plies);
  ASSERT_EQ(one.counterExample.has_value(), two.counterExample.has_value());
  if (!one.counterExample) return;
  const CounterExample& a = *one.counterExample;
  const CounterExample& b = *two.counterExample;
  expectSamePath(a.path, b.path);
  ASSERT_EQ(a.loop.size(), b.loop.size());
  for (std::size_t i = 0; i < a.loop.size(); ++i) {
    EXPECT_EQ(a.loop[i].label, b.loop[i].label);
    EXPECT_EQ(a.loop[i].state, b.loop[i].state);
  }
  ASSERT_EQ(a.other.has_value(), b.other.has_value());
  if (a.other) expectSamePath(*a.other, *b.other);
  EXPECT_EQ(a.event, b.event);
  EXPECT_EQ(a.failure, b.failure);
}

// A grid of width × height states, (x, y) -right-> (x+1, y) and -up-> (x, y+1); the corner
// (width-1, height-1) has no transitions. Every path to it has width+height-2 steps, and BFS
// reaches it by the one that goes right whenever it can... not necessarily: the parent of a
// state is whichever predecessor was expanded first, which in BFS order is the one with the
// smaller id. The tests only need that it is the same on any number of threads.
ExplicitLts grid(StateIndex width, StateIndex height) {
  ExplicitLts lts;
  const EventId right = lts.addEvent("right"), up = lts.addEvent("up");
  for (StateIndex i = 0; i < width * height; ++i) lts.addState();
  for (StateIndex y = 0; y < height; ++y)
    for (StateIndex x = 0; x < width; ++x) {
      if (x + 1 < width) lts.addTransition(y * width + x, right, y * width + x + 1);
      if (y + 1 < height) lts.addTransition(y * width + x, up, (y + 1) * width + x);
    }
  return lts;
}

TEST(Threads, GridDeadlockIsTheSameShortestPathOnTwoThreads) {
  ExplicitLts lts = grid(60, 40);
  const CheckResult one = checkDeadlockFree(lts, threads(1));
  const CheckResult two = checkDeadlockFree(lts, threads(2));
  ASSERT_EQ(one.verdict, Verdict::Fails);
  ASSERT_TRUE(one.counterExample);
  EXPECT_EQ(one.counterExample->path.steps.size(), 60u + 40u - 2u);  // every path to the corner
  EXPECT_EQ(pathStates(one.counterExample->path).back(), 60u * 40u - 1u);
  EXPECT_EQ(one.stats.states, 60u * 40u);
  expectSame(lts, one, two, "grid deadlock");
}

TEST(Threads, KnownAnswersOnHandMadeSystems) {
  // A deadlock after exactly three steps: 0 -a-> 1 -τ-> 2 -b-> 3, and 1 -c-> 1.
  ExplicitLts three = makeLts(4, {"a", "b", "c"}, {{0, 0, 1}, {1, 2, 1}, {1, kTau, 2}, {2, 1, 3}});
  for (unsigned n : {1u, 2u}) {
    const CheckResult r = checkDeadlockFree(three, threads(n));
    ASSERT_EQ(r.verdict, Verdict::Fails);
    EXPECT_EQ(stepLabels(three, r.counterExample->path.steps), (std::vector<std::string>{"a", "τ", "b"}));
    EXPECT_EQ(r.stats.states, 4u);
  }
  expectSame(three, checkDeadlockFree(three, threads(1)), checkDeadlockFree(three, threads(2)), "three steps");
  // 0 -a-> 1 -b-> 2 -c-> 3 and 0 -d-> 3: the shorter path <d>.
  ExplicitLts twoWays = makeLts(4, {"a", "b", "c", "d"}, {{0, 0, 1}, {1, 1, 2}, {2, 2, 3}, {0, 3, 3}});
  for (unsigned n : {1u, 2u})
    EXPECT_EQ(stepLabels(twoWays, checkDeadlockFree(twoWays, threads(n)).counterExample->path.steps),
              (std::vector<std::string>{"d"}));
  // a lasso: 0 -a-> 1 -τ-> 2 -τ-> 1.
  ExplicitLts lasso = makeLts(3, {"a"}, {{0, 0, 1}, {1, kTau, 2}, {2, kTau, 1}});
  for (unsigned n : {1u, 2u}) {
    const CheckResult r = checkDivergenceFree(lasso, threads(n));
    ASSERT_EQ(r.verdict, Verdict::Fails);
    EXPECT_EQ(stepLabels(lasso, r.counterExample->path.steps), (std::vector<std::string>{"a"}));
    EXPECT_EQ(stepLabels(lasso, r.counterExample->loop), (std::vector<std::string>{"τ", "τ"}));
  }
  // (a -> STOP) |~| (b -> STOP) is not deterministic; RUN({a}) is.
  ExplicitLts choice = makeLts(5, {"a", "b"}, {{0, kTau, 1}, {0, kTau, 2}, {1, 0, 3}, {2, 1, 4}});
  ExplicitLts run = makeLts(1, {"a"}, {{0, 0, 0}});
  for (unsigned n : {1u, 2u}) {
    EXPECT_EQ(checkDeterministic(choice, threads(n)).verdict, Verdict::Fails);
    EXPECT_EQ(checkDeterministic(run, threads(n)).verdict, Verdict::Holds);
  }
  expectSame(choice, checkDeterministic(choice, threads(1)), checkDeterministic(choice, threads(2)), "choice");
}

// Random systems large enough for many batches: `states` states, events a b c (and tock),
// 0..4 transitions each, ✓ targets without transitions.
ExplicitLts randomLts(std::mt19937& random, int states, bool timed) {
  ExplicitLts lts;
  for (const char* name : {"a", "b", "c"}) lts.addEvent(name);
  if (timed) lts.setTock(lts.addEvent("tock"));
  for (int i = 0; i < states; ++i) lts.addState();
  std::vector<bool> terminal(states, false);
  std::vector<std::tuple<StateIndex, Label, StateIndex>> edges;
  for (int s = 0; s < states; ++s) {
    const int out = std::uniform_int_distribution<int>(0, 4)(random);
    for (int k = 0; k < out; ++k) {
      const int pick = std::uniform_int_distribution<int>(0, 29)(random);
      Label label = pick < 20 ? Label(pick % (timed ? 4 : 3)) : pick < 28 ? kTau : kTick;
      // Mostly forward edges, so that the search goes deep and the τ graph has few cycles.
      const int reach = std::uniform_int_distribution<int>(0, 9)(random) == 0 ? states : 40;
      const int target = std::min(states - 1, std::max(0, s + std::uniform_int_distribution<int>(-3, reach)(random)));
      edges.emplace_back(s, label, static_cast<StateIndex>(target));
      if (label == kTick) terminal[target] = true;
    }
  }
  for (const auto& [from, label, to] : edges)
    if (!terminal[from]) lts.addTransition(from, label, to);
  return lts;
}

TEST(Threads, EveryCheckAgreesOnRandomSystems) {
  std::mt19937 random(1717);
  int fails = 0, holds = 0;
  for (int round = 0; round < 60; ++round) {
    const int states = std::uniform_int_distribution<int>(1, 3000)(random);
    const bool timed = round % 2 == 1;
    ExplicitLts lts = randomLts(random, states, timed);
    const std::string what = "round " + std::to_string(round) + " (" + std::to_string(states) + " states)";
    auto both = [&](const char* name, auto check) {
      const CheckResult one = check(threads(1));
      const CheckResult two = check(threads(2));
      (one.verdict == Verdict::Fails ? fails : holds)++;
      expectSame(lts, one, two, what + " " + name);
    };
    both("deadlock FD", [&](const CheckOptions& o) { return checkDeadlockFree(lts, o); });
    both("deadlock F", [&](const CheckOptions& o) { return checkDeadlockFree(lts, o, Model::Failures); });
    both("divergence", [&](const CheckOptions& o) { return checkDivergenceFree(lts, o); });
    both("determinism", [&](const CheckOptions& o) { return checkDeterministic(lts, o); });
    both("terminates", [&](const CheckOptions& o) { return checkTerminates(lts, o); });
    both("does not terminate", [&](const CheckOptions& o) { return checkDoesNotTerminate(lts, o); });
    const auto last = static_cast<StateIndex>(states - 1);
    both("reach the last state", [&](const CheckOptions& o) {
      return checkNoReachableState(lts, [&](std::string_view s) { return ExplicitLts::decode(s) == last; }, o);
    });
    both("reach c", [&](const CheckOptions& o) {
      return checkNoReachableEvent(lts, [](Label l) { return l == 2; }, o);
    });
    if (timed) {
      both("timelock", [&](const CheckOptions& o) { return checkTimelockFree(lts, o); });
      both("timed deadlock", [&](const CheckOptions& o) { return checkTimedDeadlockFree(lts, o); });
    }
    both("state limit", [&](const CheckOptions& o) {
      CheckOptions limited = o;
      limited.maxStates = static_cast<std::uint64_t>(states / 2 + 1);
      return checkDivergenceFree(lts, limited);
    });
  }
  EXPECT_GT(fails, 100);
  EXPECT_GT(holds, 50);
}

TEST(Threads, RefinementAgreesOnRandomSystems) {
  std::mt19937 random(2017);
  int fails = 0, holds = 0;
  for (int round = 0; round < 40; ++round) {
    const bool timed = round % 2 == 1;
    // A small specification (its normal form is shared by the threads) and a larger
    // implementation; every fourth round the implementation is the specification itself.
    ExplicitLts spec = randomLts(random, std::uniform_int_distribution<int>(1, 40)(random), timed);
    ExplicitLts impl = round % 4 == 0 ? spec : randomLts(random, std::uniform_int_distribution<int>(1, 2000)(random), timed);
    for (RefinementModel model : {RefinementModel::Traces, RefinementModel::Failures,
                                  RefinementModel::FailuresDivergences, RefinementModel::TickTock}) {
      if (model == RefinementModel::TickTock && !timed) continue;
      const CheckResult one = checkRefinement(spec, impl, model, threads(1));
      const CheckResult two = checkRefinement(spec, impl, model, threads(2));
      (one.verdict == Verdict::Fails ? fails : holds)++;
      expectSame(impl, one, two, "round " + std::to_string(round) + " " + std::string(refinementModelName(model)));
    }
  }
  EXPECT_GT(fails, 20);
  EXPECT_GT(holds, 10);
}

// A chain 0 -> 1 -> 2 -> ... whose expansions of some states set a runtime error (each
// instance its own, as RoboChart systems do). Clones count as another thread's instance.
class ErringChain final : public TransitionSystem {
 public:
  ErringChain(std::uint32_t length, std::vector<std::uint32_t> erring) : length_(length), erring_(std::move(erring)) {}
  std::size_t eventCount() const override { return 1; }
  std::string_view eventName(EventId) const override { return "step"; }
  std::optional<EventId> tockEvent() const override { return std::nullopt; }
  std::size_t stateWidth() const override { return 4; }
  void initialState(std::string& out) override { out = ExplicitLts::encode(0); }
  void forEachSuccessor(std::string_view state, SuccessorCallback callback) override {
    const StateIndex at = ExplicitLts::decode(state);
    for (std::uint32_t e : erring_)
      if (e == at && !error_) error_ = "evaluation error at state " + std::to_string(at);
    if (at + 1 < length_) {
      callback(0, ExplicitLts::encode(at + 1));
      // A fan of dead ends, so that batches are wide.
      for (std::uint32_t k = 0; k < 3; ++k) callback(0, ExplicitLts::encode(length_ + at * 3 + k));
    }
  }
  const std::optional<std::string>& runtimeError() const override { return error_; }
  std::unique_ptr<TransitionSystem> clone() override {
    if (!cloneable_) return nullptr;
    return std::make_unique<ErringChain>(length_, erring_);
  }
  bool cloneable_ = true;

 private:
  std::uint32_t length_;
  std::vector<std::uint32_t> erring_;
  std::optional<std::string> error_;
};

TEST(Threads, RuntimeErrorOfTheEarliestStateWins) {
  // Two errors in one batch: whichever thread expands them, the one of the smaller state is
  // reported, as on one thread.
  for (unsigned n : {1u, 2u}) {
    ErringChain chain(2000, {720, 700});
    CheckOptions options = threads(n);
    const CheckResult r = checkDivergenceFree(chain, options);
    EXPECT_EQ(r.verdict, Verdict::Error) << n;
    EXPECT_EQ(r.message, "evaluation error at state 700") << n;
  }
  ErringChain a(2000, {720, 700}), b(2000, {720, 700});
  expectSame(a, checkDeadlockFree(a, threads(1)), checkDeadlockFree(b, threads(2)), "runtime error");
}

TEST(Threads, SystemWithoutClonesIsSearchedOnOneThread) {
  ErringChain chain(3000, {});
  chain.cloneable_ = false;
  // The explorer keeps a reference to its options: they must outlive it.
  const CheckOptions options = threads(2);
  Explorer explorer(chain, options);
  EXPECT_EQ(explorer.run([](StateId, std::span<const Successor>) { return false; }), Explorer::Outcome::Exhausted);
  EXPECT_EQ(explorer.threadsUsed(), 1u);
  EXPECT_EQ(explorer.statistics().states, 3000u + 3u * 2999u);
  ErringChain cloneable(3000, {});
  Explorer parallel(cloneable, options);
  parallel.run([](StateId, std::span<const Successor>) { return false; });
  EXPECT_EQ(parallel.threadsUsed(), 2u);
  EXPECT_EQ(parallel.statistics().states, explorer.statistics().states);
}

TEST(Threads, CancellationStopsBothThreads) {
  ErringChain chain(100000, {});
  std::atomic<bool> cancel{false};
  CheckOptions options = threads(2);
  options.cancel = &cancel;
  Explorer explorer(chain, options);
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor>) {
    if (id == 5000) cancel = true;  // as the SIGINT handler does
    return false;
  });
  EXPECT_EQ(outcome, Explorer::Outcome::Limited);
  EXPECT_EQ(explorer.limitMessage(), "the check was cancelled");
  EXPECT_LT(explorer.statistics().states, 100000u);
}

}  // namespace
}  // namespace rc::check
