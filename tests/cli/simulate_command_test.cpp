// `robochart simulate` end to end on the exploration robot: the generated controller, the
// platform code of examples/exploration-robot/platform and the embedded simulator in one program;
// its trace is a trace of the model; the same scenario gives byte-identical files; R1 shows in
// the records (after `cmd` the robot stands still in that very cycle), and so does R3 (no head-on
// collision; at an obstacle it turns or reverses). One build, reused.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;
namespace fs = std::filesystem;

// run.csv's rows as cells (no field there is quoted: states and events have no commas).
std::vector<std::vector<std::string>> csvRows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::stringstream cell(line);
    for (std::string c; std::getline(cell, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kScenario = R"({
  "name": "short",
  "seed": 3,
  "duration": 120,
  "obstacles": [{"type": "rectangle", "x": 1.05, "y": 0.75, "width": 0.08, "height": 0.4, "angle": 0.0}],
  "constants": {"turningPeriod": 8, "outPeriod": 10, "stuckDist": 3, "batteryLife": 300},
  "inputs": [{"cycle": 100, "event": "cmd"}]
})";

TEST(Simulate, ExplorationRobotRunsConformsAndIsReproducible) {
  TempProject p(Files{{"short.json", kScenario}}, "rc-simulate");
  const std::string robot = std::string(RC_SOURCE_DIR) + "/examples/exploration-robot";
  const std::string args = "simulate " + robot + " --no-warnings --scenario " + p.path() + "/short.json -o ";
  auto first = runRobochart(args + p.path() + "/one");
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find("the trace is a trace of the model"), std::string::npos) << first.output;
  for (const char* f : {"trace.txt", "run.csv", "trajectory.svg", "timeline.svg", "summary.json"})
    EXPECT_TRUE(fs::exists(p.dir / "one" / f)) << f << "\n" << first.output;

  // The robot met the wall: it turned or reversed (R3), and stopped at once on cmd (R1).
  const std::string trace = fileText(p.dir / "one" / "trace.txt");
  EXPECT_NE(trace.find("ExplorationRobot::VCModule::obstacle.in."), std::string::npos) << trace;
  EXPECT_TRUE(trace.find("TurnRightCall") != std::string::npos || trace.find("TurnLeftCall") != std::string::npos ||
              trace.find("ReverseCall") != std::string::npos)
      << trace;
  const std::string csv = fileText(p.dir / "one" / "run.csv");
  const auto cmdRow = csv.find(",cmd");
  ASSERT_NE(cmdRow, std::string::npos) << csv.substr(csv.size() > 2000 ? csv.size() - 2000 : 0);
  const std::string row = csv.substr(csv.rfind('\n', cmdRow) + 1, csv.find('\n', cmdRow) - csv.rfind('\n', cmdRow) - 1);
  EXPECT_NE(row.find(",0.00000,0.00000,0.00000,0.00000,"), std::string::npos) << "still in the cmd cycle: " << row;

  // R3 in the records: no head-on collision (driving forward into something within 30 degrees
  // of the heading), and in the cycle of every obstacle event the robot turns or reverses.
  const auto rows = csvRows(csv);
  ASSERT_FALSE(rows.empty());
  const std::vector<std::string> header = rows.front();
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t headOn = column("head_on_collisions"), state = column("state"), marks = column("events"),
                    linear = column("linear_speed");
  ASSERT_LT(marks, header.size()) << csv.substr(0, 200);
  int obstacleEvents = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), header.size()) << "row " << r;
    EXPECT_EQ(rows[r][headOn], "0") << "a head-on collision in cycle " << rows[r][0];
    if (rows[r][marks].find("obstacle.") == std::string::npos) continue;
    ++obstacleEvents;
    const std::string& reaction = rows[r][state];
    EXPECT_TRUE(reaction == "TurnLeft" || reaction == "TurnRight" || reaction == "Reverse")
        << "cycle " << rows[r][0] << " after an obstacle: " << reaction;
    EXPECT_LE(std::stod(rows[r][linear]), 0.0) << "cycle " << rows[r][0] << " still drives forward";
  }
  EXPECT_GE(obstacleEvents, 1) << "the scenario's wall is met";
  EXPECT_NE(fileText(p.dir / "one" / "summary.json").find("\"head_on_collisions\": 0"), std::string::npos);
  // Not a terminal: no progress bar in the output.
  EXPECT_EQ(first.output.find('\r'), std::string::npos) << first.output;

  // A second run in another folder: the same bytes.
  auto second = runRobochart(args + p.path() + "/two");
  ASSERT_EQ(second.status, 0) << second.output;
  for (const char* f : {"trace.txt", "run.csv", "trajectory.svg", "timeline.svg", "summary.json"})
    EXPECT_EQ(fileText(p.dir / "one" / f), fileText(p.dir / "two" / f)) << f;

  // Trials: one run per seed (random obstacles move), a table, every trace conforming.
  auto trials = runRobochart(args + p.path() + "/trials --trials 3");
  ASSERT_EQ(trials.status, 0) << trials.output;
  const std::string table = fileText(p.dir / "trials" / "trials.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4) << table;
  EXPECT_EQ(table.find(",no\n"), std::string::npos) << "a trace that does not conform:\n" << table;
  const auto trialRows = csvRows(table);
  ASSERT_EQ(trialRows.front().at(4), "head_on_collisions") << table;
  for (std::size_t r = 1; r < trialRows.size(); ++r) EXPECT_EQ(trialRows[r].at(4), "0") << table;

  // R2 on the default scenario: at the station the robot flashes and stops, then still accepts
  // cmd (and stops at once, R1).
  auto station = runRobochart("simulate " + robot + " --no-warnings --scenario " + robot +
                              "/scenarios/default.json -o " + p.path() + "/default");
  ASSERT_EQ(station.status, 0) << station.output;
  const std::string events = fileText(p.dir / "default" / "trace.txt");
  const auto found = events.find("ExplorationRobot::VCModule::found.in\n");
  ASSERT_NE(found, std::string::npos) << "the station is found in the default scenario";
  const std::string flashAndStop =
      "ExplorationRobot::VCModule::found.in\nExplorationRobot::VCModule::flash.out\nExplorationRobot::VCModule::StopCall\n";
  EXPECT_EQ(events.substr(found, flashAndStop.size()), flashAndStop);
  EXPECT_NE(events.find("ExplorationRobot::VCModule::cmd.in", found), std::string::npos);

  // A scenario with a mistake is reported with its place, before anything is built.
  TempProject bad(Files{{"bad.json", R"({"duration": -5})"}}, "rc-simulate-bad");
  auto wrong = runRobochart("simulate " + robot + " --scenario " + bad.path() + "/bad.json -o " + bad.path() + "/out");
  EXPECT_EQ(wrong.status, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("bad.json"), std::string::npos) << wrong.output;
}

}  // namespace
