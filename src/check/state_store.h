// The visited set of a breadth-first search: every state stored once, in one arena of bytes,
// found again through an open-addressing hash table, with a parent pointer per state so that a
// counter-example is rebuilt from the initial state without keeping the search tree elsewhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "check/transition_system.h"

namespace rc::check {

// Dense state ids in insertion order: in a BFS this is the order of discovery, so the ids of a
// level are contiguous and a smaller id never lies deeper than a larger one.
using StateId = std::uint32_t;
inline constexpr StateId kNoState = std::numeric_limits<StateId>::max();

// 64-bit hash of a byte string (multiply-mix over 8-byte words; our own, not cryptographic).
std::uint64_t hashBytes(std::string_view bytes);

class StateStore {
 public:
  // `fixedWidth` > 0: every state has exactly that many bytes (no per-state offsets are
  // kept); 0: widths vary.
  explicit StateStore(std::size_t fixedWidth = 0);

  struct InsertResult {
    StateId id;
    bool inserted;  // false: the state was already there (its parent is left unchanged)
  };

  // Adds `state` if new, recording how it was first reached. `state` must not point into this
  // store's own arena (copy it first: the arena may move).
  InsertResult insert(std::string_view state, StateId parent, Label label) {
    return insertHashed(state, hashBytes(state), parent, label);
  }
  // The same with the state's hashBytes() computed by the caller (see prefetch).
  InsertResult insertHashed(std::string_view state, std::uint64_t hash, StateId parent, Label label);

  // Asks the CPU to bring the table line for `hash` into cache: a search that computes the
  // hashes of a batch of successors first and prefetches them all overlaps the memory misses
  // (checking-facts.md §4 measured twice the probe rate this way).
  void prefetch(std::uint64_t hash) const { __builtin_prefetch(&table_[slotIndex(hash)]); }
  // Second stage, once the slot is cached: if the home slot holds a state with the same tag
  // (likely the same state: most successors were seen before), prefetch its bytes too.
  void prefetchCandidate(std::uint64_t hash) const {
    const Slot slot = table_[slotIndex(hash)];
    if (slot != 0 && (slot >> 32) == (hash >> 32)) {
      const auto id = static_cast<StateId>((slot & 0xFFFFFFFFu) - 1);
      __builtin_prefetch(state(id).data());
    }
  }

  // The id of `state`, or kNoState. Several threads may call find while nothing inserts.
  StateId find(std::string_view state) const { return findHashed(state, hashBytes(state)); }
  StateId findHashed(std::string_view state, std::uint64_t hash) const;

  // The bytes of a state; the view is invalidated by the next insert.
  std::string_view state(StateId id) const;

  StateId parent(StateId id) const { return static_cast<StateId>(parentOf(id)); }
  Label parentLabel(StateId id) const { return static_cast<Label>(parentOf(id) >> 32); }

  // The ids from the first stored state (the root) to `id`, both included.
  std::vector<StateId> pathFromRoot(StateId id) const;

  std::size_t size() const { return size_; }

  // Bytes held by the store (arena, offsets, parents, table), as allocated.
  std::size_t memoryBytes() const;

  // Bytes the store will need after one more insert, to enforce memory limits before growing.
  std::size_t memoryBytesAfterGrowth() const;

 private:
  // A slot holds (id + 1) in its low 32 bits (0 = empty) and the high 32 bits of the state's
  // hash, so most probes that do not match are rejected without touching the arena.
  using Slot = std::uint64_t;

  // A state's home slot is given by the top bits of its hash, the bits its tag keeps: growing
  // the table then places every slot from its tag alone (no state is read, no hash recomputed),
  // and in the order of the old table, so the new one is written front to back.
  std::size_t slotIndex(std::uint64_t hash) const { return static_cast<std::size_t>(hash >> shift_); }
  bool equalsStored(StateId id, std::string_view state) const;
  void grow();

  // Layout. Per-state data lives in chunks of kChunkStates states, allocated whole: no
  // doubling slack and no copying as the store grows. Per state:
  //   - its bytes: fixed width, in stateChunks_ (width bytes); variable width, in the arena of
  //     its chunk (its length), plus a 32-bit end offset within that arena (4 bytes);
  //   - its parent id and label (8 bytes);
  //   - its slot in the hash table (8 bytes at a load between 3/8 and 3/4).
  // A chunk's arena grows while the chunk fills (reserved from the previous chunk's size) and
  // is trimmed to its size once full, so only the last chunk has slack.
  static constexpr unsigned kChunkShift = 14;
  static constexpr std::size_t kChunkStates = std::size_t{1} << kChunkShift;
  static constexpr std::size_t kChunkMask = kChunkStates - 1;

  // parent id in the low 32 bits, label in the high 32 bits
  std::uint64_t parentOf(StateId id) const { return parentChunks_[id >> kChunkShift][id & kChunkMask]; }

  std::size_t fixedWidth_;
  std::size_t size_ = 0;
  std::vector<std::unique_ptr<char[]>> stateChunks_;  // fixed width: kChunkStates states each
  struct ArenaChunk {
    std::vector<char> bytes;                   // the chunk's states, back to back
    std::unique_ptr<std::uint32_t[]> ends;     // per state: end offset in `bytes`
  };
  std::vector<ArenaChunk> arenaChunks_;               // variable width
  std::size_t closedArenaBytes_ = 0;                  // allocated by all chunks but the last
  std::vector<std::unique_ptr<std::uint64_t[]>> parentChunks_;
  std::vector<Slot> table_;
  unsigned shift_;  // 64 - log2(table_.size())
};

}  // namespace rc::check
