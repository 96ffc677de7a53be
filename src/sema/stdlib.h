// The standard packages shipped with the tool (core and the four toolkits), as in-memory
// `.rct` sources written for this project. Private to sema (project.cpp).
#pragma once

#include <string>
#include <vector>

namespace rc::sema {

struct BuiltinSource {
  std::string package;  // "core", "set_toolkit", …
  std::string path;     // "<builtin>/core.rct": what diagnostics print
  std::string text;
};

// In a fixed order: core first, then the toolkits.
const std::vector<BuiltinSource>& builtinSources();

}  // namespace rc::sema
