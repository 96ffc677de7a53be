// timeline.svg, like the paper's plots: the active state per cycle as a coloured band, the
// linear and angular speed per cycle as step curves, and a mark at every event.
#include <algorithm>

#include <fmt/format.h>

#include "sim/number_format.h"
#include "sim/run_outputs.h"
#include "sim/svg_palette.h"

namespace rc::sim {

namespace {

constexpr double kWidth = 1000.0;
constexpr double kLeft = 110.0;
constexpr double kRight = 20.0;
constexpr double kPlotWidth = kWidth - kLeft - kRight;
constexpr double kBandTop = 80.0;
constexpr double kBandHeight = 36.0;
constexpr double kCurveHeight = 140.0;
constexpr double kLinearTop = kBandTop + kBandHeight + 30.0;
constexpr double kAngularTop = kLinearTop + kCurveHeight + 30.0;
constexpr double kPlotsBottom = kAngularTop + kCurveHeight;

struct CycleAxis {
  std::size_t cycles;
  double at(double cycle) const { return kLeft + kPlotWidth * cycle / static_cast<double>(std::max<std::size_t>(cycles, 1)); }
};

// One speed panel: frame, zero line, scale labels and the per-cycle step curve.
std::string speedPanel(const std::vector<CycleRecord>& records, const CycleAxis& axis, double top, double limit,
                       const std::string& title, const std::string& unit, double (*value)(const CycleRecord&)) {
  const auto y = [&](double v) { return top + kCurveHeight / 2.0 - std::clamp(v / limit, -1.0, 1.0) * kCurveHeight / 2.0; };
  std::string out = fmt::format("<g id=\"{}\">\n", title == "linear speed" ? "linear" : "angular");
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#999\"/>\n",
                     fixed(kLeft, 1), fixed(top, 1), fixed(kPlotWidth, 1), fixed(kCurveHeight, 1));
  out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#ccc\"/>\n", fixed(kLeft, 1),
                     fixed(y(0), 1), fixed(kLeft + kPlotWidth, 1), fixed(y(0), 1));
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", fixed(kLeft - 6, 1), fixed(top + 12, 1),
                     fixed(limit, 3));
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">0</text>\n", fixed(kLeft - 6, 1), fixed(y(0) + 4, 1));
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", fixed(kLeft - 6, 1),
                     fixed(top + kCurveHeight, 1), fixed(-limit, 3));
  out += fmt::format("<text x=\"{}\" y=\"{}\" font-weight=\"bold\">{} ({})</text>\n", fixed(kLeft, 1), fixed(top - 6, 1),
                     title, unit);
  std::string points;
  for (const CycleRecord& record : records) {
    const std::string level = fixed(y(value(record)), 2);
    points += fmt::format("{},{} {},{} ", fixed(axis.at(record.cycle), 2), level, fixed(axis.at(record.cycle + 1), 2), level);
  }
  if (!points.empty()) points.pop_back();
  out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#1f4e99\" stroke-width=\"1.5\"/>\n", points);
  out += "</g>\n";
  return out;
}

}  // namespace

std::string timelineSvg(const Simulation& simulation, std::size_t robot) {
  const std::vector<CycleRecord>& records = simulation.records(robot);
  const CycleAxis axis{records.size()};

  NamedColours stateColours;
  for (const CycleRecord& record : records) stateColours.indexOf(record.activeState.empty() ? "(none)" : record.activeState);
  const double legendTop = kPlotsBottom + 40.0;
  const double height = legendTop + 16.0 * static_cast<double>(stateColours.names().size()) + 20.0;

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n",
      fixed(kWidth, 0), fixed(height, 0));
  out += fmt::format("<title>{} (seed {}), robot {}</title>\n", xmlEscape(simulation.scenario().name),
                     simulation.scenario().seed, robot);
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

  // State band: one rectangle per run of cycles in the same state.
  out += "<g id=\"states\">\n";
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\" font-weight=\"bold\">state</text>\n", fixed(kLeft - 6, 1),
                     fixed(kBandTop + kBandHeight / 2 + 4, 1));
  for (std::size_t begin = 0; begin < records.size();) {
    std::size_t end = begin + 1;
    while (end < records.size() && records[end].activeState == records[begin].activeState) ++end;
    const std::string& state = records[begin].activeState.empty() ? "(none)" : records[begin].activeState;
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>cycles {}–{}: {}</title></rect>\n",
                       fixed(axis.at(static_cast<double>(begin)), 2), fixed(kBandTop, 1),
                       fixed(axis.at(static_cast<double>(end)) - axis.at(static_cast<double>(begin)), 2),
                       fixed(kBandHeight, 1), stateColours.colourOf(state), records[begin].cycle,
                       records[end - 1].cycle, xmlEscape(state));
    begin = end;
  }
  out += "</g>\n";

  const double maxTurnRate = 2.0 * epuck::kMaxWheelSpeed / epuck::kInterWheelDistance;
  out += speedPanel(records, axis, kLinearTop, epuck::kMaxWheelSpeed, "linear speed", "m/s",
                    [](const CycleRecord& r) { return r.linearSpeed; });
  out += speedPanel(records, axis, kAngularTop, maxTurnRate, "angular speed", "rad/s",
                    [](const CycleRecord& r) { return r.angularSpeed; });

  // Event marks: a dashed line through every panel at the cycle, labelled above the band.
  out += "<g id=\"events\">\n";
  for (const CycleRecord& record : records) {
    if (record.events.empty()) continue;
    std::string label;
    for (const std::string& event : record.events) label += (label.empty() ? "" : ", ") + event;
    const std::string x = fixed(axis.at(record.cycle + 0.5), 2);
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#d62728\" stroke-dasharray=\"3 2\" "
                       "stroke-width=\"0.8\"/>\n",
                       x, fixed(kBandTop - 4, 1), fixed(kPlotsBottom, 1));
    out += fmt::format("<text x=\"{0}\" y=\"{1}\" transform=\"rotate(-45 {0} {1})\" fill=\"#d62728\">{2}: {3}</text>\n", x,
                       fixed(kBandTop - 8, 1), record.cycle, xmlEscape(label));
  }
  out += "</g>\n";

  // Cycle axis and state legend.
  out += fmt::format("<text x=\"{}\" y=\"{}\">0</text>\n", fixed(kLeft, 1), fixed(kPlotsBottom + 16, 1));
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{} cycles ({} s each)</text>\n",
                     fixed(kLeft + kPlotWidth, 1), fixed(kPlotsBottom + 16, 1), records.size(),
                     fixed(simulation.scenario().cycleSeconds, 3));
  for (std::size_t i = 0; i < stateColours.names().size(); ++i) {
    const double row = legendTop + 16.0 * static_cast<double>(i);
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"10\" height=\"10\" fill=\"{}\"/><text x=\"{}\" y=\"{}\">{}</text>\n",
                       fixed(kLeft, 1), fixed(row - 9, 1), NamedColours::colour(i), fixed(kLeft + 16, 1), fixed(row, 1),
                       xmlEscape(stateColours.names()[i]));
  }
  out += "</svg>\n";
  return out;
}

}  // namespace rc::sim
