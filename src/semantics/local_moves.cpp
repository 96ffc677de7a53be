#include "semantics/local_moves.h"

namespace rc::semantics {

const LocalEntry* LocalMoveTable::find(std::string_view segment) {
  const check::StateId id = index_.find(segment);
  if (id == check::kNoState) {
    ++misses_;
    return nullptr;
  }
  ++hits_;
  return &entries_[id];
}

// An instance whose segments are mostly new (its own configurations are about as many as the
// system's states) gains little from the table and would add to the memory of the search: the
// table grows only while each entry has been looked up eight times on average (or is small),
// and the moves of a segment it does not keep are computed for the state at hand.
bool LocalMoveTable::takesEntries() const {
  if (entries_.size() >= kMaxEntries) return false;
  return entries_.size() < 4096 || entries_.size() * 8 < hits_ + misses_;
}

LocalEntry& LocalMoveTable::add(std::string_view segment, LocalEntry entry) {
  if (!takesEntries()) {
    transient_ = std::move(entry);
    return transient_;
  }
  index_.insert(segment, check::kNoState, 0);
  entries_.push_back(std::move(entry));
  return entries_.back();
}

}  // namespace rc::semantics
