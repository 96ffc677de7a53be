// The runtime headers (src/runtime/*.h), carried inside the robochart binary: a build step of
// src/codegen/CMakeLists.txt turns them into string literals (runtime_files.cpp in the build
// folder), so a generated project builds with no robochart installation.
#pragma once

#include <string_view>
#include <utility>
#include <vector>

namespace rc::codegen {

// {file name (`machine.h`), contents}, sorted by name.
const std::vector<std::pair<std::string_view, std::string_view>>& runtimeHeaders();

}  // namespace rc::codegen
