// The one way robochart writes JSON (decisions.md, item 36): nlohmann's dump, never throwing on a
// model's bytes that are not UTF-8 (they become U+FFFD), and with every character of
// unsafe_characters.h written as \uXXXX, so that a JSON report shown in a terminal or a viewer
// cannot reorder or recolour what is around it. Header-only: the simulator writes summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "common/unsafe_characters.h"

namespace rc {

// `text`, JSON as nlohmann writes it (UTF-8, C0 controls already escaped), with the unsafe
// characters escaped. Raw non-ASCII bytes in JSON text can only be inside strings, so the
// replacement keeps the JSON valid and its meaning unchanged.
inline std::string escapeUnsafeJsonCharacters(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    size_t len = utf8SequenceLength(text.substr(i));
    size_t step = len == 0 ? 1 : len;
    uint32_t cp = len == 0 ? 0xfffd : utf8CodePoint(text.substr(i), len);
    // Below 0x20 nlohmann has escaped already; what is left of them here is JSON's own layout.
    if (cp >= 0x20 && isUnsafeCodePoint(cp)) {
      // Every unsafe character is in the Basic Multilingual Plane: four hex digits, no surrogates.
      const char* hex = "0123456789abcdef";
      out += "\\u";
      for (int shift = 12; shift >= 0; shift -= 4) out += hex[(cp >> shift) & 0xf];
    } else {
      out.append(text.substr(i, step));
    }
    i += step;
  }
  return out;
}

// `value` as JSON text: compact with indent -1, else pretty-printed with `indent` spaces.
template <typename Json>
std::string jsonText(const Json& value, int indent = -1) {
  return escapeUnsafeJsonCharacters(value.dump(indent, ' ', false, Json::error_handler_t::replace));
}

}  // namespace rc
