// Event channels between the platform, controllers and machines. Components never call each
// other: a sender puts a value on a channel and the receiver takes it when one of its
// transitions or actions is ready for it.
#pragma once

#include "trace.h"

namespace robochart {

// One place, overwriting (semantics.md §8): a full buffer that receives a new value forgets the
// old one; the sender never waits. Used for asynchronous connections and for the events the
// platform reports each cycle, which wait here until the software is ready for them.
template <typename T>
class OnePlaceBuffer {
 public:
  void put(const T& v) {
    value_ = v;
    full_ = true;
  }
  bool full() const { return full_; }
  const T& peek() const { return value_; }
  T take() {
    full_ = false;
    return value_;
  }
  void clear() { full_ = false; }

 private:
  T value_{};
  bool full_ = false;
};

// The channel of an input event the platform reports: its one-place buffer, and whether the
// platform has said "not this cycle" since the last Sense. A machine ready for the event asks
// the platform again while the buffer is empty (it may have more than one reading per cycle, e.g.
// an odometer read on demand), but not after a no: a poll reports what happened this cycle, so the
// answer stands until the next Sense. This keeps a scan of a state's transitions from calling
// the platform for every idle input at every step.
template <typename T>
class PlatformInput : public OnePlaceBuffer<T> {
 public:
  bool mayAsk() const { return !refused_ && !this->full(); }
  // A value is waiting or the platform may still report one this cycle.
  bool pending() const { return this->full() || !refused_; }
  // The answer of a poll: the value it gave, or none. The platform is asked only by Sense (the
  // first poll of a cycle) or when it may be (`mayAsk`), so the answer sets the refusal flag.
  void answer(bool given, const T& v) {
    refused_ = !given;
    if (given) this->put(v);
  }

 private:
  bool refused_ = false;
};

}  // namespace robochart

namespace robochart {

// A first-in first-out queue of at most N values in a fixed array (the scripted platform's
// pending input events).
template <typename T, int N>
class FixedQueue {
 public:
  bool push(const T& v) {
    if (size_ == N) return false;
    items_[(head_ + size_) % N] = v;
    ++size_;
    return true;
  }
  bool pop(T& out) {
    if (size_ == 0) return false;
    out = items_[head_];
    head_ = (head_ + 1) % N;
    --size_;
    return true;
  }
  int size() const { return size_; }

 private:
  T items_[N] = {};
  int head_ = 0;
  int size_ = 0;
};

}  // namespace robochart
