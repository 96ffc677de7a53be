// Loading a project: which files belong to it (decisions.md §1) and the standard packages.
#include "sema/project.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>

#include "sema/stdlib.h"
#include "syntax/parser.h"

namespace rc::sema {

namespace fs = std::filesystem;

namespace {

bool isProjectFile(const fs::path& p) {
  std::string ext = p.extension().string();
  return ext == ".rct" || ext == ".assertions";
}

// Hidden folders (".git", ".settings") and RoboTool's generated `csp-gen/` are not part of
// the model.
bool skipFolder(const fs::path& p) {
  std::string name = p.filename().string();
  return name == "csp-gen" || (!name.empty() && name[0] == '.');
}

// "path: <what went wrong>", for a path that cannot be used.
std::string accessError(const fs::path& p, const std::error_code& ec) {
  if (ec == std::errc::too_many_symbolic_link_levels)
    return p.string() + ": symbolic link loop (a link that leads back to itself)";
  if (ec == std::errc::no_such_file_or_directory) return p.string() + ": no such file or folder";
  if (ec == std::errc::not_a_directory)
    return p.string() + ": no such file or folder (a part of the path is a file, not a folder)";
  if (ec == std::errc::permission_denied) return p.string() + ": cannot read (permission denied)";
  return p.string() + ": cannot read (" + ec.message() + ")";
}

// Every problem is reported, never skipped: an unreadable folder or entry (and the walk goes on
// with the other folders, so each is named), a symbolic link loop, a link named like a project
// file whose target is missing or is not a regular file. An unreadable hidden or csp-gen folder is fine: it is not part
// of the project. Links to folders are not followed (as before: they could loop).
void collectFolder(const fs::path& root, std::vector<std::string>& out,
                   std::vector<std::string>& ioErrors) {
  std::vector<std::string> found;
  std::vector<fs::path> todo{root};
  while (!todo.empty()) {
    const fs::path dir = std::move(todo.back());
    todo.pop_back();
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) {
      ioErrors.push_back(accessError(dir, ec));
      continue;
    }
    for (const fs::directory_iterator end; it != end;) {
      const fs::path path = it->path();
      std::error_code sec, lec;
      const fs::file_status st = it->status(sec);  // follows symbolic links
      const bool link = it->is_symlink(lec);
      if (sec && sec != std::errc::no_such_file_or_directory) {
        ioErrors.push_back(accessError(path, sec));
      } else if (sec) {  // a dangling symbolic link: an error only when it names a model file
        if (isProjectFile(path)) ioErrors.push_back(path.string() + ": no such file (a symbolic link to a missing file)");
      } else if (fs::is_directory(st)) {
        if (!link && !skipFolder(path)) todo.push_back(path);
      } else if (fs::is_regular_file(st) && isProjectFile(path)) {
        found.push_back(path.string());
      } else if (isProjectFile(path)) {  // named like a model but a device, pipe or socket
        ioErrors.push_back(path.string() + ": is not a regular file (a device, pipe or socket); give a model file");
      }
      it.increment(ec);
      if (ec) {
        ioErrors.push_back(accessError(dir, ec));
        break;
      }
    }
  }
  std::sort(found.begin(), found.end());
  out.insert(out.end(), found.begin(), found.end());
}

}  // namespace

std::vector<std::string> collectProjectFiles(const std::vector<std::string>& paths,
                                             std::vector<std::string>& ioErrors) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::error_code ec;
    fs::file_status st = fs::status(p, ec);
    if (ec || !fs::exists(st)) {
      ioErrors.push_back(ec ? accessError(p, ec) : p + ": no such file or folder");
      continue;
    }
    if (fs::is_directory(st))
      collectFolder(p, out, ioErrors);
    else
      out.push_back(p);
  }
  // The same file named twice (a folder and a file in it) is loaded once.
  std::vector<std::string> unique;
  std::set<std::string> seen;
  for (auto& f : out) {
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(f, ec);
    if (seen.insert(ec ? f : canon.string()).second) unique.push_back(std::move(f));
  }
  return unique;
}

namespace {
bool hasEclipseProject(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / ".project", ec);
}

// The sub-folders of `root` (at any depth, not `root` itself) that are Eclipse projects; an
// Eclipse project's own sub-folders are not searched.
std::vector<fs::path> eclipseProjectsUnder(const fs::path& root) {
  std::vector<fs::path> found;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec);
  if (ec) return found;
  for (auto end = fs::recursive_directory_iterator(); it != end; it.increment(ec)) {
    if (ec) break;
    std::error_code sec;
    if (!it->is_directory(sec)) continue;
    if (skipFolder(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    if (hasEclipseProject(it->path())) {
      found.push_back(it->path());
      it.disable_recursion_pending();
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

bool isUnder(const fs::path& file, const fs::path& dir) {
  auto f = file.begin(), d = dir.begin();
  for (; d != dir.end(); ++d, ++f)
    if (f == file.end() || *f != *d) return false;
  return true;
}
}  // namespace

std::vector<ProjectPaths> splitProjects(const std::vector<std::string>& paths) {
  std::vector<ProjectPaths> split;
  ProjectPaths rest;
  for (const auto& p : paths) {
    std::error_code ec;
    std::vector<fs::path> projects;
    if (fs::is_directory(p, ec) && !hasEclipseProject(p)) projects = eclipseProjectsUnder(p);
    if (projects.size() < 2) {
      rest.paths.push_back(p);
      continue;
    }
    for (const auto& dir : projects) split.push_back({dir.string(), {dir.string()}});
    // The folder's model files outside its Eclipse projects form one more project.
    std::vector<std::string> ignored;
    ProjectPaths outside{p, {}};
    for (const auto& f : collectProjectFiles({p}, ignored)) {
      bool inside = false;
      for (const auto& dir : projects) inside = inside || isUnder(fs::path(f), dir);
      if (!inside) outside.paths.push_back(f);
    }
    if (!outside.paths.empty()) split.push_back(std::move(outside));
  }
  if (split.empty()) return {std::move(rest)};
  if (!rest.paths.empty()) {
    std::string label;
    for (const auto& p : rest.paths) label += (label.empty() ? "" : " ") + p;
    rest.label = label;
    split.insert(split.begin(), std::move(rest));
  }
  return split;
}

void loadProject(const std::vector<FileId>& files, Model& model, DiagnosticEngine& diags) {
  SourceManager& sm = *model.sources;
  // Which standard packages the project declares itself, and where (first declaration).
  std::map<std::string, const ast::File*> replaced;
  std::set<std::string> standard;
  for (const auto& b : builtinSources()) standard.insert(b.package);
  for (FileId id : files) {
    auto file = parseFile(sm, id, diags);
    if (!file) continue;
    if (file->package && !file->isAssertions) {
      std::string pkg = file->package->str();
      if (standard.count(pkg) && !replaced.count(pkg)) {
        replaced[pkg] = file.get();
        diags.warning("Stdlib", file->package->range,
                      "package '" + pkg + "' replaces the standard package of the same name shipped with the tool")
            .notes.push_back({{}, "remove this file from the project to use the built-in '" + pkg + "'"});
      }
    }
    model.files.push_back(std::move(file));
  }
  for (const auto& b : builtinSources()) {
    if (replaced.count(b.package)) continue;
    FileId id = sm.addBuffer(b.path, b.text);
    auto file = parse(sm, id, diags, ParseOptions{});
    if (!file) continue;
    model.builtinFiles.push_back(file.get());
    model.files.push_back(std::move(file));
  }
}

}  // namespace rc::sema
