// Escaping text for XML content and attribute values, shared by every writer of XML we have:
// the diagrams' SVG (src/diagram), the simulator's pictures (src/sim), JUnit reports and the HTML
// report (src/cli). Header-only because the simulator's sources, this file among them, are
// compiled into each `simulate` program (src/cli/embed_sim.cmake) without any of our libraries.
#pragma once

#include <string>
#include <string_view>

namespace rc {

// `&`, `<`, `>`, `"` and `'` as entities; control characters other than tab and newline, which
// XML 1.0 does not allow at all, become spaces.
inline std::string xmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') out += ' ';
        else out += c;
    }
  }
  return out;
}

}  // namespace rc
