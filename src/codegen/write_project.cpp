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
  for (const GeneratedFile& f : project.files) {
    fs::path path = fs::path(f.path).is_absolute() ? fs::path(f.path) : fs::path(dir) / f.path;
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) {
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
