// The characters a terminal or a text viewer would act on instead of showing, which every writer
// of user-visible text escapes: C0 controls (but tab and line break), DEL, the C1 controls and
// the invisible direction marks, embeddings, overrides and isolates of the bidirectional
// algorithm (a name holding U+202E prints reversed: "Trojan Source"). Header-only and free of
// other libraries because the simulator's sources, src/common included, are compiled into each
// `simulate` program.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace rc {

// The length of the UTF-8 sequence at the start of `s` (1 to 4), or 0 when it is not one.
inline size_t utf8SequenceLength(std::string_view s) {
  if (s.empty()) return 0;
  auto b = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  unsigned char c = b(0);
  size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || n > s.size()) return 0;
  for (size_t i = 1; i < n; ++i)
    if ((b(i) & 0xc0) != 0x80) return 0;
  return n;
}

// The code point of the `len`-byte sequence at the start of `s` (len from utf8SequenceLength).
inline uint32_t utf8CodePoint(std::string_view s, size_t len) {
  auto b = [&](size_t i) { return static_cast<uint32_t>(static_cast<unsigned char>(s[i])); };
  switch (len) {
    case 1: return b(0);
    case 2: return (b(0) & 0x1fu) << 6 | (b(1) & 0x3fu);
    case 3: return (b(0) & 0x0fu) << 12 | (b(1) & 0x3fu) << 6 | (b(2) & 0x3fu);
    case 4: return (b(0) & 0x07u) << 18 | (b(1) & 0x3fu) << 12 | (b(2) & 0x3fu) << 6 | (b(3) & 0x3fu);
    default: return 0xfffd;
  }
}

// Whether code point `cp` must be shown escaped. Tab and line feed are not: they lay text out.
inline bool isUnsafeCodePoint(uint32_t cp) {
  if (cp < 0x20) return cp != '\t' && cp != '\n';
  return cp == 0x7f || (cp >= 0x80 && cp <= 0x9f)  // DEL, C1
         || cp == 0x061c                            // Arabic letter mark
         || cp == 0x200e || cp == 0x200f            // left-to-right and right-to-left marks
         || (cp >= 0x202a && cp <= 0x202e)          // embeddings, pop, overrides
         || (cp >= 0x2066 && cp <= 0x2069);         // isolates
}

}  // namespace rc
