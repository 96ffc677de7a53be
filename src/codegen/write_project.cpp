// Writing a generated project safely (docs/generate.md, "The output folder"): generated files
// are rewritten (only when their text changed, so a rebuild recompiles nothing that did not
// change), the user's files only when absent. generate writes only files it wrote before (the
// manifest DIR/.robochart-generated lists them), never through a symbolic link, atomically, and
// never into `/`, the home folder or a folder of someone else's files unless forced.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "codegen/codegen.h"
#include "syntax/atomic_write.h"

namespace rc::codegen {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifest = ".robochart-generated";

std::set<std::string> readManifest(const fs::path& dir) {
  std::set<std::string> out;
  std::ifstream in(dir / kManifest);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out.insert(line);
  return out;
}

std::string manifestText(const std::set<std::string>& files) {
  std::string out =
      "# Files robochart generate wrote in this folder; it rewrites only these (docs/generate.md).\n";
  for (const auto& f : files) out += f + "\n";
  return out;
}

// The first symbolic link on the way from `dir` (exclusive) to `path`, or empty.
fs::path linkBelow(const fs::path& dir, const fs::path& relative) {
  fs::path at = dir;
  for (const auto& part : relative) {
    at /= part;
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(at, ec))) return at;
  }
  return {};
}

bool isForbiddenFolder(const fs::path& dir, std::string& why) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (canonical == canonical.root_path()) {
    why = "is the root folder";
    return true;
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    if (canonical == fs::weakly_canonical(fs::path(home), ec)) {
      why = "is your home folder";
      return true;
    }
  }
  return false;
}

}  // namespace

bool writeProject(const GeneratedProject& project, const std::string& dirName, const WriteOptions& options,
                  std::vector<std::string>& written, std::vector<std::string>& kept, std::vector<std::string>& errors) {
  const fs::path dir(dirName);
  std::string why;
  if (isForbiddenFolder(dir, why)) {
    errors.push_back(dirName + " " + why + ": generate into a folder of its own (e.g. -o gen)");
    return false;
  }
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    errors.push_back(dirName + ": is a file, not a folder: give a folder for the generated project");
    return false;
  }
  // The output folder first: when it cannot be made, that is the one error to report (not one
  // per file under it).
  fs::create_directories(dir, ec);
  if (ec) {
    errors.push_back(dirName + ": cannot create the folder: " + ec.message() +
                     " (check the path and that you may write there)");
    return false;
  }
  const bool hasManifest = fs::exists(dir / kManifest, ec);
  const std::set<std::string> previous = readManifest(dir);
  if (!hasManifest && !options.force && fs::directory_iterator(dir, ec) != fs::directory_iterator()) {
    errors.push_back(dirName + ": holds files that robochart did not generate (it has no " + kManifest +
                     "): choose an empty or new folder, or give --force to write into it");
    return false;
  }
  // Every file that would overwrite someone else's file, or be written through a link, is
  // refused before anything is written.
  for (const GeneratedFile& f : project.files) {
    const fs::path relative = fs::path(f.path).lexically_normal();
    // The user's platform code may live in a folder of its own (--platform): written once,
    // when absent, and never overwritten.
    if (relative.is_absolute() && f.writeOnce) continue;
    if (relative.is_absolute() || (!relative.empty() && *relative.begin() == "..")) {
      errors.push_back(f.path + ": a generated file outside the output folder (internal error)");
      continue;
    }
    if (const fs::path link = linkBelow(dir, relative); !link.empty()) {
      errors.push_back(link.string() + ": is a symbolic link; generate does not write through links (remove it)");
      continue;
    }
    const fs::path path = dir / relative;
    if (!f.writeOnce && fs::exists(path, ec) && !previous.count(relative.generic_string()) && !options.force)
      errors.push_back(path.string() + ": exists and was not written by generate; move it away or give --force");
  }
  if (!errors.empty()) return false;

  std::set<std::string> manifest = previous;
  std::set<fs::path> failedFolders;
  for (const GeneratedFile& f : project.files) {
    const fs::path relative = fs::path(f.path).lexically_normal();
    const bool outside = relative.is_absolute();  // a writeOnce file of --platform DIR
    const fs::path path = outside ? relative : dir / relative;
    fs::create_directories(path.parent_path(), ec);
    if (ec) {
      if (failedFolders.insert(path.parent_path()).second)
        errors.push_back(path.parent_path().string() + ": cannot create the folder: " + ec.message());
      continue;
    }
    const bool exists = fs::exists(path, ec);
    if (f.writeOnce && exists) {
      kept.push_back(path.string());
      continue;
    }
    if (!outside) manifest.insert(relative.generic_string());
    if (exists) {
      std::ifstream in(path, std::ios::binary);
      std::stringstream old;
      old << in.rdbuf();
      if (old.str() == f.text) continue;
    }
    std::string error;
    if (!writeFileAtomically(path.string(), f.text, &error)) {
      errors.push_back(path.string() + ": " + error);
      continue;
    }
    written.push_back(path.string());
  }
  std::string error;
  if (manifest != previous || !hasManifest)
    if (!writeFileAtomically((dir / kManifest).string(), manifestText(manifest), &error))
      errors.push_back((dir / kManifest).string() + ": " + error);
  return errors.empty();
}

}  // namespace rc::codegen
