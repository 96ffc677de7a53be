#include "check/explorer.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace rc::check {

namespace {
constexpr std::uint64_t kProgressInterval = 1u << 16;  // expanded states between progress calls
// Batches: the states expanded (on one or several threads) before any is visited. A batch is
// a quarter of the states seen so far, between these bounds, and smaller when its successors
// would take more than kBatchBytes (judged from the successors of the states expanded so
// far). It depends only on what the search has seen, never on the number of threads, so the
// states expanded when a visitor stops are the same on any number of threads.
constexpr std::size_t kMinBatch = 16, kMaxBatch = 16384;
constexpr std::size_t kBatchBytes = std::size_t{32} << 20;
// Within a batch, states are visited kVisitBatch at a time: their successors are inserted
// (their table slots prefetched first, so the misses overlap) and then they are visited.
constexpr std::size_t kVisitBatch = 16;
constexpr StateId kChunk = 32;  // states a thread takes at a time from a batch

// The process's resident memory (Linux: /proc/self/statm), or 0 when it cannot be read.
std::size_t residentBytes() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (file == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int read = std::fscanf(file, "%lu %lu", &size, &resident);
  std::fclose(file);
  if (read != 2) return 0;
  return static_cast<std::size_t>(resident) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}
constexpr unsigned kMemorySampleInterval = 1024;  // visited states between two readings

unsigned resolveThreads(unsigned requested) {
  if (requested != 0) return requested;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : cores;
}
}  // namespace

struct Explorer::Worker {
  std::uint32_t index = 0;
  TransitionSystem* system = nullptr;
  std::unique_ptr<TransitionSystem> owned;  // a clone (null for worker 0)
  std::vector<Pending> pending;
  std::string bytes;
  StateId errorAt = kNoState;  // the first state of this batch after which runtimeError() was set
  std::thread thread;
};

// The other threads wait for a batch, expand chunks of it, and report when they are done.
struct Explorer::Pool {
  std::mutex mutex;
  std::condition_variable wake, done;
  std::uint64_t generation = 0;
  unsigned running = 0;
  bool quit = false;
  StateId begin = 0, end = 0;
  bool lookup = false;  // look successors up in the store (several threads)
  std::atomic<StateId> next{0};
  std::atomic<bool> abort{false};  // cancelled: stop taking chunks
};

Explorer::Explorer(TransitionSystem& system, const CheckOptions& options)
    : system_(system), options_(options), store_(system.stateWidth()), pool_(std::make_unique<Pool>()),
      start_(std::chrono::steady_clock::now()) {
  if (options_.maxMemoryBytes != 0) residentBytes_ = residentBytes();
  if (options_.compactStates)
    store_.collapseParts([&system](std::string_view state, std::vector<std::string_view>& parts) {
      return system.splitState(state, parts);
    });
  auto first = std::make_unique<Worker>();
  first->system = &system_;
  workers_.push_back(std::move(first));
}

Explorer::~Explorer() { stopThreads(); }

std::vector<TransitionSystem*> Explorer::systems() const {
  std::vector<TransitionSystem*> out;
  for (const auto& w : workers_) out.push_back(w->system);
  return out;
}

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
  if (options_.maxMemoryBytes != 0) {
    // The whole process: its resident memory, read every kMemorySampleInterval states and
    // before the visited set grows, plus what that growth is about to add.
    const std::size_t store = store_.memoryBytes(), after = store_.memoryBytesAfterGrowth();
    if (++memorySampleCountdown_ >= kMemorySampleInterval || after > store) {
      memorySampleCountdown_ = 0;
      residentBytes_ = residentBytes();
    }
    const std::size_t process = std::max(residentBytes_, store) + (after - store);
    if (process > options_.maxMemoryBytes) {
      limitMessage_ = fmt::format(
          "stopped after {} states: the process would exceed the memory limit of {} bytes (it holds {} bytes, "
          "{} of them the visited set; raise it with --max-memory)",
          store_.size(), options_.maxMemoryBytes, process, after);
      return true;
    }
  }
  return false;
}

std::size_t Explorer::batchSize(StateId batchStart) const {
  std::size_t size = std::clamp<std::size_t>(batchStart / 4, kMinBatch, kMaxBatch);
  if (expandedStates_ > 0) {
    const std::uint64_t perState = pendingBytesTotal_ / expandedStates_ + 1;
    size = std::min<std::size_t>(size, std::max<std::uint64_t>(kMinBatch, kBatchBytes / perState));
  }
  return size;
}

// Expands chunks of the current batch with the worker's system until none is left: each
// state's successors are appended to the worker's buffers (spans_ says where), hashed and,
// on several threads, looked up in the store (which nobody changes meanwhile).
void Explorer::expandChunks(Worker& worker) {
  Pool& pool = *pool_;
  TransitionSystem& system = *worker.system;
  for (;;) {
    if (pool.abort.load(std::memory_order_relaxed)) return;
    if (options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed)) {
      pool.abort.store(true, std::memory_order_relaxed);
      return;
    }
    const StateId from = pool.next.fetch_add(kChunk, std::memory_order_relaxed);
    if (from >= pool.end) return;
    const StateId to = std::min<StateId>(pool.end, from + kChunk);
    const std::size_t chunkBegin = worker.pending.size();
    for (StateId id = from; id < to; ++id) {
      Span& span = spans_[id - pool.begin];
      span.worker = worker.index;
      span.begin = static_cast<std::uint32_t>(worker.pending.size());
      system.expansionOrder(orderBase_ | id);
      const auto keep = [&](Label label, std::string_view target) {
        worker.pending.push_back({label, static_cast<std::uint32_t>(worker.bytes.size()),
                                  static_cast<std::uint32_t>(target.size()), kNoState, 0});
        worker.bytes.append(target);
      };
      system.forEachSuccessor(store_.state(id), keep);
      // The cycle proviso of persistent sets for reachability: a persistent set may not lead
      // to a state seen before; the state's next persistent set is tried instead, and in the
      // end every transition. Seen before means stored when the batch began (nothing inserts
      // while a batch expands), so the choice does not depend on the number of threads; and on
      // every cycle of the reduced graph the state expanded last has its successor on the cycle
      // stored by then, so it is expanded in full and no cycle leaves a component behind.
      for (unsigned skip = 1; system.reducedLastExpansion() && reachesStored(worker, span.begin); ++skip) {
        worker.bytes.resize(worker.pending[span.begin].offset);
        worker.pending.resize(span.begin);
        system.forEachSuccessorSkipping(store_.state(id), skip, keep);
      }
      span.end = static_cast<std::uint32_t>(worker.pending.size());
      if (worker.errorAt == kNoState && system.runtimeError()) worker.errorAt = id;
    }
    for (std::size_t k = chunkBegin; k < worker.pending.size(); ++k) {
      Pending& next = worker.pending[k];
      next.hash = hashBytes({worker.bytes.data() + next.offset, next.size});
      if (pool.lookup) store_.prefetch(next.hash);
    }
    if (!pool.lookup) continue;
    for (std::size_t k = chunkBegin; k < worker.pending.size(); ++k) store_.prefetchCandidate(worker.pending[k].hash);
    for (std::size_t k = chunkBegin; k < worker.pending.size(); ++k) {
      Pending& next = worker.pending[k];
      if (next.label == kTick && !followTick_) continue;
      next.found = store_.findHashed({worker.bytes.data() + next.offset, next.size}, next.hash);
    }
  }
}

// Whether a successor of the worker's pending[from..] is stored already.
bool Explorer::reachesStored(const Worker& worker, std::size_t from) const {
  for (std::size_t k = from; k < worker.pending.size(); ++k) {
    const Pending& next = worker.pending[k];
    if (next.label == kTick && !followTick_) continue;
    if (store_.find({worker.bytes.data() + next.offset, next.size}) != kNoState) return true;
  }
  return false;
}

// Clones the system for the other threads and starts them; false (and one thread from then
// on) when the system cannot be cloned.
bool Explorer::startThreads() {
  const unsigned threads = resolveThreads(options_.threads);
  std::vector<std::unique_ptr<Worker>> more;
  for (unsigned i = 1; i < threads; ++i) {
    auto worker = std::make_unique<Worker>();
    worker->owned = system_.clone();
    if (!worker->owned) {
      parallelFailed_ = true;
      return false;
    }
    worker->index = i;
    worker->system = worker->owned.get();
    more.push_back(std::move(worker));
  }
  for (auto& worker : more) {
    Worker* w = worker.get();
    workers_.push_back(std::move(worker));
    w->thread = std::thread([this, w] {
      Pool& pool = *pool_;
      std::uint64_t seen = 0;
      for (;;) {
        {
          std::unique_lock lock(pool.mutex);
          pool.wake.wait(lock, [&] { return pool.quit || pool.generation != seen; });
          if (pool.quit) return;
          seen = pool.generation;
        }
        expandChunks(*w);
        {
          std::lock_guard lock(pool.mutex);
          if (--pool.running == 0) pool.done.notify_one();
        }
      }
    });
  }
  return true;
}

void Explorer::stopThreads() {
  if (!pool_) return;
  {
    std::lock_guard lock(pool_->mutex);
    pool_->quit = true;
  }
  pool_->wake.notify_all();
  for (auto& worker : workers_)
    if (worker->thread.joinable()) worker->thread.join();
}

void Explorer::expandBatch(StateId begin, StateId end) {
  Pool& pool = *pool_;
  const std::size_t count = end - begin;
  const unsigned threads = resolveThreads(options_.threads);
  if (threads > 1 && workers_.size() == 1 && !parallelFailed_ && count >= std::max<std::size_t>(options_.minParallelBatch, 1))
    startThreads();
  const bool parallel = workers_.size() > 1 && count >= std::max<std::size_t>(options_.minParallelBatch, 1);
  spans_.resize(count);
  for (auto& worker : workers_) {
    worker->pending.clear();
    worker->bytes.clear();
    worker->errorAt = kNoState;
  }
  pool.begin = begin;
  pool.end = end;
  pool.lookup = parallel;
  pool.next.store(begin, std::memory_order_relaxed);
  pool.abort.store(false, std::memory_order_relaxed);
  if (!parallel) {
    expandChunks(*workers_[0]);
  } else {
    {
      std::lock_guard lock(pool.mutex);
      pool.running = static_cast<unsigned>(workers_.size() - 1);
      ++pool.generation;
    }
    pool.wake.notify_all();
    expandChunks(*workers_[0]);
    std::unique_lock lock(pool.mutex);
    pool.done.wait(lock, [&] { return pool.running == 0; });
  }
  for (const auto& worker : workers_) pendingBytesTotal_ += worker->bytes.size() + worker->pending.size() * sizeof(Pending);
  expandedStates_ += count;
}

Explorer::Outcome Explorer::run(Visitor visit) {
  std::string initial;
  std::vector<Successor> successors;
  std::vector<std::size_t> successorStart;  // per state of the visit batch, into `successors`
  std::vector<std::size_t> storeSizeBefore;
  static std::atomic<std::uint64_t> searches{0};  // this process's searches, for expansionOrder
  orderBase_ = (searches.fetch_add(1, std::memory_order_relaxed) + 1) << 32;
  system_.expansionOrder(orderBase_);
  system_.initialState(initial);
  store_.insert(initial, kNoState, kTau);
  StateId levelEnd = 0;  // first id of the next level
  for (StateId batchStart = 0; batchStart < store_.size();) {
    const auto batchEnd =
        static_cast<StateId>(std::min<std::size_t>(store_.size(), batchStart + batchSize(batchStart)));
    expandBatch(batchStart, batchEnd);
    if (pool_->abort.load(std::memory_order_relaxed)) {
      overLimit();  // the cancellation
      if (limitMessage_.empty()) limitMessage_ = "the check was cancelled";
      return Outcome::Limited;
    }
    // A runtime error stops the search before the batch is visited: the one of the smallest
    // state that met one, which is the one a single thread meets first.
    StateId erred = kNoState;
    const Worker* culprit = nullptr;
    for (const auto& worker : workers_)
      if (worker->errorAt < erred) {
        erred = worker->errorAt;
        culprit = worker.get();
      }
    if (culprit != nullptr) {
      limitMessage_ = *culprit->system->runtimeError();
      return Outcome::Limited;
    }
    // Insert the successors and visit, kVisitBatch states at a time, in id order: the same
    // insertions in the same order as one thread expanding one state at a time, so the same
    // ids. A successor a parallel lookup found keeps that id; the others are inserted (or
    // found among the states this batch has added so far).
    for (StateId visitStart = batchStart; visitStart < batchEnd;) {
      const auto visitEnd = static_cast<StateId>(std::min<std::size_t>(batchEnd, visitStart + kVisitBatch));
      for (StateId id = visitStart; id < visitEnd; ++id) {
        const Span& span = spans_[id - batchStart];
        const Worker& worker = *workers_[span.worker];
        for (std::uint32_t k = span.begin; k < span.end; ++k)
          if (worker.pending[k].found == kNoState) store_.prefetch(worker.pending[k].hash);
      }
      for (StateId id = visitStart; id < visitEnd; ++id) {
        const Span& span = spans_[id - batchStart];
        const Worker& worker = *workers_[span.worker];
        for (std::uint32_t k = span.begin; k < span.end; ++k)
          if (worker.pending[k].found == kNoState) store_.prefetchCandidate(worker.pending[k].hash);
      }
      successors.clear();
      successorStart.clear();
      storeSizeBefore.clear();  // per state: the store's size before its successors went in
      for (StateId id = visitStart; id < visitEnd; ++id) {
        successorStart.push_back(successors.size());
        storeSizeBefore.push_back(store_.size());
        const Span& span = spans_[id - batchStart];
        const Worker& worker = *workers_[span.worker];
        for (std::uint32_t k = span.begin; k < span.end; ++k) {
          const Pending& next = worker.pending[k];
          if (next.label == kTick && !followTick_) {
            successors.push_back({next.label, kNoState});
            continue;
          }
          if (next.found != kNoState) {
            successors.push_back({next.label, next.found});
            continue;
          }
          const std::string_view target(worker.bytes.data() + next.offset, next.size);
          successors.push_back({next.label, store_.insertHashed(target, next.hash, id, next.label).id});
        }
      }
      successorStart.push_back(successors.size());
      transitions_ += successors.size();
      for (StateId id = visitStart; id < visitEnd; ++id) {
        if (id == levelEnd) {  // the first state of a level: the next level is what was found so far
          ++plies_;
          levelEnd = static_cast<StateId>(storeSizeBefore[id - visitStart]);
        }
        const std::size_t from = successorStart[id - visitStart], to = successorStart[id - visitStart + 1];
        if (visit(id, std::span<const Successor>(successors.data() + from, to - from))) return Outcome::Stopped;
        if ((id & (kProgressInterval - 1)) == kProgressInterval - 1) {
          peakMemory_ = std::max(peakMemory_, store_.memoryBytes());
          if (options_.progress) options_.progress(statistics());
        }
        if (overLimit()) return Outcome::Limited;
      }
      visitStart = visitEnd;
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
