// Normalisation of a refinement specification (semantics.md §11 step 2). The specification is
// explored whole into an explicit graph (`SpecGraph`); normal nodes are τ-closed sets of its
// states, created on demand by `NormalForm` (the subset construction runs only as far as the
// pair search asks), each with at most one successor per event, its minimal acceptances and
// whether it is divergent.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "check/check_result.h"
#include "check/state_store.h"
#include "check/transition_system.h"

namespace rc::check {

// The specification's reachable states as dense ids (BFS order, 0 initial) with their
// transitions sorted by label: visible events in id order, then ✓, then τ.
class SpecGraph {
 public:
  struct Edge {
    Label label;
    std::uint32_t target;
  };

  // Explores `spec` whole. On a limit or cancellation returns none and fills `error`
  // (verdict Error, message prefixed with "specification: ").
  static std::optional<SpecGraph> build(TransitionSystem& spec, const CheckOptions& options,
                                        CheckResult& error);

  std::size_t stateCount() const { return starts_.size() - 1; }
  std::span<const Edge> edges(std::uint32_t state) const {
    return {edges_.data() + starts_[state], starts_[state + 1] - starts_[state]};
  }
  bool stable(std::uint32_t state) const { return (flags_[state] & kHasTau) == 0; }
  bool canTick(std::uint32_t state) const { return (flags_[state] & kHasTick) != 0; }
  // On a τ-cycle (a τ-closed set containing a state that can diverge contains such a state).
  bool onTauCycle(std::uint32_t state) const { return (flags_[state] & kOnTauCycle) != 0; }
  std::size_t memoryBytes() const;

 private:
  static constexpr std::uint8_t kHasTau = 1, kHasTick = 2, kOnTauCycle = 4;
  void markTauCycles();

  std::vector<std::uint64_t> starts_{0};
  std::vector<Edge> edges_;
  std::vector<std::uint8_t> flags_;
};

using NodeId = std::uint32_t;
inline constexpr NodeId kNoNode = 0xFFFFFFFFu;

class NormalForm {
 public:
  // Node 0 is the terminated node (after ✓: nothing is observed any more).
  static constexpr NodeId kTerminated = 0;

  explicit NormalForm(const SpecGraph& graph);

  NodeId initial() const { return initial_; }

  // Computes a node's successors, acceptances and divergence; call before the queries below.
  void expand(NodeId node) {
    if (!nodes_[node].expanded) expandNow(node);
  }

  // The node after `label` (a visible spec event or ✓), or kNoNode when the specification does
  // not allow it.
  NodeId successor(NodeId node, Label label) const;
  bool divergent(NodeId node) const { return nodes_[node].divergent; }
  bool terminated(NodeId node) const { return node == kTerminated; }

  // The minimal acceptances: sets of labels (spec events, ✓) such that after the node's trace
  // the specification can be stable refusing exactly what lies outside one of them. A state
  // that can do ✓ contributes {✓} (Roscoe: it can refuse every ordinary event); a stable state
  // without ✓ its initial events; an unstable one nothing.
  std::size_t acceptanceCount(NodeId node) const {
    return nodes_[node].acceptancesEnd - nodes_[node].acceptancesBegin;
  }
  std::span<const Label> acceptance(NodeId node, std::size_t index) const;

  // Tick-tock: the node after `tock` when the refusal recorded before it is what an
  // implementation offering exactly `offered` refuses — the τ-closure of the tock-targets of
  // the node's stable, non-terminating states whose initials are all offered (those are the
  // states that can refuse as much). kNoNode when there is none.
  NodeId tockAfterRefusal(NodeId node, Label tock, FunctionRef<bool(Label)> offered);
  // For messages: the union of the initials of the node's stable states that can do tock.
  std::vector<Label> tockStateInitials(NodeId node, Label tock) const;

  // The node's successors (after expand): one per label, sorted by label.
  struct Successor {
    Label label;
    NodeId node;
  };
  std::span<const Successor> successors(NodeId node) const {
    return {successorPool_.data() + nodes_[node].successorsBegin, nodes_[node].successorsEnd - nodes_[node].successorsBegin};
  }

  std::span<const std::uint32_t> states(NodeId node) const {
    return {statePool_.data() + nodes_[node].statesBegin, nodes_[node].statesEnd - nodes_[node].statesBegin};
  }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t memoryBytes() const;

 private:
  struct Node {
    std::uint32_t statesBegin = 0, statesEnd = 0;
    std::uint32_t successorsBegin = 0, successorsEnd = 0;
    std::uint32_t acceptancesBegin = 0, acceptancesEnd = 0;
    bool expanded = false, divergent = false;
  };
  void expandNow(NodeId node);
  // The τ-closure of `seeds`, sorted (overwrites `closure_`).
  void closeUnderTau(const std::vector<std::uint32_t>& seeds);
  // The node whose set is `closure_`, created if new.
  NodeId intern();
  void addMinimalAcceptances(Node& node);  // from candidates_

  const SpecGraph& graph_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> statePool_;
  std::vector<Successor> successorPool_;
  std::vector<std::uint32_t> acceptanceStarts_{0};  // acceptance i: labels [starts[i], starts[i+1])
  std::vector<Label> acceptancePool_;
  StateStore index_;  // sorted state ids as bytes; store id + 1 = node id (0 is kTerminated)
  NodeId initial_ = kNoNode;
  // Scratch.
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  std::vector<std::uint32_t> closure_, seeds_;
  std::vector<SpecGraph::Edge> gathered_;
  std::vector<Successor> successorScratch_;
  std::vector<Label> candidatePool_;  // acceptance candidates of the node being expanded
  std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates_;  // ranges in candidatePool_
};

}  // namespace rc::check
