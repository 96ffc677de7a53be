#include "sema/driver.h"

#include "sema/analyse.h"
#include "sema/project.h"

namespace rc::sema {

namespace {
std::unique_ptr<Project> newProject() {
  auto p = std::make_unique<Project>();
  p->model.sources = &p->sources;
  return p;
}

void finish(Project& p, const std::vector<FileId>& ids) {
  loadProject(ids, p.model, p.diags);
  analyse(p.model, p.diags);
  p.diags.sort(p.sources);
}
}  // namespace

std::unique_ptr<Project> checkPaths(const std::vector<std::string>& paths) {
  auto p = newProject();
  std::vector<std::string> files = collectProjectFiles(paths, p->ioErrors);
  std::vector<FileId> ids;
  for (const auto& f : files) {
    std::string error;
    FileId id = p->sources.addFile(f, &error);
    if (id == kNoFile)
      p->ioErrors.push_back(f + ": " + error);
    else
      ids.push_back(id);
  }
  if (!p->ioErrors.empty()) return p;
  finish(*p, ids);
  return p;
}

std::unique_ptr<Project> checkBuffers(const std::vector<std::pair<std::string, std::string>>& files) {
  auto p = newProject();
  std::vector<FileId> ids;
  for (const auto& [path, text] : files) ids.push_back(p->sources.addBuffer(path, text));
  finish(*p, ids);
  return p;
}

}  // namespace rc::sema
