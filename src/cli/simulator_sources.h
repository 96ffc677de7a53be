// The simulator's sources (src/sim/*.h, *.cpp), carried inside the robochart binary: a build step
// of src/cli/CMakeLists.txt turns them into string literals, so `simulate` compiles them into
// the generated controller with no source tree at hand.
#pragma once

#include <string_view>
#include <utility>
#include <vector>

namespace rc::cli {

// {file name (`simulation.h`), contents}, sorted by name.
const std::vector<std::pair<std::string_view, std::string_view>>& simulatorSources();

}  // namespace rc::cli
