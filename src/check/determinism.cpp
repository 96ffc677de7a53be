// Determinism in the failures-divergences model (semantics.md §11): P is deterministic iff it
// is divergence free and there is no trace s and event a (✓ included) such that s^<a> is a
// trace and (s, {a}) a stable failure.
//
// Method, without normalisation: after the divergence check, a BFS over pairs (p, q) of states
// reached by the same visible trace — the product of P with itself where each side moves on τ
// alone and both move together on a visible event or ✓. The property fails at a pair where p
// has an a-transition and q refuses a, which is where some trace s leads both to s^<a> and to
// the failure (s, {a}). q refuses a when q is stable (no τ) and has no a-transition, or, for
// a ≠ ✓, when q can do ✓: following Roscoe's treatment of ✓ (FDR's), a state that can
// terminate can refuse every ordinary event. Pairs are ordered, so both roles are covered.
#include <algorithm>
#include <cassert>
#include <cstring>
#include <memory>
#include <unordered_map>

#include <fmt/format.h>

#include "check/checks.h"
#include "check/explorer.h"

namespace rc::check {

namespace {

// P × P synchronised on visible events and ✓, as a TransitionSystem over pair states. While
// expanding it records the pairs that violate determinism (the explorer expands states in
// batches, so the visitor looks its state up rather than asking about "the last" expansion).
class SelfProduct final : public TransitionSystem {
 public:
  explicit SelfProduct(TransitionSystem& base) : base_(base), width_(base.stateWidth()) {}
  explicit SelfProduct(std::unique_ptr<TransitionSystem> base) : SelfProduct(*base) { ownedBase_ = std::move(base); }

  std::unique_ptr<TransitionSystem> clone() override {
    auto base = base_.clone();
    if (!base) return nullptr;
    return std::make_unique<SelfProduct>(std::move(base));
  }
  const std::optional<std::string>& runtimeError() const override { return base_.runtimeError(); }
  void expansionOrder(std::uint64_t order) override { base_.expansionOrder(order); }

  std::size_t eventCount() const override { return base_.eventCount(); }
  std::string_view eventName(EventId event) const override { return base_.eventName(event); }
  std::optional<EventId> tockEvent() const override { return base_.tockEvent(); }
  std::size_t stateWidth() const override { return width_ == 0 ? 0 : 2 * width_; }

  void initialState(std::string& out) override {
    std::string initial;
    base_.initialState(initial);
    encode(initial, initial, out);
  }

  void forEachSuccessor(std::string_view pair, SuccessorCallback callback) override {
    const auto [p, q] = split(pair);
    collect(p, pOut_, pArena_);
    collect(q, qOut_, qArena_);
    findViolation(pair);
    for (const Out& out : pOut_)
      if (out.label == kTau) emit(callback, kTau, target(pArena_, out), q);
    for (const Out& out : qOut_)
      if (out.label == kTau) emit(callback, kTau, p, target(qArena_, out));
    // Both lists are sorted by label: join them on equal visible labels (and ✓).
    std::size_t j = 0;
    for (std::size_t i = 0; i < pOut_.size(); ++i) {
      const Label label = pOut_[i].label;
      if (label == kTau) continue;
      while (j < qOut_.size() && qOut_[j].label < label) ++j;
      for (std::size_t k = j; k < qOut_.size() && qOut_[k].label == label; ++k)
        emit(callback, label, target(pArena_, pOut_[i]), target(qArena_, qOut_[k]));
    }
  }

  std::pair<std::string_view, std::string_view> split(std::string_view pair) const {
    if (width_ != 0) return {pair.substr(0, width_), pair.substr(width_)};
    std::uint32_t length;
    std::memcpy(&length, pair.data(), 4);
    return {pair.substr(4, length), pair.substr(4 + length)};
  }

  // A pair (p, q) where p accepts `event` and q refuses it; acceptTarget is p's state after
  // it, and refusal describes q.
  struct Violation {
    Label event;
    std::string acceptTarget;
    std::string refusal;
  };
  const Violation* violationAt(std::string_view pair) const {
    if (violations_.empty()) return nullptr;  // the common case costs nothing
    const auto found = violations_.find(std::string(pair));
    return found == violations_.end() ? nullptr : &found->second;
  }

 private:
  struct Out {
    Label label;
    std::uint32_t offset, size;
  };

  void encode(std::string_view p, std::string_view q, std::string& out) const {
    out.clear();
    if (width_ == 0) {
      const auto length = static_cast<std::uint32_t>(p.size());
      out.append(reinterpret_cast<const char*>(&length), 4);
    }
    out.append(p);
    out.append(q);
  }

  void emit(SuccessorCallback callback, Label label, std::string_view p, std::string_view q) {
    encode(p, q, scratch_);
    callback(label, scratch_);
  }

  static std::string_view target(const std::string& arena, const Out& out) {
    return {arena.data() + out.offset, out.size};
  }

  void collect(std::string_view state, std::vector<Out>& outs, std::string& arena) {
    outs.clear();
    arena.clear();
    base_.forEachSuccessor(state, [&](Label label, std::string_view next) {
      outs.push_back({label, static_cast<std::uint32_t>(arena.size()), static_cast<std::uint32_t>(next.size())});
      arena.append(next);
    });
    // Visible events in id order, then ✓, then τ (the special labels are the largest values).
    std::sort(outs.begin(), outs.end(), [](const Out& a, const Out& b) { return a.label < b.label; });
  }

  void findViolation(std::string_view pair) {
    bool qStable = true, qTick = false;
    for (const Out& out : qOut_) {
      qStable = qStable && out.label != kTau;
      qTick = qTick || out.label == kTick;
    }
    for (const Out& out : pOut_) {
      const Label a = out.label;
      if (a == kTau) continue;
      bool qHasA = false;
      for (const Out& qo : qOut_) qHasA = qHasA || qo.label == a;
      const bool refuses = a == kTick ? (qStable && !qTick) : (qTick || (qStable && !qHasA));
      if (!refuses) continue;
      std::string refusal;
      if (a != kTick && qTick) {
        refusal = "it can terminate, so it can refuse every event";
      } else {
        std::string offered;
        for (const Out& qo : qOut_) {
          const std::string name = labelName(base_, qo.label);
          if (offered.find(name) != std::string::npos) continue;  // duplicates, cosmetically
          offered += offered.empty() ? name : ", " + name;
        }
        refusal = fmt::format("it is stable and offers only {{{}}}", offered);
      }
      violations_.emplace(std::string(pair), Violation{a, std::string(target(pArena_, out)), std::move(refusal)});
      return;
    }
  }

  std::unique_ptr<TransitionSystem> ownedBase_;  // a clone's own copy of the base
  TransitionSystem& base_;
  std::size_t width_;
  std::vector<Out> pOut_, qOut_;
  std::string pArena_, qArena_, scratch_;
  std::unordered_map<std::string, Violation> violations_;
};

Path project(const Path& pairs, const SelfProduct& product, bool first) {
  auto side = [&](std::string_view pair) {
    const auto parts = product.split(pair);
    return std::string(first ? parts.first : parts.second);
  };
  Path path;
  path.initial = side(pairs.initial);
  for (const Step& step : pairs.steps) {
    std::string next = side(step.state);
    // A τ step of the pair moves one side only; the divergence check ran first, so there are
    // no τ self-loops and an unchanged side did not move.
    if (step.label == kTau && next == path.lastState()) continue;
    path.steps.push_back(Step{step.label, std::move(next)});
  }
  return path;
}

}  // namespace

CheckResult checkDeterministic(TransitionSystem& system, const CheckOptions& options) {
  CheckResult divergence = checkDivergenceFree(system, options);
  if (divergence.verdict != Verdict::Holds) {
    if (divergence.counterExample)
      divergence.counterExample->failure = "not deterministic: " + divergence.counterExample->failure;
    return divergence;
  }
  SelfProduct product(system);
  Explorer explorer(product, options);
  StateId culprit = kNoState;
  const SelfProduct::Violation* violation = nullptr;
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor>) {
    // Recorded by whichever instance expanded the pair.
    for (TransitionSystem* expander : explorer.systems()) {
      violation = static_cast<SelfProduct*>(expander)->violationAt(explorer.store().state(id));
      if (violation != nullptr) break;
    }
    if (violation == nullptr) return false;
    culprit = id;
    return true;
  });
  CheckResult result = explorer.finish(outcome);
  result.stats.seconds += divergence.stats.seconds;
  if (culprit == kNoState) return result;
  const Path pairs = explorer.pathTo(culprit);
  CounterExample example;
  example.path = project(pairs, product, false);
  Path accepting = project(pairs, product, true);
  accepting.steps.push_back(Step{violation->event, violation->acceptTarget});
  example.other = std::move(accepting);
  example.event = violation->event;
  example.failure = fmt::format(
      "not deterministic: after {} the process can do {} but can also refuse it: {}",
      formatTrace(system, example.path.visibleTrace()), labelName(system, violation->event),
      violation->refusal);
  result.counterExample = std::move(example);
  return result;
}

}  // namespace rc::check
