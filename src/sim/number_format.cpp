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

std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace rc::sim
