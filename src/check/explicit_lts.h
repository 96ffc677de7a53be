// A small explicit LTS: numbered states, listed transitions. Used to build test systems by hand,
// as the compiled form of small components, and as the result of exploring a system whole
// (`explicate`).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "check/check_result.h"
#include "check/transition_system.h"

namespace rc::check {

class ExplicitLts final : public TransitionSystem {
 public:
  using StateIndex = std::uint32_t;
  struct Transition {
    Label label;
    StateIndex target;
  };

  // Building. Events and states are numbered from 0 in the order they are added; the first
  // state added is the initial one unless setInitial says otherwise.
  EventId addEvent(std::string name);
  void setTock(EventId tock) { tock_ = tock; }
  StateIndex addState(std::string name = {});
  void addTransition(StateIndex from, Label label, StateIndex to);
  void setInitial(StateIndex state) { initial_ = state; }
  void setStateName(StateIndex state, std::string name) { states_[state].name = std::move(name); }

  // The id of the event called `name`, if any.
  std::optional<EventId> findEvent(std::string_view name) const;

  std::size_t stateCount() const { return states_.size(); }
  std::size_t transitionCount() const;
  StateIndex initial() const { return initial_; }
  std::span<const Transition> transitionsFrom(StateIndex state) const { return states_[state].out; }

  // States are their index as 4 little-endian bytes.
  static std::string encode(StateIndex state);
  static StateIndex decode(std::string_view state);

  // TransitionSystem
  std::size_t eventCount() const override { return events_.size(); }
  std::string_view eventName(EventId event) const override { return events_[event]; }
  std::optional<EventId> tockEvent() const override { return tock_; }
  std::size_t stateWidth() const override { return 4; }
  void initialState(std::string& out) override { out = encode(initial_); }
  void forEachSuccessor(std::string_view state, SuccessorCallback callback) override;
  // The state's name, or `s<index>` when it has none.
  std::string describeState(std::string_view state) const override;
  // A view of this LTS (expanding only reads it): valid while this LTS lives unchanged.
  std::unique_ptr<TransitionSystem> clone() override;

 private:
  struct State {
    std::string name;
    std::vector<Transition> out;
  };
  std::vector<std::string> events_;
  std::vector<State> states_;
  std::optional<EventId> tock_;
  StateIndex initial_ = 0;
};

// Explores `system` completely into an explicit LTS with the same events (states numbered in
// BFS order, named by the system's descriptions). Error verdict when a limit stops it.
struct Explicated {
  ExplicitLts lts;
  CheckResult result;  // Holds when complete; stats of the exploration
};
Explicated explicate(TransitionSystem& system, const CheckOptions& options = {});

}  // namespace rc::check
