#include "check/state_store.h"

#include <atomic>
#include <bit>
#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rc::check {

namespace {

constexpr std::uint64_t kMul1 = 0x9E3779B97F4A7C15ull;
constexpr std::uint64_t kMul2 = 0xC2B2AE3D27D4EB4Full;

std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 32;
  x *= kMul1;
  x ^= x >> 29;
  x *= kMul2;
  x ^= x >> 32;
  return x;
}

std::uint64_t load64(const char* p) {
  std::uint64_t word;
  std::memcpy(&word, p, 8);
  return word;
}

std::uint32_t load32(const char* p) {
  std::uint32_t word;
  std::memcpy(&word, p, 4);
  return word;
}

constexpr std::size_t kInitialSlots = 1024;  // a power of two

}  // namespace

std::uint64_t hashBytes(std::string_view bytes) {
  // One multiply per 8-byte word and a full avalanche at the end. The tail is read with fixed-size
  // (possibly overlapping) loads, never a variable-length copy; the length is in the seed, so
  // overlapping reads cannot make two strings of different lengths collide systematically.
  const char* p = bytes.data();
  std::size_t n = bytes.size();
  std::uint64_t h = (n + 1) * kMul2;
  auto absorb = [&h](std::uint64_t word) {
    h = (h ^ word) * kMul1;
    h ^= h >> 29;
  };
  for (; n >= 8; p += 8, n -= 8) absorb(load64(p));
  if (n >= 4) {
    absorb(load32(p) | (std::uint64_t{load32(p + n - 4)} << 32));
  } else if (n > 0) {
    const auto byte = [p](std::size_t i) { return std::uint64_t{static_cast<unsigned char>(p[i])}; };
    absorb(byte(0) | (byte(n / 2) << 8) | (byte(n - 1) << 16));
  }
  return mix(h);
}

StateStore::StateStore(std::size_t fixedWidth)
    : fixedWidth_(fixedWidth), table_(kInitialSlots, 0), shift_(64 - std::countr_zero(kInitialSlots)) {
  static std::atomic<std::uint64_t> stores{0};
  serial_ = ++stores;
}

std::string_view StateStore::stored(StateId id) const {
  if (fixedWidth_ > 0)
    return {stateChunks_[id >> kChunkShift].get() + (id & kChunkMask) * fixedWidth_, fixedWidth_};
  const ArenaChunk& chunk = arenaChunks_[id >> kChunkShift];
  const std::size_t k = id & kChunkMask;
  const std::uint32_t begin = k == 0 ? 0 : chunk.ends[k - 1];
  return {chunk.bytes.data() + begin, chunk.ends[k] - begin};
}

bool StateStore::equalsStored(StateId id, std::string_view state) const {
  std::string_view bytes = stored(id);
  // An empty part (a state's empty tail) may have no storage at all: memcmp must not see null.
  return bytes.size() == state.size() &&
         (state.empty() || std::memcmp(bytes.data(), state.data(), state.size()) == 0);
}

// ---------------------------------------------------------------------------------------------
// Collapsed parts. A record is 1 and then the number of each part (varints), or 0 and the
// state's bytes when the splitter does not cut it.

namespace {

void putVarint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7F) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

}  // namespace

void StateStore::collapseParts(Splitter split) {
  assert(size_ == 0);
  if (fixedWidth_ == 0) split_ = std::move(split);
}

bool StateStore::recordOf(std::string_view state, bool addParts, std::string& record) const {
  thread_local std::vector<std::string_view> pieces;
  pieces.clear();
  record.clear();
  if (!split_(state, pieces)) {
    record.push_back('\0');
    record.append(state);
    return true;
  }
  record.push_back('\1');
  // The successors of one state share most of their parts with each other: each thread
  // remembers, per position, the last part it found and its number (numbers never change).
  struct Last {
    std::uint64_t store = 0;  // serial_ of the store (an address could be reused by another)
    std::vector<std::string> bytes;
    std::vector<StateId> ids;
  };
  thread_local Last last;
  if (last.store != serial_) {
    last.store = serial_;
    last.bytes.clear();
    last.ids.clear();
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (k == parts_.size()) {
      if (!addParts) return false;
      parts_.push_back(std::make_unique<StateStore>());
    }
    if (k == last.ids.size()) {
      last.bytes.emplace_back();
      last.ids.push_back(kNoState);
    }
    StateId part = last.ids[k];
    if (part == kNoState || last.bytes[k] != pieces[k]) {
      StateStore& dictionary = *parts_[k];
      part = addParts ? dictionary.insert(pieces[k], kNoState, 0).id : dictionary.find(pieces[k]);
      if (part == kNoState) return false;
      last.bytes[k].assign(pieces[k]);
      last.ids[k] = part;
    }
    putVarint(record, part);
  }
  return true;
}

std::string_view StateStore::state(StateId id) const {
  if (!split_) return stored(id);
  thread_local std::string bytes;
  const std::string_view record = stored(id);
  bytes.clear();
  if (record.empty() || record[0] == '\0') {
    bytes.append(record.substr(record.empty() ? 0 : 1));
    return bytes;
  }
  std::size_t k = 0;
  std::uint64_t part = 0;
  int shift = 0;
  for (std::size_t i = 1; i < record.size(); ++i) {
    const auto b = static_cast<unsigned char>(record[i]);
    part |= static_cast<std::uint64_t>(b & 0x7F) << shift;
    if (b & 0x80) {
      shift += 7;
      continue;
    }
    bytes.append(parts_[k++]->stored(static_cast<StateId>(part)));
    part = 0;
    shift = 0;
  }
  return bytes;
}

StateId StateStore::findHashed(std::string_view state, std::uint64_t hash) const {
  if (split_) {
    thread_local std::string record;
    if (!recordOf(state, false, record)) return kNoState;  // a part never seen: a new state
    state = record;
  }
  const std::uint64_t tag = hash >> 32;
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = slotIndex(hash);; i = (i + 1) & mask) {
    const Slot slot = table_[i];
    if (slot == 0) return kNoState;
    const auto id = static_cast<StateId>((slot & 0xFFFFFFFFu) - 1);
    if ((slot >> 32) == tag && equalsStored(id, state)) return id;
  }
}

StateStore::InsertResult StateStore::insertHashed(std::string_view state, std::uint64_t hash,
                                                  StateId parent, Label label) {
  assert(fixedWidth_ == 0 || state.size() == fixedWidth_);
  if (split_) {
    thread_local std::string record;
    recordOf(state, true, record);
    state = record;
  }
  // Grow at 3/4 load: linear probing stays short and a slot costs at most 8/0.375 bytes/state.
  if ((size() + 1) * 4 > table_.size() * 3) grow();
  const std::uint64_t tag = hash >> 32;
  const std::size_t mask = table_.size() - 1;
  std::size_t i = slotIndex(hash);
  for (;; i = (i + 1) & mask) {
    const Slot slot = table_[i];
    if (slot == 0) break;
    const auto id = static_cast<StateId>((slot & 0xFFFFFFFFu) - 1);
    if ((slot >> 32) == tag && equalsStored(id, state)) return {id, false};
  }
  assert(size() < kNoState - 1);
  const auto id = static_cast<StateId>(size_);
  table_[i] = (tag << 32) | (std::uint64_t{id} + 1);
  if ((id & kChunkMask) == 0) {
    parentChunks_.push_back(std::make_unique_for_overwrite<std::uint64_t[]>(kChunkStates));
    if (fixedWidth_ > 0) {
      stateChunks_.push_back(std::make_unique_for_overwrite<char[]>(kChunkStates * fixedWidth_));
    } else {
      std::size_t guess = 0;
      if (!arenaChunks_.empty()) {
        auto& full = arenaChunks_.back().bytes;
        full.shrink_to_fit();  // no slack in full chunks
        closedArenaBytes_ += full.capacity() + kChunkStates * sizeof(std::uint32_t);
        guess = full.size() + full.size() / 8;
      }
      arenaChunks_.push_back({{}, std::make_unique_for_overwrite<std::uint32_t[]>(kChunkStates)});
      arenaChunks_.back().bytes.reserve(guess);
    }
  }
  parentChunks_.back()[id & kChunkMask] = (std::uint64_t{label} << 32) | parent;
  if (fixedWidth_ > 0) {
    std::memcpy(stateChunks_.back().get() + (id & kChunkMask) * fixedWidth_, state.data(), fixedWidth_);
  } else {
    ArenaChunk& chunk = arenaChunks_.back();
    if (chunk.bytes.size() + state.size() > std::numeric_limits<std::uint32_t>::max()) {
      // 32-bit offsets: a chunk holds at most 4 GiB of states (256 KiB per state on average).
      std::fprintf(stderr, "robochart: states of more than 256 KiB are not supported\n");
      std::abort();
    }
    chunk.bytes.insert(chunk.bytes.end(), state.data(), state.data() + state.size());
    chunk.ends[id & kChunkMask] = static_cast<std::uint32_t>(chunk.bytes.size());
  }
  ++size_;
  return {id, true};
}

void StateStore::grow() {
  std::vector<Slot> bigger(table_.size() * 2, 0);
  const std::size_t mask = bigger.size() - 1;
  const unsigned shift = shift_ - 1;
  // The tag is the hash's top 32 bits: enough for the home slot while the table has at most
  // 2^32 slots; past that the state's hash is computed again.
  const bool tagSuffices = shift >= 32;
  for (const Slot slot : table_) {
    if (slot == 0) continue;
    std::uint64_t hash = slot & 0xFFFFFFFF00000000ull;
    if (!tagSuffices) hash = hashBytes(state(static_cast<StateId>((slot & 0xFFFFFFFFu) - 1)));
    std::size_t i = static_cast<std::size_t>(hash >> shift);
    while (bigger[i] != 0) i = (i + 1) & mask;
    bigger[i] = slot;
  }
  table_.swap(bigger);
  shift_ = shift;
}

std::vector<StateId> StateStore::pathFromRoot(StateId id) const {
  std::vector<StateId> path;
  for (StateId at = id; at != kNoState; at = parent(at)) path.push_back(at);
  return {path.rbegin(), path.rend()};
}

std::size_t StateStore::memoryBytes() const {
  std::size_t arena = closedArenaBytes_;
  if (!arenaChunks_.empty()) arena += arenaChunks_.back().bytes.capacity() + kChunkStates * sizeof(std::uint32_t);
  std::size_t dictionaries = 0;
  for (const auto& d : parts_) dictionaries += d->memoryBytes();
  return stateChunks_.size() * kChunkStates * fixedWidth_ + arena +
         parentChunks_.size() * kChunkStates * sizeof(std::uint64_t) +
         table_.capacity() * sizeof(Slot) + dictionaries;
}

std::size_t StateStore::memoryBytesAfterGrowth() const {
  std::size_t bytes = memoryBytes();
  if ((size() + 1) * 4 > table_.size() * 3) bytes += table_.size() * 2 * sizeof(Slot);
  return bytes;
}

}  // namespace rc::check
