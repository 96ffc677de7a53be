// `include "file"` in csp blocks (csp/includes.h): read relative to the including file, only
// inside the given folders, with cycles, absolute paths and devices refused, and RoboTool's
// generated definitions skipped with a warning.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "csp/includes.h"
#include "csp/parser.h"

namespace fs = std::filesystem;

namespace {

class Includes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rc-includes-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "project" / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const fs::path& rel, const std::string& text) { std::ofstream(dir_ / rel) << text; }

  // Parses `text` as the file project/main.csp and expands its includes inside project/.
  rc::csp::Script expand(const std::string& text) {
    write("project/main.csp", text);
    std::string why;
    const rc::FileId id = sources_.addFile((dir_ / "project/main.csp").string(), &why);
    EXPECT_NE(id, rc::kNoFile) << why;
    rc::csp::Script script = rc::csp::parseScript(id, sources_.text(id), 0, diags_);
    rc::csp::IncludeOptions options;
    options.sources = &sources_;
    options.folders = {dir_ / "project"};
    rc::csp::expandIncludes(script, id, options, diags_);
    return script;
  }

  std::vector<std::string> names(const rc::csp::Script& s) {
    std::vector<std::string> out;
    for (const auto& d : s.decls) out.push_back(d.name);
    return out;
  }
  std::string messages(rc::Severity severity) {
    std::string out;
    for (const auto& d : diags_.all())
      if (d.severity == severity) out += d.message + "\n";
    return out;
  }

  fs::path dir_;
  rc::SourceManager sources_;
  rc::DiagnosticEngine diags_;
};

TEST_F(Includes, TheIncludedDeclarationsTakeTheIncludesPlace) {
  write("project/sub/a.csp", "A = 1\ninclude \"b.csp\"\n");
  write("project/sub/b.csp", "B = 2\n");
  auto script = expand("First = 0\ninclude \"sub/a.csp\"\nLast = 3\n");
  EXPECT_EQ(names(script), (std::vector<std::string>{"First", "A", "B", "Last"}));
  EXPECT_FALSE(diags_.hasErrors()) << messages(rc::Severity::Error);
}

TEST_F(Includes, AbsolutePathsAreRefused) {
  auto script = expand("include \"/etc/hostname\"\n");
  EXPECT_NE(messages(rc::Severity::Error).find("absolute paths are not read"), std::string::npos);
  EXPECT_TRUE(script.decls.empty());
}

TEST_F(Includes, FilesOutsideTheFoldersAreRefused) {
  write("outside.csp", "X = 1\n");
  auto script = expand("include \"../outside.csp\"\n");
  EXPECT_NE(messages(rc::Severity::Error).find("outside the project's folders"), std::string::npos);
  EXPECT_TRUE(script.decls.empty());
}

TEST_F(Includes, ACycleIsAnError) {
  write("project/a.csp", "include \"b.csp\"\n");
  write("project/b.csp", "include \"a.csp\"\n");
  expand("include \"a.csp\"\n");
  EXPECT_NE(messages(rc::Severity::Error).find("a cycle of includes"), std::string::npos);
}

TEST_F(Includes, AFileIncludingItselfIsACycle) {
  expand("include \"main.csp\"\n");
  EXPECT_NE(messages(rc::Severity::Error).find("a cycle of includes"), std::string::npos);
}

TEST_F(Includes, AMissingFileIsAnError) {
  expand("include \"nothere.csp\"\n");
  EXPECT_NE(messages(rc::Severity::Error).find("no such file"), std::string::npos);
}

TEST_F(Includes, DevicesAreNotRead) {
  fs::create_symlink("/dev/zero", dir_ / "project" / "zero.csp");
  expand("include \"zero.csp\"\n");
  // /dev/zero is outside the project once the link is resolved; either refusal is right.
  EXPECT_TRUE(diags_.hasErrors());
}

TEST_F(Includes, RoboToolsGeneratedDefinitionsAreSkippedWithAWarning) {
  auto script = expand("include \"defs/Chemical_defs.csp\"\nP = 1\n");
  EXPECT_FALSE(diags_.hasErrors()) << messages(rc::Severity::Error);
  EXPECT_NE(messages(rc::Severity::Warning).find("RoboTool generates"), std::string::npos);
  EXPECT_EQ(names(script), (std::vector<std::string>{"P"}));
}

TEST_F(Includes, IncludesInsideTimedSectionsAreRead) {
  write("project/t.csp", "T = 1\n");
  auto script = expand("Timed(et) {\ninclude \"t.csp\"\n}\n");
  ASSERT_EQ(script.decls.size(), 1u);
  ASSERT_EQ(script.decls[0].nested.size(), 1u);
  EXPECT_EQ(script.decls[0].nested[0].name, "T");
}

}  // namespace
