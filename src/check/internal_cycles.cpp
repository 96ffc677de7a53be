#include "check/internal_cycles.h"

#include <algorithm>
#include <cassert>
#include <deque>
#include <unordered_map>

namespace rc::check {

void InternalCycles::addState(StateId id, std::span<const Successor> internalEdges) {
  assert(id + 1 == starts_.size());
  (void)id;
  for (const Successor& edge : internalEdges) {
    targets_.push_back(edge.target);
    labels_.push_back(edge.label);
  }
  starts_.push_back(targets_.size());
}

std::span<const StateId> InternalCycles::targetsOf(StateId id) const {
  if (id + 1 >= starts_.size()) return {};  // never expanded (only possible after a limit)
  return {targets_.data() + starts_[id], starts_[id + 1] - starts_[id]};
}

std::vector<StateId> InternalCycles::onCycleMarks() const {
  // Iterative Tarjan. Only states with internal edges can be on a cycle; the others are skipped
  // as roots but still visited as targets (they form trivial components).
  const std::size_t n = starts_.size() - 1;
  constexpr StateId kUnvisited = kNoState;
  std::vector<StateId> index(n, kUnvisited), low(n, 0);
  std::vector<bool> onStack(n, false);
  std::vector<StateId> sccStack;
  std::vector<std::pair<StateId, std::size_t>> callStack;  // (state, next edge position)
  std::vector<StateId> marks(n, 0);
  StateId counter = 0;
  for (StateId root = 0; root < n; ++root) {
    if (index[root] != kUnvisited || targetsOf(root).empty()) continue;
    callStack.push_back({root, 0});
    index[root] = low[root] = counter++;
    sccStack.push_back(root);
    onStack[root] = true;
    while (!callStack.empty()) {
      auto& [v, next] = callStack.back();
      const std::span<const StateId> out = targetsOf(v);
      if (next < out.size()) {
        const StateId w = out[next++];
        if (w >= n) continue;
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
      const StateId finished = v;
      callStack.pop_back();
      if (!callStack.empty()) {
        const StateId caller = callStack.back().first;
        low[caller] = std::min(low[caller], low[finished]);
      }
      if (low[finished] == index[finished]) {
        const bool nontrivial = sccStack.back() != finished;
        StateId member;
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
  StateId entry = kNoState;
  for (StateId id = 0; id < marks.size(); ++id) {
    if (marks[id]) {
      entry = id;
      break;
    }
  }
  if (entry == kNoState) return std::nullopt;
  // A shortest cycle through `entry`: BFS over internal edges until an edge returns to it.
  std::unordered_map<StateId, std::pair<StateId, std::size_t>> reachedFrom;  // state -> (pred, edge)
  std::deque<StateId> queue{entry};
  std::size_t closingEdge = 0;
  StateId closingFrom = kNoState;
  while (!queue.empty() && closingFrom == kNoState) {
    const StateId v = queue.front();
    queue.pop_front();
    for (std::size_t e = starts_[v]; e < starts_[v + 1]; ++e) {
      const StateId w = targets_[e];
      if (w == entry) {
        closingFrom = v;
        closingEdge = e;
        break;
      }
      if (w + 1 < starts_.size() && !reachedFrom.count(w)) {
        reachedFrom.emplace(w, std::make_pair(v, e));
        queue.push_back(w);
      }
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
