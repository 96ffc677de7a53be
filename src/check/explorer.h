// The breadth-first engine every check runs on: it owns the visited set, expands states in
// discovery order (so the store's ids are the BFS queue and no separate queue is kept), and
// hands each expanded state with its successors to the check, which decides whether to stop.
#pragma once

#include <chrono>
#include <span>
#include <string>
#include <vector>

#include "check/check_result.h"
#include "check/state_store.h"
#include "check/transition_system.h"

namespace rc::check {

struct Successor {
  Label label;
  StateId target;  // kNoState for a ✓ transition when ✓ targets are not followed
};

class Explorer {
 public:
  Explorer(TransitionSystem& system, const CheckOptions& options);

  // Whether targets of ✓ transitions are stored and explored (true) or only reported with
  // target kNoState (false: checks of P;RUN, where ✓ leads out of P).
  void setFollowTick(bool follow) { followTick_ = follow; }

  enum class Outcome {
    Exhausted,  // every reachable state was expanded
    Stopped,    // the visitor asked to stop
    Limited,    // a limit or cancellation stopped the search (limitMessage says which)
  };

  // The visitor sees each state once, in BFS order, with all its transitions; it returns true
  // to stop. It may read store() but must not insert into it. States are expanded in small
  // batches before they are visited, so a visitor must not assume that the system's last
  // forEachSuccessor call was for the state it is visiting.
  using Visitor = FunctionRef<bool(StateId, std::span<const Successor>)>;
  Outcome run(Visitor visit);

  const StateStore& store() const { return store_; }
  TransitionSystem& system() const { return system_; }
  const std::string& limitMessage() const { return limitMessage_; }

  Statistics statistics() const;

  // The shortest path found to `id` (the parent chain), with every state's bytes.
  Path pathTo(StateId id) const;

  // A result for `outcome`: Holds when exhausted, Error with the message when limited, Fails
  // when stopped (the caller adds the counter-example). Statistics are filled in.
  CheckResult finish(Outcome outcome) const;

 private:
  bool overLimit();

  TransitionSystem& system_;
  const CheckOptions& options_;
  StateStore store_;
  bool followTick_ = true;
  std::uint64_t transitions_ = 0;
  std::uint32_t plies_ = 0;
  std::size_t peakMemory_ = 0;
  std::string limitMessage_;
  // Successors of the state being expanded, gathered before any is looked up (see run()).
  struct Pending {
    Label label;
    std::uint32_t offset, size;
    std::uint64_t hash;
  };
  std::vector<Pending> pending_;
  std::string pendingBytes_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rc::check
