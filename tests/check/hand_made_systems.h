// Helpers for the check tests: a compact way to write small LTSs and to read counter-examples
// back as state indices and label names.
#pragma once

#include <initializer_list>
#include <string>
#include <tuple>
#include <vector>

#include "check/check_result.h"
#include "check/explicit_lts.h"

namespace rc::check::testing {

// Builds an LTS with `states` numbered states (state 0 initial), the given events (ids in
// order) and transitions written as {from, label, to}.
struct Edge {
  ExplicitLts::StateIndex from;
  Label label;
  ExplicitLts::StateIndex to;
};
inline ExplicitLts makeLts(std::size_t states, std::initializer_list<const char*> events,
                           std::initializer_list<Edge> edges) {
  ExplicitLts lts;
  for (const char* name : events) lts.addEvent(name);
  for (std::size_t i = 0; i < states; ++i) lts.addState();
  for (const Edge& edge : edges) lts.addTransition(edge.from, edge.label, edge.to);
  return lts;
}

// The labels of every step of a path, by name ("τ", "✓", event names).
inline std::vector<std::string> stepLabels(const TransitionSystem& system, const std::vector<Step>& steps) {
  std::vector<std::string> names;
  for (const Step& step : steps) names.push_back(labelName(system, step.label));
  return names;
}

// The states of every step of a path as LTS indices, starting with the initial state.
inline std::vector<ExplicitLts::StateIndex> pathStates(const Path& path) {
  std::vector<ExplicitLts::StateIndex> states{ExplicitLts::decode(path.initial)};
  for (const Step& step : path.steps) states.push_back(ExplicitLts::decode(step.state));
  return states;
}

inline std::vector<std::string> traceNames(const TransitionSystem& system, const Path& path) {
  std::vector<std::string> names;
  for (Label label : path.visibleTrace()) names.push_back(labelName(system, label));
  return names;
}

// Whether every step of `steps`, starting at `from`, is a transition of `lts`.
inline bool followsTransitions(const ExplicitLts& lts, ExplicitLts::StateIndex from,
                               const std::vector<Step>& steps) {
  ExplicitLts::StateIndex at = from;
  for (const Step& step : steps) {
    const ExplicitLts::StateIndex next = ExplicitLts::decode(step.state);
    bool found = false;
    for (const auto& transition : lts.transitionsFrom(at))
      found = found || (transition.label == step.label && transition.target == next);
    if (!found) return false;
    at = next;
  }
  return true;
}

}  // namespace rc::check::testing
