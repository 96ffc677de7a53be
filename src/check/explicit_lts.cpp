#include "check/explicit_lts.h"

#include <cassert>

#include <fmt/format.h>

#include "check/explorer.h"

namespace rc::check {

EventId ExplicitLts::addEvent(std::string name) {
  events_.push_back(std::move(name));
  return static_cast<EventId>(events_.size() - 1);
}

ExplicitLts::StateIndex ExplicitLts::addState(std::string name) {
  states_.push_back(State{std::move(name), {}});
  return static_cast<StateIndex>(states_.size() - 1);
}

void ExplicitLts::addTransition(StateIndex from, Label label, StateIndex to) {
  assert(from < states_.size() && to < states_.size());
  assert(!isVisible(label) || label < events_.size());
  states_[from].out.push_back(Transition{label, to});
}

std::optional<EventId> ExplicitLts::findEvent(std::string_view name) const {
  for (std::size_t i = 0; i < events_.size(); ++i)
    if (events_[i] == name) return static_cast<EventId>(i);
  return std::nullopt;
}

std::size_t ExplicitLts::transitionCount() const {
  std::size_t count = 0;
  for (const State& state : states_) count += state.out.size();
  return count;
}

std::string ExplicitLts::encode(StateIndex state) {
  std::string bytes(4, '\0');
  for (int i = 0; i < 4; ++i) bytes[i] = static_cast<char>((state >> (8 * i)) & 0xFF);
  return bytes;
}

ExplicitLts::StateIndex ExplicitLts::decode(std::string_view state) {
  assert(state.size() == 4);
  StateIndex index = 0;
  for (int i = 3; i >= 0; --i) index = (index << 8) | static_cast<unsigned char>(state[i]);
  return index;
}

void ExplicitLts::forEachSuccessor(std::string_view state, SuccessorCallback callback) {
  char target[4];
  for (const Transition& transition : states_[decode(state)].out) {
    for (int i = 0; i < 4; ++i) target[i] = static_cast<char>((transition.target >> (8 * i)) & 0xFF);
    callback(transition.label, std::string_view(target, 4));
  }
}

std::string ExplicitLts::describeState(std::string_view state) const {
  const StateIndex index = decode(state);
  if (index < states_.size() && !states_[index].name.empty()) return states_[index].name;
  return fmt::format("s{}", index);
}

namespace {

// Another thread's handle on an ExplicitLts: forEachSuccessor only reads the LTS, so the
// threads can share it.
class ExplicitLtsView final : public TransitionSystem {
 public:
  explicit ExplicitLtsView(ExplicitLts& lts) : lts_(lts) {}
  std::size_t eventCount() const override { return lts_.eventCount(); }
  std::string_view eventName(EventId event) const override { return lts_.eventName(event); }
  std::optional<EventId> tockEvent() const override { return lts_.tockEvent(); }
  std::size_t stateWidth() const override { return lts_.stateWidth(); }
  void initialState(std::string& out) override { lts_.initialState(out); }
  void forEachSuccessor(std::string_view state, SuccessorCallback callback) override {
    lts_.forEachSuccessor(state, callback);
  }
  std::string describeState(std::string_view state) const override { return lts_.describeState(state); }
  std::unique_ptr<TransitionSystem> clone() override { return std::make_unique<ExplicitLtsView>(lts_); }

 private:
  ExplicitLts& lts_;
};

}  // namespace

std::unique_ptr<TransitionSystem> ExplicitLts::clone() { return std::make_unique<ExplicitLtsView>(*this); }

Explicated explicate(TransitionSystem& system, const CheckOptions& options) {
  Explicated out;
  for (std::size_t e = 0; e < system.eventCount(); ++e)
    out.lts.addEvent(std::string(system.eventName(static_cast<EventId>(e))));
  if (auto tock = system.tockEvent()) out.lts.setTock(*tock);
  Explorer explorer(system, options);
  const Explorer::Outcome outcome = explorer.run([&](StateId id, std::span<const Successor> successors) {
    // Ids are dense and in discovery order, so state indices equal BFS ids.
    while (out.lts.stateCount() <= id) out.lts.addState();
    for (const Successor& successor : successors) {
      while (out.lts.stateCount() <= successor.target) out.lts.addState();
      out.lts.addTransition(id, successor.label, successor.target);
    }
    return false;
  });
  out.result = explorer.finish(outcome);
  for (StateId id = 0; id < out.lts.stateCount() && id < explorer.store().size(); ++id)
    out.lts.setStateName(id, system.describeState(explorer.store().state(id)));
  return out;
}

}  // namespace rc::check
