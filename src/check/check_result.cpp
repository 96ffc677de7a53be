#include "check/check_result.h"

#include <fmt/format.h>

namespace rc::check {

std::string_view verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Holds: return "holds";
    case Verdict::Fails: return "fails";
    case Verdict::Error: return "error";
  }
  return "error";
}

std::vector<Label> Path::visibleTrace() const {
  std::vector<Label> trace;
  for (const Step& step : steps)
    if (step.label != kTau) trace.push_back(step.label);
  return trace;
}

std::string formatTrace(const TransitionSystem& system, const std::vector<Label>& trace) {
  std::string out = "<";
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (i > 0) out += ", ";
    out += labelName(system, trace[i]);
  }
  out += ">";
  return out;
}

namespace {

void appendPath(const TransitionSystem& system, const Path& path, std::string& out) {
  out += fmt::format("  start  {}\n", system.describeState(path.initial));
  for (const Step& step : path.steps)
    out += fmt::format("  {}  {}\n", labelName(system, step.label), system.describeState(step.state));
}

}  // namespace

std::string formatCounterExample(const TransitionSystem& system, const CounterExample& example) {
  std::string out = fmt::format("trace {}\n", formatTrace(system, example.path.visibleTrace()));
  appendPath(system, example.path, out);
  if (!example.loop.empty()) {
    out += "then forever:\n";
    for (const Step& step : example.loop)
      out += fmt::format("  {}  {}\n", labelName(system, step.label), system.describeState(step.state));
  }
  if (example.other) {
    out += fmt::format("and also trace {}\n", formatTrace(system, example.other->visibleTrace()));
    appendPath(system, *example.other, out);
  }
  out += example.failure;
  out += "\n";
  return out;
}

}  // namespace rc::check
