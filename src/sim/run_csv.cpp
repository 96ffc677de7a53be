// run.csv: one row per robot per control cycle.
#include <fmt/format.h>

#include "sim/number_format.h"
#include "sim/run_outputs.h"

namespace rc::sim {

namespace {

// CSV field quoting (RFC 4180): only when the text needs it.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace

std::string runCsv(const Simulation& simulation) {
  std::string out =
      "cycle,time,robot,x,y,theta,left_speed,right_speed,linear_speed,angular_speed,odometer,collisions,head_on_collisions,leds,"
      "state,events\n";
  // Rows in cycle order, robots in index order within a cycle. A robot added after the start
  // has fewer records; its rows begin at the cycle it joined.
  const std::size_t cycles = simulation.records(0).size();
  for (std::size_t c = 0; c < cycles; ++c) {
    for (std::size_t r = 0; r < simulation.robotCount(); ++r) {
      const std::vector<CycleRecord>& records = simulation.records(r);
      const std::size_t missing = cycles - records.size();
      if (c < missing) continue;
      const CycleRecord& record = records[c - missing];
      std::string events;
      for (const std::string& event : record.events) events += (events.empty() ? "" : ";") + event;
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{:02x},{},{}\n", record.cycle, fixed(record.time, 3), r,
                         fixed(record.pose.x, 5), fixed(record.pose.y, 5), fixed(record.pose.theta, 5),
                         fixed(record.leftSpeed, 5), fixed(record.rightSpeed, 5), fixed(record.linearSpeed, 5),
                         fixed(record.angularSpeed, 5), fixed(record.odometer, 5), record.collisions,
                         record.headOnCollisions, record.leds, csvField(record.activeState), csvField(events));
    }
  }
  return out;
}

}  // namespace rc::sim
