// The simulator's sources (src/sim/*.h, *.cpp and the src/common headers they use), carried
// inside the robochart binary: a build step of src/cli/CMakeLists.txt turns them into string
// literals, so `simulate` compiles them into the generated controller with no source tree at hand.
#pragma once

#include <string_view>
#include <utility>
#include <vector>

namespace rc::cli {

// {path under src/ (`sim/simulation.h`, `common/xml_escape.h`), contents}, sorted by path.
const std::vector<std::pair<std::string_view, std::string_view>>& simulatorSources();

}  // namespace rc::cli
