#include "verify/behaviour.h"

#include <fmt/format.h>

#include "check/renamed_system.h"
#include "verify/build.h"
#include "csp/process_system.h"

namespace rc::verify {

namespace {

std::vector<semantics::MachineConfiguration> configurationOf(const check::TransitionSystem& system,
                                                             std::string_view state) {
  if (const auto* rc = asRoboChartSystem(system)) return rc->configuration(state);
  if (const auto* renamed = dynamic_cast<const check::RenamedSystem*>(&system))
    return configurationOf(renamed->inner(), state);
  // A CSP process over model elements: the configurations of the machines inside it.
  if (const auto* process = dynamic_cast<const csp::ProcessSystem*>(&system)) {
    std::vector<semantics::MachineConfiguration> machines;
    process->forEachEmbeddedState(state, [&](const check::TransitionSystem& inner, std::string_view innerState) {
      for (auto& m : configurationOf(inner, innerState)) machines.push_back(std::move(m));
    });
    if (!machines.empty()) return machines;
  }
  semantics::MachineConfiguration mc;
  mc.name = "process";
  mc.activity = system.describeState(state);
  return {mc};
}

void appendPathSteps(const check::TransitionSystem& system, const check::Path& path, RenderedBehaviour& out) {
  out.steps.push_back({"", configurationOf(system, path.initial)});
  for (const auto& step : path.steps) {
    out.steps.push_back({check::labelName(system, step.label), configurationOf(system, step.state)});
    if (step.label != check::kTau) out.trace.push_back(check::labelName(system, step.label));
  }
}

std::string traceText(const check::TransitionSystem& system, const check::Path& path) {
  return check::formatTrace(system, path.visibleTrace());
}

}  // namespace

RenderedBehaviour renderBehaviour(const check::TransitionSystem& system, const check::CounterExample& example,
                                  const std::string& semantics) {
  RenderedBehaviour out;
  out.semantics = semantics;
  appendPathSteps(system, example.path, out);
  out.failure = example.failure;
  if (!example.loop.empty()) {
    out.loopStart = out.steps.size();
    for (const auto& step : example.loop)
      out.steps.push_back({check::labelName(system, step.label), configurationOf(system, step.state)});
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

}  // namespace rc::verify
