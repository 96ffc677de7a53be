// The run files: content checks and byte-for-byte determinism.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "sim/reference_controller.h"
#include "sim/run_outputs.h"
#include "sim/scenario.h"

namespace rc::sim {
namespace {

// A busy scenario: random obstacles, noise, a command half-way.
Scenario busyScenario() {
  const ScenarioLoad load = parseScenario(R"({
    "name": "busy", "seed": 11, "duration": 250, "noise": true,
    "obstacles": [{"random": {"count": 8}}],
    "inputs": [{"cycle": 200, "event": "cmd"}]
  })", "busy.json");
  EXPECT_TRUE(load.errors.empty());
  return *load.scenario;
}

void runWithReferenceController(Simulation& simulation) {
  ReferenceController controller;
  while (!simulation.finished()) {
    controller.control(simulation);
    simulation.step();
  }
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RunOutputs, SameScenarioAndSeedGiveIdenticalBytes) {
  const auto base = std::filesystem::temp_directory_path() / ("rc_sim_outputs_" + std::to_string(::getpid()));
  std::vector<std::string> contents[2];
  for (int run = 0; run < 2; ++run) {
    Simulation simulation(busyScenario());
    runWithReferenceController(simulation);
    const WrittenOutputs written = writeRunOutputs(simulation, (base / std::to_string(run)).string());
    ASSERT_TRUE(written.error.empty()) << written.error;
    ASSERT_EQ(written.paths.size(), 4u);
    for (const std::string& path : written.paths) contents[run].push_back(readFile(path));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_FALSE(contents[0][i].empty());
    EXPECT_EQ(contents[0][i], contents[1][i]) << "file " << i << " differs between runs";
  }
  std::filesystem::remove_all(base);

  // A different seed changes the run (obstacles and noise differ).
  Scenario other = busyScenario();
  other.seed = 12;
  Simulation a(busyScenario());
  runWithReferenceController(a);
  Simulation b(other);
  runWithReferenceController(b);
  EXPECT_NE(runCsv(a), runCsv(b));
}

TEST(RunOutputs, CsvHasOneRowPerCycleAndTheAnnotations) {
  Simulation simulation(busyScenario());
  runWithReferenceController(simulation);
  const std::string csv = runCsv(simulation);
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "cycle,time,robot,x,y,theta,left_speed,right_speed,linear_speed,angular_speed,odometer,collisions,"
            "head_on_collisions,leds,"
            "state,events");
  std::size_t rows = 0;
  std::string row;
  std::string cmdRow;
  while (std::getline(lines, row)) {
    ++rows;
    if (row.rfind("200,", 0) == 0) cmdRow = row;
  }
  EXPECT_EQ(rows, 250u);
  EXPECT_NE(cmdRow.find(",Finish,cmd"), std::string::npos) << cmdRow;
  EXPECT_EQ(csv.find("-0.00000,"), std::string::npos);  // no negative zero
}

TEST(RunOutputs, PicturesAndSummaryHoldTheRun) {
  Simulation simulation(busyScenario());
  runWithReferenceController(simulation);
  const std::string trajectory = trajectorySvg(simulation);
  EXPECT_EQ(trajectory.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(trajectory.find("<polyline"), std::string::npos);
  EXPECT_NE(trajectory.find("cycle 200: cmd"), std::string::npos);
  EXPECT_NE(trajectory.find("</svg>\n"), std::string::npos);

  const std::string timeline = timelineSvg(simulation);
  EXPECT_NE(timeline.find("Finish"), std::string::npos);
  EXPECT_NE(timeline.find("200: cmd"), std::string::npos);
  EXPECT_NE(timeline.find("id=\"linear\""), std::string::npos);
  EXPECT_NE(timeline.find("id=\"angular\""), std::string::npos);

  const nlohmann::json summary = nlohmann::json::parse(summaryJson(simulation));
  EXPECT_EQ(summary.at("scenario"), "busy");
  EXPECT_EQ(summary.at("cycles"), 250);
  EXPECT_EQ(summary.at("obstacles"), 8);
  EXPECT_EQ(summary.at("robots").at(0).at("events").at("cmd").at("first_cycle"), 200);
  EXPECT_EQ(summary.at("robots").at(0).at("final_state"), "Finish");
}

TEST(RunOutputs, CsvRowsForSeveralRobotsIncludingOneThatJoinedLate) {
  Simulation simulation(defaultScenario());
  for (int i = 0; i < 3; ++i) simulation.step();
  simulation.addRobot({0.3, 0.3, 0.0});
  for (int i = 0; i < 2; ++i) simulation.step();
  const std::string csv = runCsv(simulation);
  std::size_t rows = 0;
  for (char c : csv) rows += c == '\n' ? 1 : 0;
  EXPECT_EQ(rows, 1u + 5u + 2u);
  EXPECT_NE(csv.find("\n3,0.400,1,0.30000,0.30000,"), std::string::npos) << csv;
  EXPECT_NE(trajectorySvg(simulation).find("id=\"robot1\""), std::string::npos);
}

TEST(RunOutputs, UnwritableDirectoryIsReported) {
  Simulation simulation(busyScenario());
  simulation.step();
  const WrittenOutputs written = writeRunOutputs(simulation, "/proc/rc_sim_cannot_write_here");
  EXPECT_FALSE(written.error.empty());
  EXPECT_TRUE(written.paths.empty());
}

}  // namespace
}  // namespace rc::sim
