// Cycles of "internal" transitions (τ for divergence; τ and unhurried tock for timed deadlock),
// found after a full BFS: the check records the internal edges of each expanded state, then one
// iterative Tarjan pass finds the strongly connected components.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "check/check_result.h"
#include "check/explorer.h"

namespace rc::check {

class InternalCycles {
 public:
  // Call for every expanded state, in id order (0, 1, 2, ...), with its internal edges.
  void addState(StateId id, std::span<const Successor> internalEdges);

  struct Lasso {
    StateId entry;                                   // on a cycle; smallest such id
    std::vector<std::pair<Label, StateId>> loop;     // a shortest cycle from entry to entry
  };

  // The reachable cycle entered earliest in BFS order (so its stem is a shortest path to a state
  // on any cycle), or none.
  std::optional<Lasso> find() const;

  // The counter-example for a lasso: the stem is the BFS path to its entry.
  static CounterExample counterExample(const Explorer& explorer, const Lasso& lasso, std::string failure);

 private:
  // Only states with internal edges are recorded (most states of most models have none, and a
  // search must not pay for them): `sources_` in id order, and per source its edges.
  static constexpr std::uint32_t kNotSource = 0xFFFFFFFFu;
  std::uint32_t sourceIndex(StateId id) const;  // position in sources_, or kNotSource
  std::span<const StateId> targetsOfSource(std::uint32_t source) const;
  std::vector<StateId> onCycleMarks() const;  // per source: 1 if on a cycle
  StateId expanded_ = 0;                      // states added (ids 0..expanded_-1)
  std::vector<StateId> sources_;
  std::vector<std::uint64_t> starts_{0};      // starts_[k]..starts_[k+1]: edges of sources_[k]
  std::vector<StateId> targets_;
  std::vector<Label> labels_;
};

}  // namespace rc::check
