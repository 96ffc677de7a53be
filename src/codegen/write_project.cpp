// Writing a generated project: generated files are rewritten (only when their text changed,
// so a rebuild recompiles nothing that did not change), the user's files only when absent.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "codegen/codegen.h"

namespace rc::codegen {

namespace fs = std::filesystem;

bool writeProject(const GeneratedProject& project, const std::string& dir, std::vector<std::string>& written,
                  std::vector<std::string>& kept, std::vector<std::string>& errors) {
  // The output folder first: when it cannot be made, that is the one error to report (not one
  // per file under it).
  std::error_code made;
  fs::create_directories(dir, made);
  if (made) {
    errors.push_back(dir + ": cannot create the folder: " + made.message() +
                     " (check the path and that you may write there)");
    return false;
  }
  std::set<fs::path> failedFolders;
  for (const GeneratedFile& f : project.files) {
    fs::path path = fs::path(f.path).is_absolute() ? fs::path(f.path) : fs::path(dir) / f.path;
    std::error_code ec;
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
    if (exists) {
      std::ifstream in(path, std::ios::binary);
      std::stringstream old;
      old << in.rdbuf();
      if (old.str() == f.text) continue;
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << f.text;
    if (!out) {
      errors.push_back(path.string() + ": cannot write the file");
      continue;
    }
    written.push_back(path.string());
  }
  return errors.empty();
}

}  // namespace rc::codegen
