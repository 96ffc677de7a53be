// The corpus as the oracle of `robochart verify` (decisions.md §7): every assertion of every
// robochart-tests folder is expected to hold, except refinement forms and assertions on csp
// processes, which are `unsupported` until part 2. Documented exceptions live in
// known-disagreements.tsv; an unlisted disagreement fails, and so does a listed one that now
// agrees (the list must stay true). Prints a table of every assertion and its verdict.
#include <gtest/gtest.h>

#include "cli/run_command.h"
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "corpus/corpus_files.h"
#include "sema/driver.h"

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kSkippedFolders{"robochart-fail", "robosim", "rc2rs-examples"};

struct Listed {
  std::string verdict, reason;
  bool seen = false;
};

// (folder, assertion) → listed verdict and reason.
std::map<std::pair<std::string, std::string>, Listed> readKnownDisagreements(std::vector<std::string>& problems) {
  std::map<std::pair<std::string, std::string>, Listed> out;
  std::ifstream in(fs::path(RC_SOURCE_DIR) / "tests/corpus/known-disagreements.tsv");
  std::string line;
  unsigned number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '\t')) cols.push_back(col);
    if (cols.size() < 4) {
      problems.push_back("known-disagreements.tsv:" + std::to_string(number) + ": expected 4 tab-separated columns");
      continue;
    }
    out[{cols[0], cols[1]}] = Listed{cols[2], cols[3]};
  }
  return out;
}

// Names of the assertions of `folder` that may be `unsupported`: refinement forms, subjects
// that are csp processes, and `assert` lines of csp blocks (named BLOCK#N).
std::set<std::pair<std::string, std::string>> part2Assertions(const std::string& folder) {
  std::set<std::pair<std::string, std::string>> out;
  auto project = rc::sema::checkPaths({folder});
  for (const auto& file : project->model.files) {
    if (!file->isAssertions) continue;
    const std::string& path = project->sources.path(file->id);
    for (const auto& item : file->items) {
      const auto* a = rc::ast::as<rc::ast::AssertionDecl>(item.get());
      if (!a) continue;
      using K = rc::ast::AssertionKind;
      const bool refinement = a->assertionKind == K::Refines || a->assertionKind == K::DoesNotRefine ||
                              a->assertionKind == K::Equals || a->assertionKind == K::NotEqual;
      const rc::ast::Decl* subject = project->model.target(a->assertionKind == K::Reachable ? a->rhs : a->lhs);
      if (refinement || (subject && subject->kind == rc::ast::ItemKind::CspBlock)) out.insert({path, a->name.text});
    }
  }
  return out;
}

struct FolderRun {
  int status = -1;
  std::string out;
};

FolderRun verifyFolder(const std::string& folder, const std::string& extraFlags = "") {
  const std::string cmd = std::string(RC_ROBOCHART_BIN) + " verify '" + folder +
                          "' --format json --max-states 2000000 --no-warnings --allow-empty " + extraFlags +
                          " 2>/dev/null";
  FolderRun r;
  const auto run = rc::testing::runShell(cmd);
  r.status = run.status;
  r.out = run.output;
  return r;
}

TEST(VerifyOracle, EveryCorpusAssertionHoldsOrIsAKnownDisagreement) {
  const fs::path root = rc::testing::corpusDir() / "robochart-tests";
  if (!fs::is_directory(root)) GTEST_SKIP() << "corpus not found at " << root;
  std::vector<std::string> problems;
  auto listed = readKnownDisagreements(problems);
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory() && !kSkippedFolders.count(entry.path().filename().string())) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());

  std::string table = "folder                          assertion              semantics verdict      states     seconds  note\n";
  std::map<std::string, int> counts;
  for (const auto& folderPath : folders) {
    const std::string folder = folderPath.filename().string();
    const FolderRun run = verifyFolder(folderPath.string());
    auto report = nlohmann::json::parse(run.out, nullptr, false);
    if (report.is_discarded() || !report.contains("assertions") || run.status == 2 || run.status > 3) {
      problems.push_back(folder + ": verify exited " + std::to_string(run.status) + " without a report:\n" +
                         run.out.substr(0, 2000));
      continue;
    }
    const auto part2 = part2Assertions(folderPath.string());
    for (const auto& a : report["assertions"]) {
      const std::string name = a["name"], verdict = a["verdict"], file = a["file"];
      const bool isPart2 = part2.count({file, name}) || name.find('#') != std::string::npos;
      const bool agrees = verdict == "holds" || (verdict == "unsupported" && isPart2);
      ++counts[verdict];
      std::string note;
      auto it = listed.find({folder, name});
      if (it != listed.end()) {
        it->second.seen = true;
        if (agrees) {
          problems.push_back(folder + " " + name + ": listed in known-disagreements.tsv but now " + verdict +
                             ", as expected: remove the row");
          note = "LISTED BUT AGREES";
        } else if (it->second.verdict != verdict) {
          problems.push_back(folder + " " + name + ": listed as " + it->second.verdict + " but is now " + verdict +
                             ": update the row");
          note = "LISTED AS " + it->second.verdict;
        } else {
          note = "known: " + it->second.reason;
        }
      } else if (!agrees) {
        problems.push_back(folder + " " + name + " (" + file + ":" + std::to_string(a["line"].get<int>()) +
                           "): expected holds, got " + verdict +
                           (a["message"].get<std::string>().empty() ? "" : " — " + a["message"].get<std::string>()));
        note = "DISAGREES" + (a["message"].get<std::string>().empty() ? "" : ": " + a["message"].get<std::string>());
      } else if (verdict == "unsupported") {
        note = "part 2";
      }
      char line[256];
      std::snprintf(line, sizeof line, "%-31s %-22s %-9s %-11s %10llu %8.2f  ", folder.c_str(), name.c_str(),
                    a["semantics"].get<std::string>().c_str(), verdict.c_str(),
                    static_cast<unsigned long long>(a["states"].get<std::uint64_t>()), a["seconds"].get<double>());
      table += line + note.substr(0, 160) + "\n";
    }
  }
  for (const auto& [key, row] : listed)
    if (!row.seen)
      problems.push_back(key.first + " " + key.second + ": listed in known-disagreements.tsv but not in the corpus report");
  std::printf("%s\n", table.c_str());
  std::printf("verdicts:");
  for (const auto& [verdict, n] : counts) std::printf(" %s %d", verdict.c_str(), n);
  std::printf("\n");
  std::string all;
  for (const auto& p : problems) all += "  " + p + "\n";
  EXPECT_TRUE(problems.empty()) << problems.size() << " problem(s):\n" << all;
}

// The reductions keep verdicts (issue 17): every corpus folder and example, verified with and
// without them, gives the same verdict for every assertion and semantics, and the same visible
// trace for every counter-example (the reduced search skips internal steps only).
// The folders verified two ways by the comparisons below: robochart-tests' folders (without
// the skipped ones) and the examples, sorted.
std::vector<fs::path> comparedFolders(const fs::path& root) {
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory() && !kSkippedFolders.count(entry.path().filename().string())) folders.push_back(entry.path());
  for (const auto& entry : fs::directory_iterator(fs::path(RC_SOURCE_DIR) / "examples"))
    if (entry.is_directory()) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  return folders;
}

TEST(VerifyOracle, ReductionsKeepEveryVerdictAndCounterExample) {
  const fs::path root = rc::testing::corpusDir() / "robochart-tests";
  if (!fs::is_directory(root)) GTEST_SKIP() << "corpus not found at " << root;
  const std::vector<fs::path> folders = comparedFolders(root);
  // (file, assertion, semantics) → "verdict trace".
  auto outcomes = [](const FolderRun& run) {
    std::map<std::string, std::string> out;
    auto report = nlohmann::json::parse(run.out, nullptr, false);
    if (report.is_discarded() || !report.contains("assertions")) return out;
    for (const auto& a : report["assertions"]) {
      const std::string key = a["file"].get<std::string>() + " " + a["name"].get<std::string>();
      for (const auto& r : a["results"]) out[key + " " + r["semantics"].get<std::string>()] = r["verdict"];
      if (!a["counterexample"].is_null()) out[key + " trace"] = a["counterexample"]["trace"].dump();
    }
    return out;
  };
  std::vector<std::string> problems;
  std::size_t compared = 0, smaller = 0;
  for (const auto& folder : folders) {
    const FolderRun reduced = verifyFolder(folder.string());
    const FolderRun full = verifyFolder(folder.string(), "--no-reduction");
    const auto a = outcomes(reduced), b = outcomes(full);
    if (a != b) {
      for (const auto& [key, value] : b) {
        auto it = a.find(key);
        if (it == a.end() || it->second != value)
          problems.push_back(key + ": without reductions " + value + ", with them " + (it == a.end() ? "missing" : it->second));
      }
    }
    compared += b.size();
    auto ra = nlohmann::json::parse(reduced.out, nullptr, false), rb = nlohmann::json::parse(full.out, nullptr, false);
    if (!ra.is_discarded() && !rb.is_discarded() && ra.contains("assertions") && rb.contains("assertions"))
      for (std::size_t k = 0; k < ra["assertions"].size() && k < rb["assertions"].size(); ++k)
        if (ra["assertions"][k]["states"].get<std::uint64_t>() < rb["assertions"][k]["states"].get<std::uint64_t>()) ++smaller;
  }
  std::printf("compared %zu outcomes; %zu assertions searched fewer states with the reductions\n", compared, smaller);
  EXPECT_GT(compared, 200u);
  std::string all;
  for (const auto& p : problems) all += "  " + p + "\n";
  EXPECT_TRUE(problems.empty()) << problems.size() << " difference(s):\n" << all;
}

// A compact visited set (--compact-states) stores the same states differently: every verdict,
// state count and counter-example must be what the plain store gives, on every folder.
TEST(VerifyOracle, CompactStatesKeepEveryResult) {
  const fs::path root = rc::testing::corpusDir() / "robochart-tests";
  if (!fs::is_directory(root)) GTEST_SKIP() << "corpus not found at " << root;
  const std::vector<fs::path> folders = comparedFolders(root);
  // (file, assertion) → its results without the times.
  auto outcomes = [](const FolderRun& run) {
    std::map<std::string, std::string> out;
    auto report = nlohmann::json::parse(run.out, nullptr, false);
    if (report.is_discarded() || !report.contains("assertions")) return out;
    for (auto a : report["assertions"]) {
      const std::string key = a["file"].get<std::string>() + " " + a["name"].get<std::string>();
      a.erase("seconds");
      for (auto& r : a["results"]) r.erase("seconds");
      out[key] = a.dump();
    }
    return out;
  };
  std::vector<std::string> problems;
  std::size_t compared = 0;
  for (const auto& folder : folders) {
    const auto plain = outcomes(verifyFolder(folder.string()));
    const auto compact = outcomes(verifyFolder(folder.string(), "--compact-states"));
    for (const auto& [key, value] : plain) {
      auto it = compact.find(key);
      if (it == compact.end() || it->second != value)
        problems.push_back(key + ":\n    plain   " + value + "\n    compact " + (it == compact.end() ? "missing" : it->second));
    }
    compared += plain.size();
  }
  EXPECT_GT(compared, 200u);
  std::string all;
  for (const auto& p : problems) all += "  " + p + "\n";
  EXPECT_TRUE(problems.empty()) << problems.size() << " difference(s):\n" << all;
}

}  // namespace
