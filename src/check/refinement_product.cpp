#include "check/refinement_product.h"

#include <algorithm>
#include <mutex>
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

RefinementProduct::RefinementProduct(const RefinementProduct& other, std::unique_ptr<TransitionSystem> impl)
    : shared_(other.shared_), ownedImpl_(std::move(impl)), normal_(other.normal_), impl_(*ownedImpl_),
      model_(other.model_), implWidth_(other.implWidth_), toSpec_(other.toSpec_), specByName_(other.specByName_),
      implTock_(other.implTock_), specTock_(other.specTock_), offeredStamp_(other.offeredStamp_.size(), 0) {}

std::unique_ptr<TransitionSystem> RefinementProduct::clone() {
  auto impl = impl_.clone();
  if (!impl) return nullptr;
  shared_->concurrent.store(true);
  return std::unique_ptr<TransitionSystem>(new RefinementProduct(*this, std::move(impl)));
}

const RefinementProduct::CachedNode& RefinementProduct::node(NodeId id) {
  if (id < cache_.size() && cache_[id].present) return cache_[id];
  std::unique_lock<std::mutex> lock(shared_->mutex, std::defer_lock);
  if (shared_->concurrent.load(std::memory_order_relaxed)) lock.lock();
  if (cache_.size() <= id) cache_.resize(std::size_t{id} + 1);
  CachedNode& cached = cache_[id];
  cached.present = true;
  cached.divergent = normal_.divergent(id);
  cached.successorsBegin = cached.successorsEnd = static_cast<std::uint32_t>(cachedSuccessors_.size());
  cached.acceptancesBegin = cached.acceptancesEnd = static_cast<std::uint32_t>(acceptanceStarts_.size() - 1);
  // Below a divergent node the FD specification allows anything: nothing is expanded there.
  if (model_ == RefinementModel::FailuresDivergences && cached.divergent) return cached;
  normal_.expand(id);
  for (const NormalForm::Successor& successor : normal_.successors(id)) cachedSuccessors_.push_back(successor);
  cached.successorsEnd = static_cast<std::uint32_t>(cachedSuccessors_.size());
  for (std::size_t k = 0; k < normal_.acceptanceCount(id); ++k) {
    const auto labels = normal_.acceptance(id, k);
    acceptanceLabels_.insert(acceptanceLabels_.end(), labels.begin(), labels.end());
    acceptanceStarts_.push_back(static_cast<std::uint32_t>(acceptanceLabels_.size()));
  }
  cached.acceptancesEnd = static_cast<std::uint32_t>(acceptanceStarts_.size() - 1);
  return cached;
}

NodeId RefinementProduct::successorOf(const CachedNode& node, Label specLabel) const {
  const NormalForm::Successor* begin = cachedSuccessors_.data() + node.successorsBegin;
  const NormalForm::Successor* end = cachedSuccessors_.data() + node.successorsEnd;
  // Nodes have few successors; a linear scan beats a binary search on short lists.
  if (end - begin <= 8) {
    for (const NormalForm::Successor* s = begin; s != end; ++s)
      if (s->label == specLabel) return s->node;
    return kNoNode;
  }
  const NormalForm::Successor* found =
      std::lower_bound(begin, end, specLabel, [](const NormalForm::Successor& s, Label l) { return s.label < l; });
  return found != end && found->label == specLabel ? found->node : kNoNode;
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
bool RefinementProduct::refusalAllowed(const CachedNode& node) const {
  for (std::uint32_t k = node.acceptancesBegin; k < node.acceptancesEnd; ++k) {
    bool all = true;
    for (std::uint32_t i = acceptanceStarts_[k]; i < acceptanceStarts_[k + 1]; ++i) all = all && offered(acceptanceLabels_[i]);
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
  const CachedNode& here = this->node(node);  // a reference into cache_: no node is fetched below
  if (model_ == RefinementModel::FailuresDivergences && here.divergent) return;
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
    const NodeId successor = spec == kTau ? kNoNode : successorOf(here, spec);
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
    NodeId tockNode = kNoNode;
    if (stable) {  // may create a node: under the lock
      std::unique_lock<std::mutex> lock(shared_->mutex, std::defer_lock);
      if (shared_->concurrent.load(std::memory_order_relaxed)) lock.lock();
      tockNode = normal_.tockAfterRefusal(node, specTock_, [this](Label l) { return offered(l); });
    }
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
  if (!violated && stable && model_ != RefinementModel::Traces && !refusalAllowed(here))
    violate({Violation::Kind::Refusal, kTau, {}, kNoNode, {}});
  if (violated) {
    // Keep the offers for the message (rare: only at a violating pair).
    Violation& v = violations_.find(std::string(pair))->second;
    for (std::size_t e = 0; e + 1 < offeredStamp_.size(); ++e)
      if (offeredStamp_[e] == generation_) v.offered.push_back(static_cast<Label>(e));
  }
}

}  // namespace rc::check
