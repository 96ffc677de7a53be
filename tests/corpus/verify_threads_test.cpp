// The corpus oracle's assertions (verify_oracle_test.cpp) and the examples' checked with --threads 1 and with
// --threads 2, the latter with --min-parallel-batch 1 so that even the smallest searches expand
// their states on both threads: every report must be the same apart from times — verdicts,
// state and transition counts, messages and counter-examples (so their lengths). It verifies the
// corpus twice (about 20 s on the 2-core VM: not `long`).
#include <gtest/gtest.h>

#include <string_view>

#include "cli/run_command.h"
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "corpus/corpus_files.h"

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kSkippedFolders{"robochart-fail", "robosim", "rc2rs-examples"};

struct VerifyRun {
  int status = -1;
  std::string out;
};

VerifyRun verify(const std::string& folder, const std::string& threads) {
  const std::string cmd = std::string(RC_ROBOCHART_BIN) + " verify '" + folder +
                          "' --format json --max-states 2000000 --no-warnings --allow-empty " + threads + " 2>/dev/null";
  VerifyRun r;
  const auto run = rc::testing::runShell(cmd);
  r.status = run.status;
  r.out = run.output;
  return r;
}

// The report without its times.
void dropSeconds(nlohmann::json& j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, value] : j.items()) dropSeconds(value);
  } else if (j.is_array()) {
    for (auto& value : j) dropSeconds(value);
  }
}

std::size_t steps(const nlohmann::json& behaviour) {
  return behaviour.is_object() && behaviour.contains("steps") ? behaviour["steps"].size() : 0;
}

TEST(VerifyThreads, OneAndTwoThreadsGiveTheSameReports) {
  const fs::path root = rc::testing::corpusDir() / "robochart-tests";
  if (!fs::is_directory(root)) GTEST_SKIP() << "corpus not found at " << root;
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory() && !kSkippedFolders.count(entry.path().filename().string())) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  // The case study (whose assertions include failing ones, so counter-examples) and the other
  // examples.
  for (const auto& entry : fs::directory_iterator(fs::path(RC_SOURCE_DIR) / "examples"))
    if (entry.is_directory()) folders.push_back(entry.path());
  std::size_t assertions = 0, counterexamples = 0;
  for (const auto& folder : folders) {
    const std::string name = folder.filename().string();
    const VerifyRun one = verify(folder.string(), "--threads 1");
    auto a = nlohmann::json::parse(one.out, nullptr, false);
    // Each check on two threads, one assertion after the other; then assertions side by side,
    // each check on one thread (verify.md "Threads").
    for (const char* mode : {"--threads 2 --min-parallel-batch 1 --one-at-a-time", "--threads 2"}) {
      SCOPED_TRACE(mode);
      // Side by side needs two assertions; one alone would only repeat the run before.
      if (std::string_view(mode) == "--threads 2" && !(a.is_object() && a.contains("assertions") && a["assertions"].size() > 1))
        continue;
      const VerifyRun two = verify(folder.string(), mode);
      EXPECT_EQ(one.status, two.status) << name;
      auto b = nlohmann::json::parse(two.out, nullptr, false);
      if (a.is_discarded() || b.is_discarded() || !a.contains("assertions") || !b.contains("assertions")) {
        ADD_FAILURE() << name << ": no report (status " << one.status << ", " << two.status << ")";
        continue;
      }
      dropSeconds(a);
      dropSeconds(b);
      ASSERT_EQ(a["assertions"].size(), b["assertions"].size()) << name;
      for (std::size_t i = 0; i < a["assertions"].size(); ++i) {
        const auto& x = a["assertions"][i];
        const auto& y = b["assertions"][i];
        ++assertions;
        if (x.contains("counterexample") && x["counterexample"].is_object()) ++counterexamples;
        EXPECT_EQ(x["verdict"], y["verdict"]) << name << " " << x["name"];
        EXPECT_EQ(steps(x["counterexample"]), steps(y["counterexample"])) << name << " " << x["name"];
        EXPECT_EQ(x, y) << name << " " << x["name"] << ": the reports differ";
      }
    }
  }
  std::printf("%zu assertion results in %zu folders, %zu with a counter-example: the same on 1 and 2 threads, side by side or not\n", assertions,
              folders.size(), counterexamples);
}

}  // namespace
