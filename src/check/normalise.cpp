#include "check/normalise.h"

#include <algorithm>
#include <cstring>

#include "check/explorer.h"

namespace rc::check {

// ---------------------------------------------------------------------------------------------
// SpecGraph

std::optional<SpecGraph> SpecGraph::build(TransitionSystem& spec, const CheckOptions& options,
                                          CheckResult& error) {
  SpecGraph graph;
  Explorer explorer(spec, options);
  std::vector<Edge> sorted;
  const auto outcome = explorer.run([&](StateId, std::span<const Successor> successors) {
    sorted.clear();
    std::uint8_t flags = 0;
    for (const Successor& successor : successors) {
      sorted.push_back({successor.label, successor.target});
      if (successor.label == kTau) flags |= kHasTau;
      if (successor.label == kTick) flags |= kHasTick;
    }
    // By label, so that a node's initials come out sorted; duplicates (allowed by the
    // interface) are dropped.
    std::sort(sorted.begin(), sorted.end(), [](const Edge& a, const Edge& b) {
      return a.label != b.label ? a.label < b.label : a.target < b.target;
    });
    sorted.erase(std::unique(sorted.begin(), sorted.end(),
                             [](const Edge& a, const Edge& b) { return a.label == b.label && a.target == b.target; }),
                 sorted.end());
    graph.edges_.insert(graph.edges_.end(), sorted.begin(), sorted.end());
    graph.starts_.push_back(graph.edges_.size());
    graph.flags_.push_back(flags);
    return false;
  });
  if (outcome != Explorer::Outcome::Exhausted) {
    error = explorer.finish(outcome);
    error.message = "specification: " + error.message;
    return std::nullopt;
  }
  graph.markTauCycles();
  return graph;
}

// Iterative Tarjan over the τ edges: states in a non-trivial strongly connected component or
// with a τ self-loop are marked.
void SpecGraph::markTauCycles() {
  const auto n = static_cast<std::uint32_t>(stateCount());
  constexpr std::uint32_t kUnvisited = 0xFFFFFFFFu;
  std::vector<std::uint32_t> index(n, kUnvisited), low(n, 0), stack;
  std::vector<bool> onStack(n, false);
  std::vector<std::pair<std::uint32_t, std::uint64_t>> calls;  // (state, next edge)
  std::uint32_t counter = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != kUnvisited || stable(root)) continue;
    index[root] = low[root] = counter++;
    stack.push_back(root);
    onStack[root] = true;
    calls.push_back({root, starts_[root]});
    while (!calls.empty()) {
      auto& [v, next] = calls.back();
      if (next < starts_[v + 1]) {
        const Edge edge = edges_[next++];
        if (edge.label != kTau) continue;
        const std::uint32_t w = edge.target;
        if (w == v) {
          flags_[v] |= kOnTauCycle;
        } else if (index[w] == kUnvisited) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          onStack[w] = true;
          calls.push_back({w, starts_[w]});
        } else if (onStack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const std::uint32_t done = v;
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[done]);
      if (low[done] != index[done]) continue;
      const bool nontrivial = stack.back() != done;
      std::uint32_t member;
      do {
        member = stack.back();
        stack.pop_back();
        onStack[member] = false;
        if (nontrivial) flags_[member] |= kOnTauCycle;
      } while (member != done);
    }
  }
}

std::size_t SpecGraph::memoryBytes() const {
  return starts_.capacity() * sizeof(std::uint64_t) + edges_.capacity() * sizeof(Edge) + flags_.capacity();
}

// ---------------------------------------------------------------------------------------------
// NormalForm

NormalForm::NormalForm(const SpecGraph& graph) : graph_(graph), stamp_(graph.stateCount(), 0) {
  Node terminated;
  terminated.expanded = true;  // no successors, no acceptances: nothing is checked after ✓
  nodes_.push_back(terminated);
  seeds_.assign(1, 0);
  closeUnderTau(seeds_);
  initial_ = intern();
}

void NormalForm::closeUnderTau(const std::vector<std::uint32_t>& seeds) {
  if (++generation_ == 0) {  // wrapped: clear the stamps once every 2^32 closures
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  closure_.clear();
  for (std::uint32_t seed : seeds) {
    if (stamp_[seed] == generation_) continue;
    stamp_[seed] = generation_;
    closure_.push_back(seed);
  }
  for (std::size_t i = 0; i < closure_.size(); ++i) {
    const auto out = graph_.edges(closure_[i]);
    // τ edges come last in each state's sorted list.
    for (auto edge = out.rbegin(); edge != out.rend() && edge->label == kTau; ++edge) {
      if (stamp_[edge->target] == generation_) continue;
      stamp_[edge->target] = generation_;
      closure_.push_back(edge->target);
    }
  }
  std::sort(closure_.begin(), closure_.end());
}

NodeId NormalForm::intern() {
  key_.assign(reinterpret_cast<const char*>(closure_.data()), closure_.size() * sizeof(std::uint32_t));
  const auto [found, inserted] = index_.try_emplace(key_, static_cast<NodeId>(nodes_.size()));
  if (!inserted) return found->second;
  Node node;
  node.statesBegin = static_cast<std::uint32_t>(statePool_.size());
  statePool_.insert(statePool_.end(), closure_.begin(), closure_.end());
  node.statesEnd = static_cast<std::uint32_t>(statePool_.size());
  for (std::uint32_t state : closure_) node.divergent = node.divergent || graph_.onTauCycle(state);
  nodes_.push_back(node);
  return found->second;
}

void NormalForm::expandNow(NodeId id) {
  // Successors: all non-τ edges of the node's states grouped by label (they are gathered
  // first: interning may grow the pools the node's states live in).
  gathered_.clear();
  std::vector<std::vector<Label>> candidates;
  for (std::uint32_t i = nodes_[id].statesBegin; i < nodes_[id].statesEnd; ++i) {
    const std::uint32_t state = statePool_[i];
    const auto out = graph_.edges(state);
    for (const SpecGraph::Edge& edge : out)
      if (edge.label != kTau) gathered_.push_back(edge);
    if (graph_.canTick(state)) {
      candidates.push_back({kTick});
    } else if (graph_.stable(state)) {
      std::vector<Label> initials;
      for (const SpecGraph::Edge& edge : out)
        if (initials.empty() || initials.back() != edge.label) initials.push_back(edge.label);
      candidates.push_back(std::move(initials));
    }
  }
  std::sort(gathered_.begin(), gathered_.end(), [](const SpecGraph::Edge& a, const SpecGraph::Edge& b) {
    return a.label != b.label ? a.label < b.label : a.target < b.target;
  });
  std::vector<Successor> successors;
  const std::vector<SpecGraph::Edge>& gathered = gathered_;  // not touched by interning
  for (std::size_t begin = 0; begin < gathered.size();) {
    std::size_t end = begin;
    seeds_.clear();
    while (end < gathered.size() && gathered[end].label == gathered[begin].label) seeds_.push_back(gathered[end++].target);
    const Label label = gathered[begin].label;
    if (label == kTick) {
      successors.push_back({label, kTerminated});
    } else {
      closeUnderTau(seeds_);
      successors.push_back({label, intern()});
    }
    begin = end;
  }
  Node& node = nodes_[id];  // interning is over: the reference stays valid
  node.successorsBegin = static_cast<std::uint32_t>(successorPool_.size());
  successorPool_.insert(successorPool_.end(), successors.begin(), successors.end());
  node.successorsEnd = static_cast<std::uint32_t>(successorPool_.size());
  addMinimalAcceptances(node, candidates);
  node.expanded = true;
}

void NormalForm::addMinimalAcceptances(Node& node, std::vector<std::vector<Label>>& candidates) {
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  node.acceptancesBegin = static_cast<std::uint32_t>(acceptanceStarts_.size() - 1);
  const std::size_t firstKept = acceptanceStarts_.size() - 1;
  for (const std::vector<Label>& candidate : candidates) {
    // Kept sets are no larger, so a kept superset is impossible; only subsets matter.
    bool minimal = true;
    for (std::size_t k = firstKept; k + 1 < acceptanceStarts_.size() && minimal; ++k) {
      const auto begin = acceptancePool_.begin() + static_cast<std::ptrdiff_t>(acceptanceStarts_[k]);
      const auto end = acceptancePool_.begin() + static_cast<std::ptrdiff_t>(acceptanceStarts_[k + 1]);
      minimal = !std::includes(candidate.begin(), candidate.end(), begin, end);
    }
    if (!minimal) continue;
    acceptancePool_.insert(acceptancePool_.end(), candidate.begin(), candidate.end());
    acceptanceStarts_.push_back(static_cast<std::uint32_t>(acceptancePool_.size()));
  }
  node.acceptancesEnd = static_cast<std::uint32_t>(acceptanceStarts_.size() - 1);
}

std::span<const Label> NormalForm::acceptance(NodeId node, std::size_t index) const {
  const std::size_t k = nodes_[node].acceptancesBegin + index;
  return {acceptancePool_.data() + acceptanceStarts_[k], acceptanceStarts_[k + 1] - acceptanceStarts_[k]};
}

NodeId NormalForm::successor(NodeId id, Label label) const {
  const Node& node = nodes_[id];
  const Successor* begin = successorPool_.data() + node.successorsBegin;
  const Successor* end = successorPool_.data() + node.successorsEnd;
  // Nodes have few successors; a linear scan beats a binary search on short lists.
  if (end - begin <= 8) {
    for (const Successor* s = begin; s != end; ++s)
      if (s->label == label) return s->node;
    return kNoNode;
  }
  const Successor* found = std::lower_bound(begin, end, label, [](const Successor& s, Label l) { return s.label < l; });
  return found != end && found->label == label ? found->node : kNoNode;
}

NodeId NormalForm::tockAfterRefusal(NodeId id, Label tock, FunctionRef<bool(Label)> offered) {
  seeds_.clear();
  for (std::uint32_t i = nodes_[id].statesBegin; i < nodes_[id].statesEnd; ++i) {
    const std::uint32_t state = statePool_[i];
    if (!graph_.stable(state) || graph_.canTick(state)) continue;
    const auto out = graph_.edges(state);
    bool refusesEnough = true, canTock = false;
    for (const SpecGraph::Edge& edge : out) {
      refusesEnough = refusesEnough && offered(edge.label);
      canTock = canTock || edge.label == tock;
    }
    if (!refusesEnough || !canTock) continue;
    for (const SpecGraph::Edge& edge : out)
      if (edge.label == tock) seeds_.push_back(edge.target);
  }
  if (seeds_.empty()) return kNoNode;
  closeUnderTau(seeds_);
  return intern();
}

std::size_t NormalForm::memoryBytes() const {
  std::size_t keys = 0;
  for (const auto& [key, node] : index_) keys += key.capacity() + sizeof(key) + sizeof(node) + 16;
  return nodes_.capacity() * sizeof(Node) + statePool_.capacity() * sizeof(std::uint32_t) +
         successorPool_.capacity() * sizeof(Successor) + acceptanceStarts_.capacity() * sizeof(std::uint32_t) +
         acceptancePool_.capacity() * sizeof(Label) + keys + stamp_.capacity() * sizeof(std::uint32_t) +
         graph_.memoryBytes();
}

}  // namespace rc::check
