#include "check/refinement_product.h"

#include <algorithm>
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
  for (EventId e = 0; e < spec.eventCount(); ++e) specByName_.emplace(std::string(spec.eventName(e)), e);
  toSpec_.assign(impl.eventCount(), kTau);
  for (EventId e = 0; e < impl.eventCount(); ++e)
    if (auto found = specByName_.find(std::string(impl.eventName(e))); found != specByName_.end())
      toSpec_[e] = found->second;
  implTock_ = tockOf(impl);
  specTock_ = tockOf(spec);
  if (implTock_ != kTau) toSpec_[implTock_] = specTock_;  // tock matches tock whatever its name
}

Label RefinementProduct::mapEvent(Label implEvent) {
  while (toSpec_.size() <= implEvent) {
    const auto e = static_cast<EventId>(toSpec_.size());
    auto found = specByName_.find(std::string(impl_.eventName(e)));
    toSpec_.push_back(found != specByName_.end() ? found->second : kTau);
  }
  return toSpec_[implEvent];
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
  scratch_.resize(4 + implState.size());  // allocates only when a wider state comes
  std::memcpy(scratch_.data(), &node, 4);
  std::memcpy(scratch_.data() + 4, implState.data(), implState.size());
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

  // One pass over the implementation's transitions: moves are emitted as they come, while the
  // offers (in spec labels) and stability (no τ, no ✓: a state that can terminate may refuse
  // every ordinary event, so it constrains nothing) are gathered for the refusal check. In
  // tick-tock a tock's target node depends on the whole refusal, so tocks wait for the end.
  if (++generation_ == 0) {
    std::fill(offeredStamp_.begin(), offeredStamp_.end(), 0);
    generation_ = 1;
  }
  bool stable = true, violated = false;
  auto violate = [&](Violation violation) {
    if (violated) return;
    violated = true;
    violation.node = node;
    record(pair, std::move(violation));
  };
  const bool tickTock = model_ == RefinementModel::TickTock;
  outs_.clear();
  arena_.clear();
  impl_.forEachSuccessor(implState, [&](Label label, std::string_view next) {
    if (label == kTau) {
      stable = false;
      emit(callback, kTau, node, next);
      return;
    }
    const Label spec = label == kTick ? kTick : mapEvent(label);
    if (label == kTick) stable = false;
    else if (spec != kTau) offeredStamp_[spec] = generation_;
    const NodeId successor = spec == kTau ? kNoNode : normal_.successor(node, spec);
    if (successor == kNoNode) {
      violate({Violation::Kind::Event, label, std::string(next), kNoNode, {}});
      return;
    }
    if (tickTock && label == implTock_) {
      outs_.push_back({successor, static_cast<std::uint32_t>(arena_.size()), static_cast<std::uint32_t>(next.size())});
      arena_.append(next);
      return;
    }
    emit(callback, label, successor, next);
  });
  if (!outs_.empty()) {
    // The refusal recorded before these tocks is everything the state does not offer; an
    // unstable state records none, so its tocks follow the traces successor.
    const NodeId tockNode =
        stable ? normal_.tockAfterRefusal(node, specTock_, [this](Label l) { return offered(l); }) : kNoNode;
    for (const Out& out : outs_) {
      if (!stable) {
        emit(callback, implTock_, out.node, target(out));
      } else if (tockNode == kNoNode) {
        violate({Violation::Kind::RefusalBeforeTock, implTock_, std::string(target(out)), kNoNode, {}});
      } else {
        emit(callback, implTock_, tockNode, target(out));
      }
    }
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
