// The breadth-first engine every check runs on: it owns the visited set, expands states in
// discovery order (so the store's ids are the BFS queue and no separate queue is kept), and
// hands each expanded state with its successors to the check, which decides whether to stop.
//
// On several threads (CheckOptions::threads) the states of a batch are expanded in parallel,
// each thread with its own instance of the system (TransitionSystem::clone), and their
// successors are looked up in the visited set, which nothing changes meanwhile; then the
// calling thread inserts the new ones in the order one thread would have (state by state,
// successor by successor) and visits the states in id order. So ids, parents, statistics,
// verdicts and counter-examples are those of the one-thread search, whatever the number of
// threads (docs/check-library.md, "Threads").
#pragma once

#include <chrono>
#include <memory>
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
  ~Explorer();
  Explorer(const Explorer&) = delete;
  Explorer& operator=(const Explorer&) = delete;

  // Whether targets of ✓ transitions are stored and explored (true) or only reported with
  // target kNoState (false: checks of P;RUN, where ✓ leads out of P).
  void setFollowTick(bool follow) { followTick_ = follow; }

  enum class Outcome {
    Exhausted,  // every reachable state was expanded
    Stopped,    // the visitor asked to stop
    Limited,    // a limit, a cancellation or a runtime error stopped the search (limitMessage)
  };

  // The visitor sees each state once, in BFS order, with all its transitions; it returns true
  // to stop. It may read store() but must not insert into it. It is always called on the
  // thread that called run(), while no other thread expands. States are expanded in batches
  // before they are visited, possibly by another instance of the system (systems()), so a
  // visitor must not assume that the system's last forEachSuccessor call was for the state it
  // is visiting.
  using Visitor = FunctionRef<bool(StateId, std::span<const Successor>)>;
  Outcome run(Visitor visit);

  const StateStore& store() const { return store_; }
  TransitionSystem& system() const { return system_; }
  // The instances that expanded states: system() first, then its clones (if the search ran
  // on several threads). Something a system records while expanding a state (the products'
  // violations) is in the instance that expanded it.
  std::vector<TransitionSystem*> systems() const;
  const std::string& limitMessage() const { return limitMessage_; }
  // The number of threads the search used at most (1 when it never went parallel).
  unsigned threadsUsed() const { return static_cast<unsigned>(workers_.size()); }

  Statistics statistics() const;

  // The shortest path found to `id` (the parent chain), with every state's bytes.
  Path pathTo(StateId id) const;

  // A result for `outcome`: Holds when exhausted, Error with the message when limited, Fails
  // when stopped (the caller adds the counter-example). Statistics are filled in.
  CheckResult finish(Outcome outcome) const;

 private:
  struct Worker;
  struct Pool;

  bool overLimit();
  std::size_t batchSize(StateId batchStart) const;
  void expandBatch(StateId begin, StateId end);
  void expandChunks(Worker& worker);
  bool reachesStored(const Worker& worker, std::size_t from) const;
  bool startThreads();
  void stopThreads();

  TransitionSystem& system_;
  // A copy: callers pass temporaries (the sanitizer once caught a test doing so).
  const CheckOptions options_;
  StateStore store_;
  bool followTick_ = true;
  std::uint64_t transitions_ = 0;
  std::uint32_t plies_ = 0;
  std::size_t peakMemory_ = 0;
  std::string limitMessage_;
  // Successors of the states of a batch, in per-worker buffers.
  struct Pending {
    Label label;
    std::uint32_t offset, size;
    StateId found;  // the id a parallel lookup found, or kNoState (not found, or not looked up)
    std::uint64_t hash;
  };
  struct Span {  // one state's successors: workers_[worker]->pending[begin, end)
    std::uint32_t worker, begin, end;
  };
  std::vector<Span> spans_;  // per state of the batch
  std::vector<std::unique_ptr<Worker>> workers_;  // [0] is the calling thread, with system_
  std::unique_ptr<Pool> pool_;
  bool parallelFailed_ = false;  // a clone() returned null: one thread
  std::uint64_t expandedStates_ = 0, pendingBytesTotal_ = 0;
  std::uint64_t orderBase_ = 0;
  std::size_t residentBytes_ = 0;  // the process's resident memory when last read (maxMemoryBytes)
  unsigned memorySampleCountdown_ = 0;  // expansionOrder of state id k: orderBase_ | k
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rc::check
