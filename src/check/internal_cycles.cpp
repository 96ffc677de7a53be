#include "check/internal_cycles.h"

#include <algorithm>
#include <cassert>
#include <deque>
#include <unordered_map>

namespace rc::check {

void InternalCycles::addState(StateId id, std::span<const Successor> internalEdges) {
  assert(id == expanded_);
  expanded_ = id + 1;
  if (internalEdges.empty()) return;
  sources_.push_back(id);
  for (const Successor& edge : internalEdges) {
    targets_.push_back(edge.target);
    labels_.push_back(edge.label);
  }
  starts_.push_back(targets_.size());
}

std::uint32_t InternalCycles::sourceIndex(StateId id) const {
  auto it = std::lower_bound(sources_.begin(), sources_.end(), id);
  return it != sources_.end() && *it == id ? static_cast<std::uint32_t>(it - sources_.begin()) : kNotSource;
}

std::span<const StateId> InternalCycles::targetsOfSource(std::uint32_t source) const {
  return {targets_.data() + starts_[source], static_cast<std::size_t>(starts_[source + 1] - starts_[source])};
}

std::vector<StateId> InternalCycles::onCycleMarks() const {
  // Iterative Tarjan over the states with internal edges. A target without internal edges (or
  // never expanded, after a limit) cannot be on a cycle and does not change any other state's
  // low-link, so it is skipped.
  const std::size_t m = sources_.size();
  constexpr StateId kUnvisited = kNoState;
  std::vector<StateId> index(m, kUnvisited), low(m, 0);
  std::vector<bool> onStack(m, false);
  std::vector<std::uint32_t> sccStack;
  std::vector<std::pair<std::uint32_t, std::size_t>> callStack;  // (source, next edge position)
  std::vector<StateId> marks(m, 0);
  StateId counter = 0;
  for (std::uint32_t root = 0; root < m; ++root) {
    if (index[root] != kUnvisited) continue;
    callStack.push_back({root, 0});
    index[root] = low[root] = counter++;
    sccStack.push_back(root);
    onStack[root] = true;
    while (!callStack.empty()) {
      auto& [v, next] = callStack.back();
      const std::span<const StateId> out = targetsOfSource(v);
      if (next < out.size()) {
        const StateId target = out[next++];
        if (target >= expanded_) continue;
        const std::uint32_t w = sourceIndex(target);
        if (w == kNotSource) continue;
        if (w == v) {
          marks[v] = 1;  // a self-loop is a cycle on its own
        } else if (index[w] == kUnvisited) {
          index[w] = low[w] = counter++;
          sccStack.push_back(w);
          onStack[w] = true;
          callStack.push_back({w, 0});
        } else if (onStack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const std::uint32_t finished = v;
      callStack.pop_back();
      if (!callStack.empty()) {
        const std::uint32_t caller = callStack.back().first;
        low[caller] = std::min(low[caller], low[finished]);
      }
      if (low[finished] == index[finished]) {
        const bool nontrivial = sccStack.back() != finished;
        std::uint32_t member;
        do {
          member = sccStack.back();
          sccStack.pop_back();
          onStack[member] = false;
          if (nontrivial) marks[member] = 1;
        } while (member != finished);
      }
    }
  }
  return marks;
}

std::optional<InternalCycles::Lasso> InternalCycles::find() const {
  const std::vector<StateId> marks = onCycleMarks();
  std::uint32_t first = kNotSource;
  for (std::uint32_t k = 0; k < marks.size(); ++k) {
    if (marks[k]) {
      first = k;  // sources_ is in id order: the smallest id on a cycle
      break;
    }
  }
  if (first == kNotSource) return std::nullopt;
  const StateId entry = sources_[first];
  // A shortest cycle through `entry`: BFS over internal edges until an edge returns to it
  // (states without internal edges lead nowhere and are not queued).
  std::unordered_map<StateId, std::pair<StateId, std::size_t>> reachedFrom;  // state -> (pred, edge)
  std::deque<std::uint32_t> queue{first};
  std::size_t closingEdge = 0;
  StateId closingFrom = kNoState;
  while (!queue.empty() && closingFrom == kNoState) {
    const std::uint32_t v = queue.front();
    queue.pop_front();
    for (std::uint64_t e = starts_[v]; e < starts_[v + 1]; ++e) {
      const StateId w = targets_[e];
      if (w == entry) {
        closingFrom = sources_[v];
        closingEdge = e;
        break;
      }
      if (w >= expanded_ || reachedFrom.count(w)) continue;
      const std::uint32_t source = sourceIndex(w);
      if (source == kNotSource) continue;
      reachedFrom.emplace(w, std::make_pair(sources_[v], e));
      queue.push_back(source);
    }
  }
  assert(closingFrom != kNoState);
  Lasso lasso;
  lasso.entry = entry;
  lasso.loop.push_back({labels_[closingEdge], entry});
  for (StateId at = closingFrom; at != entry;) {
    const auto [pred, edge] = reachedFrom.at(at);
    lasso.loop.push_back({labels_[edge], at});
    at = pred;
  }
  std::reverse(lasso.loop.begin(), lasso.loop.end());
  return lasso;
}

CounterExample InternalCycles::counterExample(const Explorer& explorer, const Lasso& lasso,
                                              std::string failure) {
  CounterExample example;
  example.path = explorer.pathTo(lasso.entry);
  for (const auto& [label, target] : lasso.loop)
    example.loop.push_back(Step{label, std::string(explorer.store().state(target))});
  example.failure = std::move(failure);
  return example;
}

}  // namespace rc::check
