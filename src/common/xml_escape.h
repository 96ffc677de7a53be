// Escaping text for XML content and attribute values, shared by every writer of XML we have:
// the diagrams' SVG (src/diagram), the simulator's pictures (src/sim), JUnit reports and the HTML
// report (src/cli). Header-only because the simulator's sources, this file among them, are
// compiled into each `simulate` program (src/cli/embed_sim.cmake) without any of our libraries.
#pragma once

#include <string>
#include <string_view>

#include "common/unsafe_characters.h"

namespace rc {

// `&`, `<`, `>`, `"` and `'` as entities; control characters other than tab and newline, which
// XML 1.0 does not allow at all, become spaces; the other characters of unsafe_characters.h (DEL,
// C1, the bidirectional controls) become character references (`&#x202E;`): the document means
// the same, and a JUnit report or an SVG shown in a terminal cannot reorder the text around it.
inline std::string xmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: {
        if (static_cast<unsigned char>(c) < 0x20) {
          out += c == '\t' || c == '\n' ? c : ' ';
          break;
        }
        const size_t len = utf8SequenceLength(text.substr(i));
        const uint32_t cp = len == 0 ? 0 : utf8CodePoint(text.substr(i), len);
        if (len != 0 && isUnsafeCodePoint(cp)) {
          const char* hex = "0123456789ABCDEF";
          out += "&#x";
          for (int shift = 12; shift >= 0; shift -= 4) out += hex[(cp >> shift) & 0xf];
          out += ';';
          i += len;
          continue;
        }
        out += c;
      }
    }
    ++i;
  }
  return out;
}

}  // namespace rc
