// trajectory.svg: the arena seen from above with obstacles, lights, each robot's path, and
// markers where events happened and where the robot collided.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "sim/number_format.h"
#include "sim/run_outputs.h"
#include "sim/svg_palette.h"

namespace rc::sim {

namespace {

constexpr double kPixelsPerMetre = 400.0;
constexpr double kMargin = 20.0;

struct ArenaCanvas {
  double arenaHeight;
  std::string x(double metres) const { return fixed(kMargin + metres * kPixelsPerMetre, 2); }
  // SVG's y grows downwards; the arena's grows upwards.
  std::string y(double metres) const { return fixed(kMargin + (arenaHeight - metres) * kPixelsPerMetre, 2); }
  static std::string length(double metres) { return fixed(metres * kPixelsPerMetre, 2); }
};

}  // namespace

std::string trajectorySvg(const Simulation& simulation) {
  const Arena& arena = simulation.arena();
  const ArenaCanvas canvas{arena.height};
  const double width = 2 * kMargin + arena.width * kPixelsPerMetre;
  const double arenaBottom = kMargin + arena.height * kPixelsPerMetre;

  // Event names first, so the legend's height is known before drawing.
  NamedColours eventColours;
  for (std::size_t r = 0; r < simulation.robotCount(); ++r)
    for (const CycleRecord& record : simulation.records(r))
      for (const std::string& event : record.events) eventColours.indexOf(event);
  const std::size_t legendRows = 2 + eventColours.names().size();
  const double height = arenaBottom + 10 + 16.0 * static_cast<double>(legendRows) + kMargin;

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n",
      fixed(width, 0), fixed(height, 0));
  out += fmt::format("<title>{} (seed {})</title>\n", xmlEscape(simulation.scenario().name), simulation.scenario().seed);
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#fafafa\" stroke=\"black\" "
                     "stroke-width=\"3\"/>\n",
                     canvas.x(0), canvas.y(arena.height), ArenaCanvas::length(arena.width),
                     ArenaCanvas::length(arena.height));

  out += "<g id=\"obstacles\" fill=\"#8c8c8c\" stroke=\"#404040\">\n";
  for (const Obstacle& obstacle : arena.obstacles) {
    if (obstacle.shape == Obstacle::Shape::circle) {
      out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n", canvas.x(obstacle.centre.x),
                         canvas.y(obstacle.centre.y), ArenaCanvas::length(obstacle.radius));
    } else {
      // Rotation is negated because the picture's y axis points down.
      out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" transform=\"translate({} {}) rotate({})\"/>\n",
                         ArenaCanvas::length(-obstacle.width / 2), ArenaCanvas::length(-obstacle.height / 2),
                         ArenaCanvas::length(obstacle.width), ArenaCanvas::length(obstacle.height),
                         canvas.x(obstacle.centre.x), canvas.y(obstacle.centre.y),
                         fixed(-obstacle.angle * 180.0 / std::numbers::pi, 3));
    }
  }
  out += "</g>\n<g id=\"lights\">\n";
  for (const LightSource& light : arena.lights) {
    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffe066\" fill-opacity=\"0.35\"/>\n",
                       canvas.x(light.position.x), canvas.y(light.position.y), ArenaCanvas::length(0.1 * light.intensity));
    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"6\" fill=\"#ffcc00\" stroke=\"#b38f00\"/>\n",
                       canvas.x(light.position.x), canvas.y(light.position.y));
  }
  out += "</g>\n";

  for (std::size_t r = 0; r < simulation.robotCount(); ++r) {
    const std::string colour = simulation.robotCount() == 1 ? "#1f4e99" : NamedColours::colour(r);
    const Pose start = simulation.startPose(r);
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on chains of string operator+.
    std::string points = fmt::format("{},{}", canvas.x(start.x), canvas.y(start.y));
    for (const CycleRecord& record : simulation.records(r))
      points += fmt::format(" {},{}", canvas.x(record.pose.x), canvas.y(record.pose.y));
    out += fmt::format("<g id=\"robot{}\">\n", r);
    out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n", points, colour);
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"8\" height=\"8\" transform=\"translate(-4 -4)\" fill=\"{}\"/>\n",
                       canvas.x(start.x), canvas.y(start.y), colour);
    for (const CycleRecord& record : simulation.records(r)) {
      if (record.collisions > 0)
        out += fmt::format("<path d=\"M {0} {1} m -4 -4 l 8 8 m 0 -8 l -8 8\" stroke=\"#d62728\" stroke-width=\"2\">"
                           "<title>cycle {2}: collision</title></path>\n",
                           canvas.x(record.pose.x), canvas.y(record.pose.y), record.cycle);
      for (const std::string& event : record.events)
        out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.5\">"
                           "<title>cycle {}: {}</title></circle>\n",
                           canvas.x(record.pose.x), canvas.y(record.pose.y), eventColours.colourOf(event),
                           record.cycle, xmlEscape(event));
    }
    const Pose end = simulation.records(r).empty() ? start : simulation.records(r).back().pose;
    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                       canvas.x(end.x), canvas.y(end.y), ArenaCanvas::length(epuck::kBodyRadius), colour);
    out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                       canvas.x(end.x), canvas.y(end.y), canvas.x(end.x + epuck::kBodyRadius * std::cos(end.theta)),
                       canvas.y(end.y + epuck::kBodyRadius * std::sin(end.theta)), colour);
    out += "</g>\n";
  }

  // Legend under the arena.
  double row = arenaBottom + 24;
  out += fmt::format("<text x=\"{}\" y=\"{}\">start ■ · end ○ · light ● · collision ✕ · {} cycles of {} s</text>\n",
                     fixed(kMargin, 0), fixed(row, 0), simulation.records(0).size(),
                     fixed(simulation.scenario().cycleSeconds, 3));
  row += 16;
  out += fmt::format("<text x=\"{}\" y=\"{}\">events:</text>\n", fixed(kMargin, 0), fixed(row, 0));
  for (std::size_t i = 0; i < eventColours.names().size(); ++i) {
    row += 16;
    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\"/><text x=\"{}\" y=\"{}\">{}</text>\n",
                       fixed(kMargin + 6, 0), fixed(row - 4, 0), NamedColours::colour(i), fixed(kMargin + 16, 0),
                       fixed(row, 0), xmlEscape(eventColours.names()[i]));
  }
  out += "</svg>\n";
  return out;
}

}  // namespace rc::sim
