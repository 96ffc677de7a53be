// checkRefinement: explore the specification and set up its normal form, search the pairs
// breadth first, and turn the first violating pair (or, in FD, the earliest divergent pair)
// into a counter-example over the implementation's states.
#include "check/refinement.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include <fmt/format.h>

#include "check/explorer.h"
#include "check/internal_cycles.h"
#include "check/normalise.h"
#include "check/refinement_product.h"

namespace rc::check {

std::string_view refinementModelName(RefinementModel model) {
  switch (model) {
    case RefinementModel::Traces: return "traces";
    case RefinementModel::Failures: return "failures";
    case RefinementModel::FailuresDivergences: return "failures-divergences";
    case RefinementModel::TickTock: return "tick-tock";
  }
  return "failures-divergences";
}

namespace {

// A pair path as a path of the implementation (the node prefix dropped).
Path implPath(const Path& pairs) {
  Path path;
  path.initial = std::string(RefinementProduct::implOf(pairs.initial));
  for (const Step& step : pairs.steps)
    path.steps.push_back(Step{step.label, std::string(RefinementProduct::implOf(step.state))});
  return path;
}

std::string labelSet(const TransitionSystem& spec, std::span<const Label> labels) {
  std::string out = "{";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (i > 0) out += ", ";
    out += labelName(spec, labels[i]);
  }
  return out + "}";
}

bool contains(const std::vector<Label>& labels, Label label) {
  return std::find(labels.begin(), labels.end(), label) != labels.end();
}

// "refusal {b} after <a> is not allowed: the specification must accept one of {b}, {c}". The
// refusal shown is what the implementation refuses among the events the acceptances mention
// (its whole refusal includes every event it never does).
std::string refusalFailure(const TransitionSystem& spec, const NormalForm& normal, NodeId node,
                           const std::vector<Label>& offered, const std::string& trace) {
  if (normal.acceptanceCount(node) == 0)
    return fmt::format(
        "refusal after {} is not allowed: the implementation is stable there offering only {}, but "
        "the specification has no stable state after that trace",
        trace, labelSet(spec, offered));
  std::vector<Label> refused;
  std::string acceptances;
  for (std::size_t k = 0; k < normal.acceptanceCount(node); ++k) {
    const auto acceptance = normal.acceptance(node, k);
    acceptances += (k > 0 ? ", " : "") + labelSet(spec, acceptance);
    for (Label label : acceptance)
      if (!contains(offered, label) && !contains(refused, label)) refused.push_back(label);
  }
  std::sort(refused.begin(), refused.end());
  return fmt::format("refusal {} after {} is not allowed: the specification must accept one of {}",
                     labelSet(spec, refused), trace, acceptances);
}

std::string refusalBeforeTockFailure(const TransitionSystem& spec, const NormalForm& normal, NodeId node,
                                     Label specTock, const std::vector<Label>& offered, const std::string& trace) {
  // What the spec's states that can tock there offer but the implementation does not: the
  // part of the refusal none of them makes.
  std::vector<Label> refused;
  for (Label label : normal.tockStateInitials(node, specTock))
    if (!contains(offered, label)) refused.push_back(label);
  return fmt::format(
      "refusal {} before tock after {} is not allowed: the implementation offers only {} and lets "
      "time pass, but no stable state of the specification that refuses as much can do tock",
      labelSet(spec, refused), trace, labelSet(spec, offered));
}

}  // namespace

CheckResult checkRefinement(TransitionSystem& spec, TransitionSystem& impl, RefinementModel model,
                            const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CheckResult specError;
  std::optional<SpecGraph> graph = SpecGraph::build(spec, options, specError);
  if (!graph) return specError;
  NormalForm normal(*graph);
  RefinementProduct product(normal, spec, impl, model);

  Explorer explorer(product, options);
  const bool fd = model == RefinementModel::FailuresDivergences;
  InternalCycles taus;
  std::vector<Successor> tauEdges;
  StateId culprit = kNoState;
  const RefinementProduct::Violation* violation = nullptr;
  const auto outcome = explorer.run([&](StateId id, std::span<const Successor> successors) {
    for (TransitionSystem* expander : explorer.systems()) {  // recorded by the instance that expanded it
      violation = static_cast<RefinementProduct*>(expander)->violationAt(explorer.store().state(id));
      if (violation != nullptr) break;
    }
    if (violation != nullptr) {
      culprit = id;
      return true;
    }
    if (fd) {
      tauEdges.clear();
      for (const Successor& successor : successors)
        if (successor.label == kTau) tauEdges.push_back(successor);
      taus.addState(id, tauEdges);
    }
    return false;
  });
  CheckResult result = explorer.finish(outcome);
  result.stats.memoryBytes += normal.memoryBytes();
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // FD: a divergent pair (a τ-cycle of the implementation under a non-divergent node: pairs
  // under divergent nodes have no successors). Found among the pairs expanded so far; when a
  // violation stopped the search, the divergence wins if its trace is no longer.
  if (fd && (outcome == Explorer::Outcome::Exhausted || culprit != kNoState)) {
    if (auto lasso = taus.find()) {
      const Path stem = explorer.pathTo(lasso->entry);
      const std::size_t violationLength =
          culprit == kNoState ? SIZE_MAX
                              : explorer.pathTo(culprit).steps.size() +
                                    (violation->kind == RefinementProduct::Violation::Kind::Refusal ? 0 : 1);
      if (stem.steps.size() <= violationLength) {
        CounterExample example;
        example.path = implPath(stem);
        for (const auto& [label, target] : lasso->loop)
          example.loop.push_back(Step{label, std::string(RefinementProduct::implOf(explorer.store().state(target)))});
        example.failure = fmt::format(
            "divergence after {} not allowed: the implementation can perform τ forever there and "
            "the specification does not diverge after that trace",
            formatTrace(impl, example.path.visibleTrace()));
        result.verdict = Verdict::Fails;
        result.message.clear();
        result.counterExample = std::move(example);
        return result;
      }
    }
  }
  if (culprit == kNoState) return result;

  CounterExample example;
  example.path = implPath(explorer.pathTo(culprit));
  const std::string trace = formatTrace(impl, example.path.visibleTrace());
  switch (violation->kind) {
    case RefinementProduct::Violation::Kind::Event:
      example.event = violation->label;
      example.path.steps.push_back(Step{violation->label, violation->target});
      example.failure = fmt::format("the specification does not allow event {} after {}",
                                    labelName(impl, violation->label), trace);
      break;
    case RefinementProduct::Violation::Kind::Refusal:
      example.failure = refusalFailure(spec, normal, violation->node, violation->offered, trace);
      break;
    case RefinementProduct::Violation::Kind::RefusalBeforeTock:
      example.event = violation->label;
      example.path.steps.push_back(Step{violation->label, violation->target});
      example.failure = refusalBeforeTockFailure(spec, normal, violation->node, product.specTock(), violation->offered, trace);
      break;
  }
  result.counterExample = std::move(example);
  return result;
}

EquivalenceResult checkEquivalence(TransitionSystem& first, TransitionSystem& second, RefinementModel model,
                                   const CheckOptions& options) {
  EquivalenceResult equivalence;
  CheckResult forward = checkRefinement(first, second, model, options);
  if (forward.verdict != Verdict::Holds) {
    if (forward.verdict == Verdict::Fails) {
      equivalence.failed = EquivalenceResult::Failed::SecondDoesNotRefineFirst;
      forward.message = "the second does not refine the first (first ⊑ second fails)";
    }
    equivalence.result = std::move(forward);
    return equivalence;
  }
  CheckResult backward = checkRefinement(second, first, model, options);
  if (backward.verdict == Verdict::Fails) {
    equivalence.failed = EquivalenceResult::Failed::FirstDoesNotRefineSecond;
    backward.message = "the first does not refine the second (second ⊑ first fails)";
  }
  backward.stats.states += forward.stats.states;
  backward.stats.transitions += forward.stats.transitions;
  backward.stats.plies += forward.stats.plies;
  backward.stats.memoryBytes = std::max(backward.stats.memoryBytes, forward.stats.memoryBytes);
  backward.stats.seconds += forward.stats.seconds;
  equivalence.result = std::move(backward);
  return equivalence;
}

}  // namespace rc::check
