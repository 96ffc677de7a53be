#include "sema/suggest.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace rc::sema {

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      size_t sub = diag + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, sub});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closest(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestD = std::max<size_t>(1, std::min<size_t>(3, name.size() / 3));
  bool found = false;
  for (const auto& c : candidates) {
    if (c == name) continue;
    size_t d = editDistance(name, c);
    if (d <= bestD && (!found || d < bestD)) {
      best = c;
      bestD = d;
      found = true;
    }
  }
  return best;
}

}  // namespace rc::sema
