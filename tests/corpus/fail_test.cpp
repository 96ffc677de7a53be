// The negative corpus tests (robochart-tests/robochart-fail/): each folder, checked as a project,
// has an error with the expected code stating the expected facts (EXPECTED-FAILURES.tsv). And
// the other corpus projects get no error from the well-formedness rules (no false positives).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "corpus/corpus_files.h"
#include "sema/driver.h"

namespace rc::testing {
namespace {

namespace fs = std::filesystem;

struct Expected {
  std::string file;                    // relative to the corpus
  std::set<std::string> codes;         // any of these ("L1/T1" → {L1, T1})
  std::vector<std::string> facts;      // fragments the message must contain
};

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, '\t')) out.push_back(cell);
  return out;
}

// The facts of one row: the whole expected message where it is one literally, otherwise the
// names it must mention.
std::vector<std::string> factsOf(const std::string& rule, const std::string& text) {
  if (rule == "L1/T1") return {"S3"};
  if (rule == "L3") return {"Couldn't resolve reference to OperationSig 'op'"};
  return {text};
}

std::vector<Expected> expectedFailures() {
  std::vector<Expected> out;
  std::ifstream in(corpusDir() / "EXPECTED-FAILURES.tsv");
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    auto cells = splitTabs(line);
    if (cells.size() < 3) continue;
    Expected e{cells[0], {}, factsOf(cells[1], cells[2])};
    std::stringstream codes(cells[1]);
    std::string code;
    while (std::getline(codes, code, '/')) e.codes.insert(code);
    out.push_back(e);
  }
  return out;
}

std::string render(const sema::Project& p) {
  std::string out;
  for (const auto& d : p.diags.all()) out += renderText(p.sources, d) + "\n";
  for (const auto& e : p.ioErrors) out += e + "\n";
  return out;
}

TEST(CorpusFail, EveryNegativeModelIsRejectedWithTheExpectedError) {
  if (!haveCorpus()) {
    GTEST_SKIP() << "corpus not found at " << corpusDir();
  }
  auto rows = expectedFailures();
  ASSERT_FALSE(rows.empty()) << "EXPECTED-FAILURES.tsv is empty or missing";
  for (const auto& row : rows) {
    fs::path folder = (corpusDir() / row.file).parent_path();
    auto p = sema::checkPaths({folder.string()});
    bool found = false;
    for (const auto& d : p->diags.all()) {
      if (d.severity != Severity::Error || !row.codes.count(d.code)) continue;
      bool all = true;
      for (const auto& f : row.facts) all = all && d.message.find(f) != std::string::npos;
      found = found || all;
    }
    EXPECT_TRUE(found) << row.file << ": no error with code " << *row.codes.begin() << " stating \""
                       << row.facts.front() << "\"; got:\n"
                       << render(*p);
  }
}

TEST(CorpusFail, EveryNegativeFolderIsListed) {
  if (!haveCorpus()) {
    GTEST_SKIP() << "corpus not found at " << corpusDir();
  }
  std::set<std::string> listed;
  for (const auto& row : expectedFailures()) listed.insert(fs::path(row.file).parent_path().filename().string());
  for (const auto& entry : fs::directory_iterator(corpusDir() / "robochart-tests" / "robochart-fail"))
    if (entry.is_directory()) {
      EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path();
    }
}

// The codes of the well-formedness rules (sections B–E and I of wellformedness.md).
const std::set<std::string>& ruleCodes() {
  static const std::set<std::string> codes = {
      "S2", "STM3", "STM4", "IJ1", "IJ2", "J1", "J2", "J3", "T1", "T2", "FS1", "FS2", "FS3",
      "PJ1", "PJ2", "PJ3", "PT1", "PT2", "TT1", "TE1", "TE2", "TE3", "TE4", "TE5", "TS1",
      "TimedCondition", "I1", "I2", "RP1", "RP2", "RP3", "C1", "C2", "C3", "C4", "C6", "C8", "C9",
      "C10", "C11", "STM1", "STM6", "STM7", "STM8", "STM9", "STM10", "O1", "Assign", "M1", "M2",
      "M3", "Cn1", "Cn2", "Cn3", "Cn4", "Cn5", "Cn6", "Cn7", "Cn8", "Cn9", "Cn10", "Cn11",
      "CnType", "AssertConstType", "AssertConstUnset"};
  return codes;
}

// Every folder holding `.rct` files is one project, except the negative tests and RoboSim's.
std::vector<fs::path> validProjects() {
  std::set<fs::path> dirs;
  for (const auto& f : corpusFiles({".rct"})) {
    std::string s = f.string();
    if (s.find("/robosim/") != std::string::npos || s.find("/robochart-fail/") != std::string::npos)
      continue;
    dirs.insert(f.parent_path());
  }
  return {dirs.begin(), dirs.end()};
}

TEST(CorpusFail, ValidModelsGetNoRuleErrors) {
  if (!haveCorpus()) {
    GTEST_SKIP() << "corpus not found at " << corpusDir();
  }
  auto projects = validProjects();
  ASSERT_FALSE(projects.empty());
  for (const auto& dir : projects) {
    auto p = sema::checkPaths({dir.string()});
    std::string bad;
    for (const auto& d : p->diags.all())
      if (d.severity == Severity::Error && ruleCodes().count(d.code)) bad += renderText(p->sources, d) + "\n";
    EXPECT_TRUE(bad.empty()) << dir << ": well-formedness errors on a valid model:\n" << bad;
  }
}

}  // namespace
}  // namespace rc::testing
