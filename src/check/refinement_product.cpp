#include "check/refinement_product.h"

#include <cstring>
#include <unordered_map>

namespace rc::check {

namespace {

// A system's tock: the one it reports, else an event called "tock", else none (kTau).
Label tockOf(const TransitionSystem& system) {
  if (auto tock = system.tockEvent()) return *tock;
  for (EventId e = 0; e < system.eventCount(); ++e)
    if (system.eventName(e) == "tock") return e;
  return kTau;
}

}  // namespace

RefinementProduct::RefinementProduct(NormalForm& normal, TransitionSystem& spec, TransitionSystem& impl,
                                     RefinementModel model)
    : normal_(normal), impl_(impl), model_(model), implWidth_(impl.stateWidth()),
      offeredStamp_(spec.eventCount() + 1, 0) {
  std::unordered_map<std::string_view, EventId> specByName;
  for (EventId e = 0; e < spec.eventCount(); ++e) specByName.emplace(spec.eventName(e), e);
  toSpec_.assign(impl.eventCount(), kTau);
  for (EventId e = 0; e < impl.eventCount(); ++e)
    if (auto found = specByName.find(impl.eventName(e)); found != specByName.end()) toSpec_[e] = found->second;
  implTock_ = tockOf(impl);
  specTock_ = tockOf(spec);
  if (implTock_ != kTau) toSpec_[implTock_] = specTock_;  // tock matches tock whatever its name
}

NodeId RefinementProduct::nodeOf(std::string_view pair) {
  NodeId node;
  std::memcpy(&node, pair.data(), 4);
  return node;
}

void RefinementProduct::initialState(std::string& out) {
  std::string implInitial;
  impl_.initialState(implInitial);
  const NodeId node = normal_.initial();
  out.assign(reinterpret_cast<const char*>(&node), 4);
  out += implInitial;
}

void RefinementProduct::emit(SuccessorCallback callback, Label label, NodeId node, std::string_view implState) {
  scratch_.assign(reinterpret_cast<const char*>(&node), 4);
  scratch_.append(implState);
  callback(label, scratch_);
}

bool RefinementProduct::offered(Label specLabel) const {
  const std::size_t slot = specLabel == kTick ? offeredStamp_.size() - 1 : specLabel;
  return slot < offeredStamp_.size() && offeredStamp_[slot] == generation_;
}

// Some minimal acceptance of the node is offered whole: the implementation's refusal (what
// lies outside its offers) is one the specification can make too.
bool RefinementProduct::refusalAllowed(NodeId node) const {
  for (std::size_t k = 0; k < normal_.acceptanceCount(node); ++k) {
    bool all = true;
    for (Label label : normal_.acceptance(node, k)) all = all && offered(label);
    if (all) return true;
  }
  return false;
}

void RefinementProduct::record(std::string_view pair, Violation violation) {
  violations_.try_emplace(std::string(pair), std::move(violation));  // the first one per pair
}

void RefinementProduct::forEachSuccessor(std::string_view pair, SuccessorCallback callback) {
  const NodeId node = nodeOf(pair);
  // After ✓ nothing is observed; below a divergent node the FD specification allows anything.
  if (normal_.terminated(node)) return;
  if (model_ == RefinementModel::FailuresDivergences && normal_.divergent(node)) return;
  normal_.expand(node);
  const std::string_view implState = implOf(pair);

  outs_.clear();
  arena_.clear();
  impl_.forEachSuccessor(implState, [&](Label label, std::string_view next) {
    outs_.push_back({label, static_cast<std::uint32_t>(arena_.size()), static_cast<std::uint32_t>(next.size())});
    arena_.append(next);
  });

  // The implementation's offers in spec labels, and whether it is stable (no τ, no ✓: a state
  // that can terminate may refuse every ordinary event, so it constrains nothing).
  if (++generation_ == 0) {
    std::fill(offeredStamp_.begin(), offeredStamp_.end(), 0);
    generation_ = 1;
  }
  bool stable = true;
  for (const Out& out : outs_) {
    if (out.label == kTau || out.label == kTick) {
      stable = false;
      continue;
    }
    const Label spec = toSpec_[out.label];
    if (spec != kTau) offeredStamp_[spec] = generation_;
  }

  bool violated = false;
  auto violate = [&](Violation violation) {
    if (violated) return;
    violated = true;
    violation.node = node;
    record(pair, std::move(violation));
  };
  const bool tickTock = model_ == RefinementModel::TickTock;
  NodeId tockNode = kNoNode;
  bool tockNodeKnown = false;
  for (const Out& out : outs_) {
    if (out.label == kTau) {
      emit(callback, kTau, node, target(out));
      continue;
    }
    const Label spec = out.label == kTick ? kTick : toSpec_[out.label];
    const NodeId next = spec == kTau ? kNoNode : normal_.successor(node, spec);
    if (next == kNoNode) {
      violate({Violation::Kind::Event, out.label, std::string(target(out)), kNoNode, {}});
      continue;
    }
    if (tickTock && stable && out.label == implTock_) {
      // The refusal recorded before this tock is everything the state does not offer.
      if (!tockNodeKnown) {
        tockNode = normal_.tockAfterRefusal(node, specTock_, [this](Label l) { return offered(l); });
        tockNodeKnown = true;
      }
      if (tockNode == kNoNode) {
        violate({Violation::Kind::RefusalBeforeTock, out.label, std::string(target(out)), kNoNode, {}});
        continue;
      }
      emit(callback, out.label, tockNode, target(out));
      continue;
    }
    emit(callback, out.label, next, target(out));
  }
  if (!violated && stable && model_ != RefinementModel::Traces && !refusalAllowed(node))
    violate({Violation::Kind::Refusal, kTau, {}, kNoNode, {}});
  if (violated) {
    // Keep the offers for the message (rare: only at a violating pair).
    Violation& v = violations_.find(std::string(pair))->second;
    for (std::size_t e = 0; e + 1 < offeredStamp_.size(); ++e)
      if (offeredStamp_[e] == generation_) v.offered.push_back(static_cast<Label>(e));
  }
}

}  // namespace rc::check
