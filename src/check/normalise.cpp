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

NormalForm::NormalForm(const SpecGraph& graph) : graph_(graph), index_(0), stamp_(graph.stateCount(), 0) {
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
  const std::string_view key(reinterpret_cast<const char*>(closure_.data()), closure_.size() * sizeof(std::uint32_t));
  const StateStore::InsertResult found = index_.insert(key, kNoState, kTau);
  if (!found.inserted) return found.id + 1;
  Node node;
  node.statesBegin = static_cast<std::uint32_t>(statePool_.size());
  statePool_.insert(statePool_.end(), closure_.begin(), closure_.end());
  node.statesEnd = static_cast<std::uint32_t>(statePool_.size());
  for (std::uint32_t state : closure_) node.divergent = node.divergent || graph_.onTauCycle(state);
  nodes_.push_back(node);
  return found.id + 1;
}

void NormalForm::expandNow(NodeId id) {
  // Successors: all non-τ edges of the node's states grouped by label (they are gathered
  // first: interning may grow the pools the node's states live in).
  gathered_.clear();
  candidatePool_.clear();
  candidates_.clear();
  for (std::uint32_t i = nodes_[id].statesBegin; i < nodes_[id].statesEnd; ++i) {
    const std::uint32_t state = statePool_[i];
    const auto out = graph_.edges(state);
    for (const SpecGraph::Edge& edge : out)
      if (edge.label != kTau) gathered_.push_back(edge);
    const auto begin = static_cast<std::uint32_t>(candidatePool_.size());
    if (graph_.canTick(state)) {
      candidatePool_.push_back(kTick);
    } else if (graph_.stable(state)) {
      for (const SpecGraph::Edge& edge : out)  // sorted: duplicates are adjacent
        if (candidatePool_.size() == begin || candidatePool_.back() != edge.label) candidatePool_.push_back(edge.label);
    } else {
      continue;
    }
    candidates_.push_back({begin, static_cast<std::uint32_t>(candidatePool_.size())});
  }
  std::sort(gathered_.begin(), gathered_.end(), [](const SpecGraph::Edge& a, const SpecGraph::Edge& b) {
    return a.label != b.label ? a.label < b.label : a.target < b.target;
  });
  successorScratch_.clear();
  const std::vector<SpecGraph::Edge>& gathered = gathered_;  // not touched by interning
  for (std::size_t begin = 0; begin < gathered.size();) {
    std::size_t end = begin;
    seeds_.clear();
    while (end < gathered.size() && gathered[end].label == gathered[begin].label) seeds_.push_back(gathered[end++].target);
    const Label label = gathered[begin].label;
    if (label == kTick) {
      successorScratch_.push_back({label, kTerminated});
    } else {
      closeUnderTau(seeds_);
      successorScratch_.push_back({label, intern()});
    }
    begin = end;
  }
  Node& node = nodes_[id];  // interning is over: the reference stays valid
  node.successorsBegin = static_cast<std::uint32_t>(successorPool_.size());
  successorPool_.insert(successorPool_.end(), successorScratch_.begin(), successorScratch_.end());
  node.successorsEnd = static_cast<std::uint32_t>(successorPool_.size());
  addMinimalAcceptances(node);
  node.expanded = true;
}

void NormalForm::addMinimalAcceptances(Node& node) {
  // Candidates by size, then contents, so that equal ones are adjacent and every subset of a
  // candidate comes before it.
  const auto labels = [this](const std::pair<std::uint32_t, std::uint32_t>& range) {
    return std::span<const Label>(candidatePool_.data() + range.first, range.second - range.first);
  };
  std::sort(candidates_.begin(), candidates_.end(), [&](const auto& a, const auto& b) {
    const auto x = labels(a), y = labels(b);
    if (x.size() != y.size()) return x.size() < y.size();
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
  });
  node.acceptancesBegin = static_cast<std::uint32_t>(acceptanceStarts_.size() - 1);
  const std::size_t firstKept = acceptanceStarts_.size() - 1;
  for (const auto& range : candidates_) {
    const auto candidate = labels(range);
    // Kept sets are no larger, so only a kept subset (an equal set included) rules it out.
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

std::vector<Label> NormalForm::tockStateInitials(NodeId id, Label tock) const {
  std::vector<Label> initials;
  for (std::uint32_t state : states(id)) {
    if (!graph_.stable(state) || graph_.canTick(state)) continue;
    const auto out = graph_.edges(state);
    if (std::none_of(out.begin(), out.end(), [&](const SpecGraph::Edge& e) { return e.label == tock; })) continue;
    for (const SpecGraph::Edge& edge : out) initials.push_back(edge.label);
  }
  std::sort(initials.begin(), initials.end());
  initials.erase(std::unique(initials.begin(), initials.end()), initials.end());
  return initials;
}

std::size_t NormalForm::memoryBytes() const {
  const std::size_t keys = index_.memoryBytes();
  return nodes_.capacity() * sizeof(Node) + statePool_.capacity() * sizeof(std::uint32_t) +
         successorPool_.capacity() * sizeof(Successor) + acceptanceStarts_.capacity() * sizeof(std::uint32_t) +
         acceptancePool_.capacity() * sizeof(Label) + keys + stamp_.capacity() * sizeof(std::uint32_t) +
         graph_.memoryBytes();
}

}  // namespace rc::check
