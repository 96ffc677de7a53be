// The whole front end in one call: read, parse, resolve, type-check, validate.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sema/model.h"

namespace rc::sema {

struct Project {
  SourceManager sources;
  Model model;
  DiagnosticEngine diags;
  std::vector<std::string> ioErrors;  // usage / I/O problems (exit status 2)
};

// From command-line paths (files and folders).
std::unique_ptr<Project> checkPaths(const std::vector<std::string>& paths);
// From in-memory files {path, text} (tests, fuzzing). The path's extension picks the grammar.
std::unique_ptr<Project> checkBuffers(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace rc::sema
