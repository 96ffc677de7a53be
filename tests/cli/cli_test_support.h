// What the CLI tests share: a throw-away project folder, `verify --format json` parsed, lookup of
// one assertion's result, and reading a file of this source tree (the examples).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli/run_command.h"

namespace rc::testing {

using Files = std::vector<std::pair<std::string, std::string>>;

// Two small machines the verify, JUnit and report tests share: Loop (one state, a triggered
// self-transition: deadlock-free, never terminates) and Ends (reaches a final state on e).
inline const char* const kLoopEndsModel = R"(package p
interface I { event e }
stm Loop { uses I initial i0 state A { } transition t0 { from i0 to A } transition t1 { from A to A trigger e } }
stm Ends { uses I initial i0 state A { } final F transition t0 { from i0 to A } transition t1 { from A to F trigger e } }
)";

// A folder under the temporary directory named after the running test, removed at the end.
struct TempProject {
  std::filesystem::path dir;
  explicit TempProject(const Files& files, const std::string& prefix = "rc-test") {
    dir = std::filesystem::temp_directory_path() /
          (prefix + "-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (auto& [name, text] : files) {
      std::filesystem::create_directories((dir / name).parent_path());
      std::ofstream(dir / name) << text;
    }
  }
  ~TempProject() { std::filesystem::remove_all(dir); }
  std::string path() const { return dir.string(); }
};

// `robochart ARGS` with stdout only (stderr dropped) and the real exit status.
inline CommandResult runStdout(const std::string& args) {
  return runRobochart(args + " 2>/dev/null; exit_status=$?; exit $exit_status");
}

inline nlohmann::json verifyJson(const std::string& args, int* status = nullptr) {
  auto r = runStdout("verify --format json " + args);
  if (status) *status = r.status;
  auto j = nlohmann::json::parse(r.output, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "not JSON:\n" << r.output;
  return j;
}

inline const nlohmann::json* findAssertion(const nlohmann::json& report, const std::string& name) {
  if (!report.contains("assertions")) return nullptr;
  for (const auto& a : report["assertions"])
    if (a["name"] == name) return &a;
  return nullptr;
}

// A file of this source tree, e.g. "examples/exploration-robot/properties.assertions".
inline std::string readSource(const std::string& relative) {
  std::ifstream in(std::filesystem::path(RC_SOURCE_DIR) / relative);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace rc::testing
