#include "csp/includes.h"

#include <algorithm>
#include <string>
#include <system_error>

#include "csp/parser.h"

namespace rc::csp {

namespace fs = std::filesystem;

namespace {

// A file name RoboTool gives the CSP it generates from the model: robochart has those
// definitions already (as the semantics of the model's elements).
bool isRoboToolGenerated(const fs::path& name) {
  const std::string file = name.filename().string();
  if (file.ends_with("_defs.csp") || file == "instantiations.csp" || file == "core_defs.csp" ||
      file == "robochart_defs.csp" || file == "file_defs.csp")
    return true;
  for (const auto& part : name)
    if (part == "csp-gen" || part == "src-gen") return true;
  return false;
}

bool inside(const fs::path& file, const fs::path& folder) {
  auto f = file.begin(), d = folder.begin();
  for (; d != folder.end(); ++d, ++f) {
    if (d->empty()) continue;  // a trailing separator
    if (f == file.end() || *f != *d) return false;
  }
  return true;
}

class Expander {
 public:
  Expander(const IncludeOptions& options, DiagnosticEngine& diags) : options_(options), diags_(diags) {
    for (const auto& folder : options.folders) {
      std::error_code ec;
      fs::path canonical = fs::weakly_canonical(fs::absolute(folder, ec), ec);
      if (!ec) folders_.push_back(canonical);
    }
  }

  void run(std::vector<Decl>& decls, FileId from) {
    if (options_.sources && from != kNoFile) {
      std::error_code ec;
      stack_.push_back(fs::weakly_canonical(fs::absolute(fs::path(options_.sources->path(from)), ec), ec));
    }
    expand(decls, from);
  }

 private:
  void expand(std::vector<Decl>& decls, FileId from) {
    std::vector<Decl> out;
    out.reserve(decls.size());
    for (Decl& d : decls) {
      if (d.kind == Decl::Kind::Timed) expand(d.nested, from);
      if (d.kind != Decl::Kind::Include) {
        out.push_back(std::move(d));
        continue;
      }
      std::vector<Decl> included;
      if (read(d, from, included))
        for (Decl& inc : included) out.push_back(std::move(inc));
    }
    decls = std::move(out);
  }

  bool read(const Decl& include, FileId from, std::vector<Decl>& out) {
    const fs::path named(include.name);
    if (include.name.empty()) return fail(include, "an include needs a file name");
    if (named.is_absolute())
      return fail(include, "include \"" + include.name +
                               "\": absolute paths are not read; name the file relative to this one, inside the project");
    if (!options_.sources || from == kNoFile)
      return fail(include, "include \"" + include.name + "\" cannot be read here (no file to read it relative to)");
    std::error_code ec;
    const fs::path base = fs::absolute(fs::path(options_.sources->path(from)), ec).parent_path();
    const fs::path target = fs::weakly_canonical(base / named, ec);
    if (ec) return fail(include, "include \"" + include.name + "\": " + ec.message());
    const bool exists = fs::exists(target, ec);
    if (!exists) {
      if (isRoboToolGenerated(named)) {
        diags_.warning("CSPINCLUDE", include.range,
                       "include \"" + include.name +
                           "\" names CSP that RoboTool generates from the model; robochart has those "
                           "definitions already and skips the include");
        return false;
      }
      return fail(include, "include \"" + include.name + "\": no such file (looked for " + target.string() + ")");
    }
    if (!std::any_of(folders_.begin(), folders_.end(), [&](const fs::path& f) { return inside(target, f); }))
      return fail(include, "include \"" + include.name + "\" names " + target.string() +
                               ", outside the project's folders: only files of the project are read");
    if (std::find(stack_.begin(), stack_.end(), target) != stack_.end())
      return fail(include, "include \"" + include.name + "\" includes itself (a cycle of includes)");
    if (stack_.size() >= static_cast<std::size_t>(IncludeOptions::kMaxDepth))
      return fail(include, "includes nested more than " + std::to_string(IncludeOptions::kMaxDepth) + " deep");
    std::string why;
    const FileId id = options_.sources->addFile(target.string(), &why);
    if (id == kNoFile) return fail(include, "include \"" + include.name + "\": " + target.string() + " " + why);
    Script script = parseScript(id, options_.sources->text(id), 0, diags_);
    stack_.push_back(target);
    expand(script.decls, id);
    stack_.pop_back();
    out = std::move(script.decls);
    return true;
  }

  bool fail(const Decl& include, const std::string& message) {
    diags_.error("CSPINCLUDE", include.range, message);
    return false;
  }

  const IncludeOptions& options_;
  DiagnosticEngine& diags_;
  std::vector<fs::path> folders_;
  std::vector<fs::path> stack_;  // the files being read, outermost first
};

}  // namespace

void expandIncludes(Script& script, FileId from, const IncludeOptions& options, DiagnosticEngine& diags) {
  Expander(options, diags).run(script.decls, from);
}

}  // namespace rc::csp
