// A transition system seen through a renaming of its event names: the states and transitions
// are the inner system's, only `eventName` differs. Used to compare two model elements with
// each other (RoboTool renames one element's events onto the other's, semantics.md §10.2).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "check/transition_system.h"

namespace rc::check {

class RenamedSystem final : public TransitionSystem {
 public:
  // `rename` maps an inner event name to the name seen outside.
  RenamedSystem(TransitionSystem& inner, const std::function<std::string(std::string_view)>& rename)
      : inner_(inner) {
    names_.reserve(inner.eventCount());
    for (EventId e = 0; e < inner.eventCount(); ++e) names_.push_back(rename(inner.eventName(e)));
  }

  std::size_t eventCount() const override { return names_.size(); }
  std::string_view eventName(EventId e) const override { return names_[e]; }
  std::optional<EventId> tockEvent() const override { return inner_.tockEvent(); }
  std::size_t stateWidth() const override { return inner_.stateWidth(); }
  bool splitState(std::string_view state, std::vector<std::string_view>& parts) const override {
    return inner_.splitState(state, parts);
  }
  void initialState(std::string& out) override { inner_.initialState(out); }
  void forEachSuccessor(std::string_view state, SuccessorCallback callback) override {
    inner_.forEachSuccessor(state, callback);
  }
  std::string describeState(std::string_view state) const override { return inner_.describeState(state); }
  std::unique_ptr<TransitionSystem> clone() override {
    auto inner = inner_.clone();
    if (!inner) return nullptr;
    return std::unique_ptr<TransitionSystem>(new RenamedSystem(std::move(inner), names_));
  }
  const std::optional<std::string>& runtimeError() const override { return inner_.runtimeError(); }
  void expansionOrder(std::uint64_t order) override { inner_.expansionOrder(order); }
  const TransitionSystem& inner() const { return inner_; }

 private:
  RenamedSystem(std::unique_ptr<TransitionSystem> inner, std::vector<std::string> names)
      : ownedInner_(std::move(inner)), inner_(*ownedInner_), names_(std::move(names)) {}

  std::unique_ptr<TransitionSystem> ownedInner_;  // a clone's own copy of the inner system
  TransitionSystem& inner_;
  std::vector<std::string> names_;
};

// Replaces a leading `from` (followed by "::") with `to`: `pkg::B::e.in` → `pkg::A::e.in`.
inline std::string replacePrefix(std::string_view name, std::string_view from, std::string_view to) {
  if (name.size() > from.size() + 2 && name.substr(0, from.size()) == from && name.substr(from.size(), 2) == "::")
    return std::string(to) + std::string(name.substr(from.size()));
  return std::string(name);
}

}  // namespace rc::check
