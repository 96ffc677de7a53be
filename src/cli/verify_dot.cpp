#include "cli/verify_dot.h"

#include <fmt/format.h>

namespace rc::cli {

namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string nodeLabel(const semantics::RoboChartSystem& system, std::string_view state, check::StateId id) {
  std::string label = fmt::format("{}", id);
  for (const auto& m : system.configuration(state)) {
    label += "\n" + m.name + ": " + (m.activeStates.empty() ? std::string("-") : m.activeStates.back());
    for (const auto& [name, value] : m.variables) label += " " + name + "=" + value;
  }
  return label;
}

}  // namespace

std::string renderDot(const semantics::RoboChartSystem& system, const check::StateStore& store,
                      const std::vector<DotEdge>& edges) {
  std::string out = fmt::format("digraph \"{}\" {{\n  node [shape=box, fontname=\"monospace\"];\n",
                                escape(system.elementName()));
  out += "  init [shape=point];\n  init -> s0;\n";
  for (check::StateId id = 0; id < store.size(); ++id)
    out += fmt::format("  s{} [label=\"{}\"{}];\n", id, escape(nodeLabel(system, store.state(id), id)),
                       id == 0 ? ", style=bold" : "");
  for (const auto& e : edges) {
    if (e.to == check::kNoState) continue;
    const std::string label = check::labelName(system, e.label);
    out += fmt::format("  s{} -> s{} [label=\"{}\"{}];\n", e.from, e.to, escape(label),
                       e.label == check::kTau ? ", style=dashed" : "");
  }
  out += "}\n";
  return out;
}

}  // namespace rc::cli
