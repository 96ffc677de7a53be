#include "sim/svg_palette.h"

#include <algorithm>
#include <array>

namespace rc::sim {

std::size_t NamedColours::indexOf(const std::string& name) {
  const auto found = std::find(names_.begin(), names_.end(), name);
  if (found != names_.end()) return static_cast<std::size_t>(found - names_.begin());
  names_.push_back(name);
  return names_.size() - 1;
}

std::string NamedColours::colour(std::size_t index) {
  // A qualitative palette readable on white (Tableau 10 hues).
  static constexpr std::array<const char*, 10> kColours = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                                           "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
  return kColours[index % kColours.size()];
}

}  // namespace rc::sim
