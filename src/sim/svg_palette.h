// Colours for the pictures, assigned to names in order of first appearance so the same run
// always gets the same colours.
#pragma once

#include <string>
#include <vector>

namespace rc::sim {

class NamedColours {
 public:
  // Index of name, adding it on first sight.
  std::size_t indexOf(const std::string& name);
  std::string colourOf(const std::string& name) { return colour(indexOf(name)); }
  const std::vector<std::string>& names() const { return names_; }
  static std::string colour(std::size_t index);

 private:
  std::vector<std::string> names_;
};

}  // namespace rc::sim
