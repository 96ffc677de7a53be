#include "check/explorer.h"

#include <algorithm>

#include <fmt/format.h>

namespace rc::check {

namespace {
constexpr std::uint64_t kProgressInterval = 1u << 16;  // expanded states between progress calls
constexpr std::size_t kBatchStates = 16;              // states expanded before their lookups
}

Explorer::Explorer(TransitionSystem& system, const CheckOptions& options)
    : system_(system), options_(options), store_(system.stateWidth()),
      start_(std::chrono::steady_clock::now()) {}

bool Explorer::overLimit() {
  if (options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed)) {
    limitMessage_ = "the check was cancelled";
    return true;
  }
  if (options_.maxStates != 0 && store_.size() > options_.maxStates) {
    limitMessage_ = fmt::format("stopped after {} states: the limit is {} (raise it with --max-states)",
                                store_.size(), options_.maxStates);
    return true;
  }
  if (options_.maxMemoryBytes != 0 && store_.memoryBytesAfterGrowth() > options_.maxMemoryBytes) {
    limitMessage_ = fmt::format(
        "stopped after {} states: the visited set would exceed the memory limit of {} bytes "
        "(raise it with --max-memory)",
        store_.size(), options_.maxMemoryBytes);
    return true;
  }
  return false;
}

Explorer::Outcome Explorer::run(Visitor visit) {
  std::string initial;
  std::vector<Successor> successors;
  std::vector<std::size_t> successorStart;  // per state of the batch, into `successors`
  std::vector<std::size_t> storeSizeBefore;
  system_.initialState(initial);
  store_.insert(initial, kNoState, kTau);
  StateId levelEnd = 0;  // first id of the next level
  for (StateId batchStart = 0; batchStart < store_.size();) {
    // Expand a batch of states in id order, gather all their successors, hash them and
    // prefetch their table slots (then the stored bytes they probably match), and only then
    // look them up: the cache misses overlap instead of following one another. Inserting in
    // the same order as one state at a time gives the same ids, so BFS order is unchanged.
    const auto batchEnd = static_cast<StateId>(std::min<std::size_t>(store_.size(), batchStart + kBatchStates));
    pending_.clear();
    pendingBytes_.clear();
    successorStart.clear();
    for (StateId id = batchStart; id < batchEnd; ++id) {
      successorStart.push_back(pending_.size());
      // Nothing is inserted while the batch is expanded, so the stored bytes stay put.
      system_.forEachSuccessor(store_.state(id), [&](Label label, std::string_view target) {
        pending_.push_back({label, static_cast<std::uint32_t>(pendingBytes_.size()),
                            static_cast<std::uint32_t>(target.size()), 0});
        pendingBytes_.append(target);
      });
    }
    successorStart.push_back(pending_.size());
    transitions_ += pending_.size();
    for (Pending& next : pending_) {
      next.hash = hashBytes({pendingBytes_.data() + next.offset, next.size});
      store_.prefetch(next.hash);
    }
    for (const Pending& next : pending_) store_.prefetchCandidate(next.hash);
    successors.clear();
    storeSizeBefore.clear();  // per batch state: the store's size before its successors went in
    for (StateId id = batchStart; id < batchEnd; ++id) {
      storeSizeBefore.push_back(store_.size());
      for (std::size_t k = successorStart[id - batchStart]; k < successorStart[id - batchStart + 1]; ++k) {
        const Pending& next = pending_[k];
        if (next.label == kTick && !followTick_) {
          successors.push_back({next.label, kNoState});
          continue;
        }
        const std::string_view target(pendingBytes_.data() + next.offset, next.size);
        successors.push_back({next.label, store_.insertHashed(target, next.hash, id, next.label).id});
      }
    }
    for (StateId id = batchStart; id < batchEnd; ++id) {
      if (id == levelEnd) {  // the first state of a level: the next level is what was found so far
        ++plies_;
        levelEnd = static_cast<StateId>(storeSizeBefore[id - batchStart]);
      }
      const std::size_t from = successorStart[id - batchStart], to = successorStart[id - batchStart + 1];
      if (visit(id, std::span<const Successor>(successors.data() + from, to - from))) return Outcome::Stopped;
      if ((id & (kProgressInterval - 1)) == kProgressInterval - 1) {
        peakMemory_ = std::max(peakMemory_, store_.memoryBytes());
        if (options_.progress) options_.progress(statistics());
      }
      if (overLimit()) return Outcome::Limited;
    }
    batchStart = batchEnd;
  }
  return Outcome::Exhausted;
}

Statistics Explorer::statistics() const {
  Statistics stats;
  stats.states = store_.size();
  stats.transitions = transitions_;
  stats.plies = plies_;
  stats.memoryBytes = std::max(peakMemory_, store_.memoryBytes());
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return stats;
}

Path Explorer::pathTo(StateId id) const {
  Path path;
  const std::vector<StateId> ids = store_.pathFromRoot(id);
  path.initial = std::string(store_.state(ids.front()));
  for (std::size_t i = 1; i < ids.size(); ++i)
    path.steps.push_back(Step{store_.parentLabel(ids[i]), std::string(store_.state(ids[i]))});
  return path;
}

CheckResult Explorer::finish(Outcome outcome) const {
  CheckResult result;
  result.stats = statistics();
  switch (outcome) {
    case Outcome::Exhausted: result.verdict = Verdict::Holds; break;
    case Outcome::Stopped: result.verdict = Verdict::Fails; break;
    case Outcome::Limited:
      result.verdict = Verdict::Error;
      result.message = limitMessage_;
      break;
  }
  return result;
}

}  // namespace rc::check
