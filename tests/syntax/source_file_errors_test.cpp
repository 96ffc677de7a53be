// A model path that cannot be read says why (issue 18, item 17): a link loop is a loop, a path
// through a file is that, not "no such file", which sends the user looking for a typo.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "syntax/source.h"

namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("rc-source-errors-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

std::string errorOf(const fs::path& p) {
  rc::SourceManager sm;
  std::string error;
  EXPECT_EQ(sm.addFile(p.string(), &error), rc::kNoFile) << p;
  return error;
}

TEST(SourceFileErrors, EachReasonIsNamed) {
  Scratch s;
  fs::create_symlink("b.rct", s.dir / "a.rct");
  fs::create_symlink("a.rct", s.dir / "b.rct");
  std::ofstream(s.dir / "file.rct") << "package P\n";
  EXPECT_EQ(errorOf(s.dir / "a.rct"), "symbolic link loop (a link that leads back to itself)");
  EXPECT_EQ(errorOf(s.dir / "file.rct/m.rct"), "no such file or folder (a part of the path is a file, not a folder)");
  EXPECT_EQ(errorOf(s.dir / "missing.rct"), "no such file or folder");
  EXPECT_EQ(errorOf(s.dir), "is a folder, not a file");
}

TEST(SourceFileErrors, AFileInAnUnreadableFolderIsAPermissionProblem) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop root (the hostile suite checks this as nobody)";
  Scratch s;
  fs::create_directories(s.dir / "locked");
  std::ofstream(s.dir / "locked/m.rct") << "package P\n";
  fs::permissions(s.dir / "locked", fs::perms::none);
  const std::string error = errorOf(s.dir / "locked/m.rct");
  fs::permissions(s.dir / "locked", fs::perms::owner_all);
  EXPECT_EQ(error, "cannot be read (permission denied on a folder of its path)");
}

}  // namespace
