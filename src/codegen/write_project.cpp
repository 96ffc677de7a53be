// Writing a generated project: generated files are rewritten (only when their text changed,
// so a rebuild recompiles nothing that did not change), the user's files only when absent.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "codegen/codegen.h"

namespace rc::codegen {

namespace fs = std::filesystem;

bool writeProject(const GeneratedProject& project, const std::string& dir, std::vector<std::string>& written,
                  std::vector<std::string>& kept, std::vector<std::string>& errors) {
  std::vector<fs::path> failedFolders;  // each folder that cannot be made is reported once
  for (const GeneratedFile& f : project.files) {
    fs::path path = fs::path(f.path).is_absolute() ? fs::path(f.path) : fs::path(dir) / f.path;
    std::error_code ec;
    const fs::path folder = path.parent_path();
    bool underFailed = false;
    for (const fs::path& bad : failedFolders) {
      const auto rel = folder.lexically_relative(bad);
      underFailed = underFailed || (!rel.empty() && *rel.begin() != "..");
    }
    if (underFailed) continue;
    fs::create_directories(folder, ec);
    if (ec) {
      // The highest folder that is missing is the one to name (the output folder itself, often).
      fs::path missing = folder;
      while (missing.has_parent_path() && missing.parent_path() != missing && !fs::exists(missing.parent_path()))
        missing = missing.parent_path();
      failedFolders.push_back(missing);
      errors.push_back(missing.string() + ": cannot create the folder: " + ec.message() + " (check the path and that you may write there)");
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
