#include "cli/verify_behaviour.h"

#include <fmt/format.h>

namespace rc::cli {

namespace {

void appendPathSteps(const semantics::RoboChartSystem& system, const check::Path& path, RenderedBehaviour& out) {
  out.steps.push_back({"", system.configuration(path.initial)});
  for (const auto& step : path.steps) {
    out.steps.push_back({check::labelName(system, step.label), system.configuration(step.state)});
    if (step.label != check::kTau) out.trace.push_back(check::labelName(system, step.label));
  }
}

std::string traceText(const semantics::RoboChartSystem& system, const check::Path& path) {
  return check::formatTrace(system, path.visibleTrace());
}

}  // namespace

RenderedBehaviour renderBehaviour(const semantics::RoboChartSystem& system, const check::CounterExample& example,
                                  const std::string& semantics) {
  RenderedBehaviour out;
  out.semantics = semantics;
  appendPathSteps(system, example.path, out);
  out.failure = example.failure;
  if (!example.loop.empty()) {
    out.loopStart = out.steps.size();
    for (const auto& step : example.loop)
      out.steps.push_back({check::labelName(system, step.label), system.configuration(step.state)});
    out.failure += fmt::format(" (the last {} step{} repeat forever)", example.loop.size(),
                               example.loop.size() == 1 ? "" : "s");
  }
  if (example.other) {
    // Determinism: the second behaviour (same trace, possibly followed by the event) and the
    // state it ends in, so both sides of the choice are visible.
    out.failure += fmt::format("; the other behaviour, {}, ends in: {}", traceText(system, *example.other),
                               system.describeState(example.other->lastState()));
  }
  return out;
}

RenderedBehaviour noBehaviour(const std::string& semantics, const std::string& failure) {
  RenderedBehaviour out;
  out.semantics = semantics;
  out.failure = "no such behaviour exists: " + failure;
  return out;
}

}  // namespace rc::cli
