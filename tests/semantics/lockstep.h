// Two systems that must be the same LTS (memoised moves against the interpreter): both are
// searched breadth-first in lockstep from their initial states, and every state must have the
// same transitions (label and target bytes) in the same order.
#pragma once

#include <deque>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "check/transition_system.h"

namespace rc::semantics::testing {

// "" when they agree on the first `limit` states, else the first difference.
inline std::string compareInLockstep(check::TransitionSystem& a, check::TransitionSystem& b,
                                     std::size_t limit = static_cast<std::size_t>(-1)) {
  auto successors = [](check::TransitionSystem& ts, std::string_view s) {
    std::vector<std::pair<check::Label, std::string>> out;
    ts.forEachSuccessor(s, [&](check::Label l, std::string_view t) { out.emplace_back(l, std::string(t)); });
    return out;
  };
  std::string x, y;
  a.initialState(x);
  b.initialState(y);
  if (x != y) return "the initial states differ";
  std::unordered_set<std::string> seen{x};
  std::deque<std::string> queue{x};
  while (!queue.empty() && seen.size() < limit) {
    std::string state = std::move(queue.front());
    queue.pop_front();
    auto first = successors(a, state);
    auto second = successors(b, state);
    if (first != second)
      return "state " + std::to_string(seen.size()) + ": " + std::to_string(first.size()) + " transitions against " +
             std::to_string(second.size()) + ", or different ones";
    for (auto& [label, next] : first)
      if (seen.insert(next).second) queue.push_back(std::move(next));
  }
  return "";
}

}  // namespace rc::semantics::testing
