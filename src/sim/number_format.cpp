#include "sim/number_format.h"

#include <cmath>

#include <fmt/format.h>

namespace rc::sim {

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) value = 0.0;
  std::string text = fmt::format("{:.{}f}", value, decimals);
  // "-0.000" and "0.000" are the same number; print one of them.
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}


}  // namespace rc::sim
