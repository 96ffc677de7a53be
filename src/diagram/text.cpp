// Text helpers of the diagrams: width estimates (the layout sizes boxes from them, since no font
// is measured), elision of long labels, XML escaping.
#include "diagram/diagram.h"

namespace rc::diagram {

namespace {
bool isContinuation(unsigned char c) { return (c & 0xC0) == 0x80; }
}  // namespace

double textWidth(std::string_view text, double fontSize) {
  size_t chars = 0;
  for (unsigned char c : text)
    if (!isContinuation(c)) ++chars;
  return static_cast<double>(chars) * 7.0 * fontSize / kFontSize;
}

std::string elide(std::string_view text, size_t maxChars) {
  size_t chars = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (isContinuation(static_cast<unsigned char>(text[i]))) continue;
    if (chars == maxChars - 1) {
      // Is there more than one character left? Then cut here and add the ellipsis.
      size_t rest = 0;
      for (size_t j = i; j < text.size(); ++j)
        if (!isContinuation(static_cast<unsigned char>(text[j]))) ++rest;
      if (rest <= 1) return std::string(text);
      return std::string(text.substr(0, i)) + "…";
    }
    ++chars;
  }
  return std::string(text);
}

}  // namespace rc::diagram
