// Every project of the corpus that RoboTool accepts checks with zero errors here too: each test
// directory of robochart-tests/ (except the negative robochart-fail/ and the RoboSim halves in
// robosim/), each rc2rs-examples/* and the two case studies' RoboChart/ folders. The robosim/
// folders only need to parse (decisions.md §1).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sema/driver.h"
#include "syntax/diagnostics.h"

namespace {

namespace fs = std::filesystem;

fs::path corpus() { return fs::path(RC_CORPUS_DIR); }

std::vector<fs::path> subfolders(const fs::path& p) {
  std::vector<fs::path> out;
  if (!fs::is_directory(p)) return out;
  for (const auto& e : fs::directory_iterator(p))
    if (e.is_directory()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> acceptedProjects() {
  std::vector<fs::path> out;
  for (const auto& d : subfolders(corpus() / "robochart-tests")) {
    std::string n = d.filename().string();
    if (n != "robochart-fail" && n != "robosim") out.push_back(d);
  }
  for (const auto& d : subfolders(corpus() / "rc2rs-examples")) out.push_back(d);
  out.push_back(corpus() / "laptop-refurbishing-case-study" / "RoboChart");
  out.push_back(corpus() / "navigation-case-study" / "RoboChart");
  return out;
}

std::string rendered(const rc::sema::Project& p, bool errorsOnly) {
  std::string s;
  for (const auto& d : p.diags.all())
    if (!errorsOnly || d.severity == rc::Severity::Error) s += rc::renderText(p.sources, d) + "\n";
  return s;
}

TEST(CorpusAccept, EveryAcceptedProjectChecksWithoutErrors) {
  if (!fs::is_directory(corpus())) GTEST_SKIP() << "corpus not found at " << corpus();
  auto projects = acceptedProjects();
  ASSERT_GT(projects.size(), 50u);
  for (const auto& dir : projects) {
    SCOPED_TRACE(dir.string());
    ASSERT_TRUE(fs::is_directory(dir)) << dir << " is missing";
    auto p = rc::sema::checkPaths({dir.string()});
    EXPECT_TRUE(p->ioErrors.empty());
    EXPECT_EQ(p->diags.errorCount(), 0u) << rendered(*p, true);
    // Something was loaded: user files plus the five standard packages.
    EXPECT_GT(p->model.files.size(), p->model.builtinFiles.size());
  }
}

TEST(CorpusAccept, RoboSimHalvesParse) {
  if (!fs::is_directory(corpus())) GTEST_SKIP() << "corpus not found at " << corpus();
  auto dirs = subfolders(corpus() / "robochart-tests" / "robosim");
  ASSERT_FALSE(dirs.empty());
  for (const auto& dir : dirs) {
    SCOPED_TRACE(dir.string());
    auto p = rc::sema::checkPaths({dir.string()});
    for (const auto& d : p->diags.all()) {
      bool parseError = d.severity == rc::Severity::Error && (d.code.rfind("P", 0) == 0 || d.code.rfind("LEX", 0) == 0);
      EXPECT_FALSE(parseError) << rc::renderText(p->sources, d);
    }
  }
}

// The negative tests of robochart-fail/ are rejected with the expected rule (EXPECTED-FAILURES.tsv).
TEST(CorpusAccept, NegativeTestsAreRejected) {
  if (!fs::is_directory(corpus())) GTEST_SKIP() << "corpus not found at " << corpus();
  struct Case {
    const char* dir;
    const char* code;
    const char* message;
  };
  const Case cases[] = {
      {"opcall-scope-fail", "L3", "Couldn't resolve reference to OperationSig 'op'"},
      {"transitionsOutsideNodeContainer", "L1", "Couldn't resolve reference to Node 'S3'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.dir);
    auto p = rc::sema::checkPaths({(corpus() / "robochart-tests" / "robochart-fail" / c.dir).string()});
    bool found = false;
    for (const auto& d : p->diags.all())
      if (d.code == c.code && d.message.find(c.message) != std::string::npos) found = true;
    EXPECT_TRUE(found) << rendered(*p, false);
  }
  for (const auto& dir : subfolders(corpus() / "robochart-tests" / "robochart-fail")) {
    SCOPED_TRACE(dir.string());
    EXPECT_GT(rc::sema::checkPaths({dir.string()})->diags.errorCount(), 0u);
  }
}

}  // namespace
