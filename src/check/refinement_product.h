// The pair system of a refinement check: states are (normal node, implementation state), the
// implementation leads and the normal form follows (a τ keeps the node, an event moves both).
// Expanding a pair checks the clauses of the model at it; a pair that breaks one records a
// violation, which the search's visitor looks up (the explorer expands pairs in small batches
// before visiting them, so "the last expansion" is not the pair being visited).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "check/normalise.h"
#include "check/refinement.h"

namespace rc::check {

class RefinementProduct final : public TransitionSystem {
 public:
  RefinementProduct(NormalForm& normal, TransitionSystem& spec, TransitionSystem& impl, RefinementModel model);

  // Labels are the implementation's.
  std::size_t eventCount() const override { return impl_.eventCount(); }
  std::string_view eventName(EventId event) const override { return impl_.eventName(event); }
  std::optional<EventId> tockEvent() const override { return impl_.tockEvent(); }
  // A pair is the node id (4 bytes) followed by the implementation state.
  std::size_t stateWidth() const override { return implWidth_ == 0 ? 0 : 4 + implWidth_; }
  // The normal-form node (4 bytes), then the implementation's parts.
  bool splitState(std::string_view state, std::vector<std::string_view>& parts) const override {
    if (state.size() < 4) return false;
    parts.push_back(state.substr(0, 4));
    return impl_.splitState(implOf(state), parts);
  }
  void initialState(std::string& out) override;
  void forEachSuccessor(std::string_view pair, SuccessorCallback callback) override;
  // A product over a clone of the implementation sharing this one's normal form, whose nodes
  // are then created and read under a lock (a node's id is part of the pair's bytes, so every
  // thread must intern nodes in the one normal form).
  std::unique_ptr<TransitionSystem> clone() override;
  const std::optional<std::string>& runtimeError() const override { return impl_.runtimeError(); }
  void expansionOrder(std::uint64_t order) override { impl_.expansionOrder(order); }

  Label specTock() const { return specTock_; }  // kTau when the specification has none
  static NodeId nodeOf(std::string_view pair);
  static std::string_view implOf(std::string_view pair) { return pair.substr(4); }

  struct Violation {
    enum class Kind {
      Event,              // the implementation does `label`, which the specification does not allow
      Refusal,            // stable, it refuses what the node's acceptances do not allow
      RefusalBeforeTock,  // tick-tock: no spec state refusing as much can do tock
    } kind;
    Label label = kTau;          // Event / RefusalBeforeTock: the implementation's transition
    std::string target;          // its target (implementation state)
    NodeId node = kNoNode;       // the specification's node at the pair
    std::vector<Label> offered;  // Refusal / RefusalBeforeTock: the spec labels offered
  };
  const Violation* violationAt(std::string_view pair) const {
    if (violations_.empty()) return nullptr;  // the common case costs nothing
    const auto found = violations_.find(std::string(pair));
    return found == violations_.end() ? nullptr : &found->second;
  }

 private:
  struct Out {  // a deferred tock: its traces successor node and its target's bytes
    NodeId node;
    std::uint32_t offset, size;
  };
  std::string_view target(const Out& out) const { return {arena_.data() + out.offset, out.size}; }
  void emit(SuccessorCallback callback, Label label, NodeId node, std::string_view implState);
  bool offered(Label specLabel) const;  // during a pair's expansion
  // This instance's copy of an expanded node (nodes never change once expanded, so each
  // instance reads its own copy without a lock; it is made under the lock).
  struct CachedNode {
    bool present = false, divergent = false;
    std::uint32_t successorsBegin = 0, successorsEnd = 0;
    std::uint32_t acceptancesBegin = 0, acceptancesEnd = 0;  // into acceptanceStarts_
  };
  const CachedNode& node(NodeId id);
  NodeId successorOf(const CachedNode& node, Label specLabel) const;
  bool refusalAllowed(const CachedNode& node) const;
  void record(std::string_view pair, Violation violation);

  // Shared by a product and its clones.
  struct Shared {
    std::mutex mutex;  // held for the normal form once there are clones
    std::atomic<bool> concurrent{false};
  };
  RefinementProduct(const RefinementProduct& other, std::unique_ptr<TransitionSystem> impl);

  std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
  std::unique_ptr<TransitionSystem> ownedImpl_;  // a clone's own copy of the implementation
  NormalForm& normal_;
  TransitionSystem& impl_;
  RefinementModel model_;
  std::size_t implWidth_;
  std::vector<Label> toSpec_;  // impl event -> spec event, kTau when the spec lacks it
  // Spec events by name, to map implementation events that appear during the search (a CSP
  // process registers its events as it meets them).
  std::unordered_map<std::string, EventId> specByName_;
  Label mapEvent(Label implEvent);
  Label implTock_ = kTau, specTock_ = kTau;
  // Scratch for one expansion.
  std::vector<Out> outs_;
  std::string arena_, scratch_;
  std::vector<std::uint32_t> offeredStamp_;  // per spec event (and ✓ last): generation if offered
  std::uint32_t generation_ = 0;
  std::unordered_map<std::string, Violation> violations_;
  std::vector<CachedNode> cache_;
  std::vector<NormalForm::Successor> cachedSuccessors_;
  std::vector<std::uint32_t> acceptanceStarts_{0};
  std::vector<Label> acceptanceLabels_;
};

}  // namespace rc::check
