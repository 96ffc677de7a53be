// The hostile-input suite (issue 18): every command on every pathological project of
// hostile_models.cpp, each in a child process under a memory and a time limit, and every outcome
// a clean diagnostic or verdict (clean_outcome.cpp). HostileShort runs the cases at sizes that
// still cross the tool's limits in the default run; HostileLong at the sizes, in the
// `hostile_long` ctest (label `long`) only.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "hostile/clean_outcome.h"
#include "hostile/command_matrix.h"
#include "hostile/hostile_models.h"
#include "hostile/limited_child.h"

namespace {

namespace fs = std::filesystem;
using namespace rc::hostile;

// The folder of one case, removed at the end (permissions restored first: chmod 000 parts).
struct CaseFolder {
  CaseFolders folders;
  explicit CaseFolder(const std::string& name)
      : folders(fs::temp_directory_path() / ("rc-hostile-" + std::to_string(::getpid()) + "-" + name)) {
    clear();
  }
  ~CaseFolder() { clear(); }
  void clear() {
    std::error_code ec;
    if (fs::exists(folders.root, ec))
      for (auto it = fs::recursive_directory_iterator(folders.root, fs::directory_options::skip_permission_denied, ec);
           it != fs::recursive_directory_iterator(); it.increment(ec))
        fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::permissions(folders.root, fs::perms::owner_all, fs::perm_options::add, ec);
    // Once more: folders that were 000 are listed only now.
    for (auto it = fs::recursive_directory_iterator(folders.root, ec); it != fs::recursive_directory_iterator();
         it.increment(ec))
      fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(folders.root, ec);
  }
};

void writeProject(const HostileCase& c, const CaseFolders& f) {
  fs::create_directories(f.project);
  for (const auto& [name, text] : c.files) {
    fs::create_directories((f.project / name).parent_path());
    std::ofstream(f.project / name, std::ios::binary) << text;
  }
}

// Gives the case folder to the user nobody, so that commands run as nobody can write outputs.
void giveToNobody(const fs::path& root) {
  ::chown(root.c_str(), 65534, 65534);
  for (auto& e : fs::recursive_directory_iterator(root)) ::lchown(e.path().c_str(), 65534, 65534);
}

// Runs every command on `c` and fails with every unclean outcome at once.
void runEveryCommand(const HostileCase& c, double secondsPerRun) {
  CaseFolder folder(c.name);
  const CaseFolders& f = folder.folders;
  writeProject(c, f);
  auto runs = everyCommand(c, f, RC_ROBOCHART_BIN);
  if (c.asNobody) {
    if (::access(RC_ROBOCHART_BIN, X_OK) != 0) GTEST_SKIP() << "cannot run " << RC_ROBOCHART_BIN;
    giveToNobody(f.root);
  }
  if (c.prepare) c.prepare(f.project);
  if (!c.unreadable.empty()) {
    // The unreadable parts must be unreadable to the user the commands run as (root reads past
    // chmod 000: then the commands run as nobody, if this process may become nobody).
    ChildLimits probe;
    probe.asNobody = c.asNobody;
    auto o = runLimited({"/bin/sh", "-c", "cat \"$0\" >/dev/null 2>&1", (f.project / c.unreadable).string()}, "",
                        f.root, probe);
    if (!o.started || !o.exited || o.status == 0)
      GTEST_SKIP() << "cannot make a file unreadable to the user the commands run as (root, and no way to run as "
                      "nobody): this case needs a non-root user";
  }

  ChildLimits limits;
  limits.wallSeconds = secondsPerRun;
  limits.asNobody = c.asNobody;
  const std::vector<std::string> env = {"ROBOCHART_CACHE=" + (f.root / "cache").string()};
  std::string problems;
  double slowest = 0;
  std::string slowestLabel;
  for (const auto& inv : runs) {
    auto o = runLimited(inv.argv, inv.stdinPath, f.root, limits, env);
    problems += problemWith(inv, o);
    for (const auto& text : c.forbidden)
      if (o.out.find(text) != std::string::npos || o.err.find(text) != std::string::npos)
        problems += inv.label + " printed '" + text + "':\n  " + o.err.substr(0, 600) + "\n";
    if (std::getenv("RC_HOSTILE_VERBOSE")) {
      const std::string& said = o.err.empty() ? o.out : o.err;
      std::printf("  %-24s exit %d %5.2f s  %s\n", inv.label.c_str(), o.status, o.seconds,
                  said.substr(0, std::min<size_t>(said.find('\n'), 160)).c_str());
    }
    if (o.seconds > slowest) slowest = o.seconds, slowestLabel = inv.label;
  }
  std::printf("[ info ] %s: %zu commands, slowest %s %.2f s\n", c.name.c_str(), runs.size(), slowestLabel.c_str(),
              slowest);
  EXPECT_TRUE(problems.empty()) << c.name << ":\n" << problems;
}

std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  for (const auto& c : hostileCases(false)) names.push_back(c.name);
  return names;
}

HostileCase caseNamed(const std::string& name, bool full) {
  for (auto& c : hostileCases(full))
    if (c.name == name) return c;
  ADD_FAILURE() << "no case " << name;
  return {};
}

// Seconds a run may take: generous on a loaded machine, more under the sanitizers' slowdown.
double timeLimit(double seconds) { return builtWithAddressSanitizer() ? seconds * 6 : seconds; }

class HostileShort : public ::testing::TestWithParam<std::string> {};
class HostileLong : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileShort, EveryCommandEndsCleanly) { runEveryCommand(caseNamed(GetParam(), false), timeLimit(60)); }

// Instantiated only in the ctest hostile_long (RC_HOSTILE_LONG set), so the default run does not
// list a skipped test per case.
TEST_P(HostileLong, EveryCommandEndsCleanly) { runEveryCommand(caseNamed(GetParam(), true), timeLimit(300)); }

std::string paramName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Cases, HostileShort, ::testing::ValuesIn(caseNames()), paramName);
INSTANTIATE_TEST_SUITE_P(Cases, HostileLong,
                         ::testing::ValuesIn(std::getenv("RC_HOSTILE_LONG") ? caseNames() : std::vector<std::string>{}),
                         paramName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(HostileLong);

}  // namespace
