// issue 18 (11): `generate -o DIR` writes only files it wrote before (DIR/.robochart-generated),
// never through a symbolic link, never into `/` or the home folder, and not into a folder of
// someone else's files unless --force.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_test_support.h"

namespace fs = std::filesystem;

namespace {

using namespace rc::testing;

const Files kModule{{"m.rct",
                     "interface I { event e }\n"
                     "stm S { uses I initial i state A { } transition t { from i to A } transition u { from A to A trigger e } }\n"
                     "controller C { uses I sref s = S connection C on e to s on e }\n"
                     "robotic platform P { uses I }\nmodule M { rref p = P cref c = C connection p on e to c on e ( _async ) }\n"}};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

CommandResult generate(const TempProject& p, const fs::path& out, const std::string& extra = "") {
  return runRobochart("generate " + (p.dir / "m.rct").string() + " --module M -o '" + out.string() + "' " + extra);
}

TEST(GenerateOutput, RegeneratingIntoItsOwnFolderWorksAndKeepsTheUsersOtherFiles) {
  TempProject p(kModule);
  const fs::path out = p.dir / "gen";
  auto first = generate(p, out);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_TRUE(fs::exists(out / ".robochart-generated"));
  EXPECT_NE(read(out / ".robochart-generated").find("CMakeLists.txt"), std::string::npos);
  std::ofstream(out / "notes.txt") << "mine";
  auto second = generate(p, out);
  EXPECT_EQ(second.status, 0) << second.output;
  EXPECT_EQ(read(out / "notes.txt"), "mine");
}

TEST(GenerateOutput, AFolderOfSomeoneElsesFilesIsRefusedUnlessForced) {
  TempProject p(kModule);
  const fs::path out = p.dir / "mine";
  fs::create_directories(out);
  std::ofstream(out / "README.md") << "my own readme";
  auto refused = generate(p, out);
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  EXPECT_EQ(read(out / "README.md"), "my own readme");
  EXPECT_FALSE(fs::exists(out / "CMakeLists.txt"));
  auto forced = generate(p, out, "--force");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_TRUE(fs::exists(out / "CMakeLists.txt"));
}

TEST(GenerateOutput, AFileItDidNotWriteIsNotOverwritten) {
  TempProject p(kModule);
  const fs::path out = p.dir / "gen";
  ASSERT_EQ(generate(p, out).status, 0);
  // The manifest no longer lists README.md: a README the user put there is theirs.
  std::string manifest = read(out / ".robochart-generated");
  manifest.erase(manifest.find("README.md\n"), std::string("README.md\n").size());
  std::ofstream(out / ".robochart-generated") << manifest;
  std::ofstream(out / "README.md") << "my own readme";
  auto r = generate(p, out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("README.md"), std::string::npos) << r.output;
  EXPECT_EQ(read(out / "README.md"), "my own readme");
}

TEST(GenerateOutput, NothingIsWrittenThroughASymbolicLink) {
  TempProject p(kModule);
  const fs::path out = p.dir / "gen", elsewhere = p.dir / "elsewhere";
  ASSERT_EQ(generate(p, out).status, 0);
  fs::create_directories(elsewhere);
  fs::remove_all(out / "generated");
  fs::create_directory_symlink(elsewhere, out / "generated");
  auto r = generate(p, out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("symbolic link"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(elsewhere));
}

TEST(GenerateOutput, TheRootAndHomeFoldersAreRefused) {
  TempProject p(kModule);
  auto root = generate(p, "/");
  EXPECT_EQ(root.status, 2) << root.output;
  EXPECT_NE(root.output.find("root folder"), std::string::npos) << root.output;
  const fs::path home = p.dir / "home";
  fs::create_directories(home);
  auto r = runShell("HOME='" + home.string() + "' " + std::string(RC_ROBOCHART_BIN) + " generate " +
                    (p.dir / "m.rct").string() + " --module M -o '" + home.string() + "' --force 2>&1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("home folder"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(home));
}

}  // namespace
