#include "codegen/cpp_names.h"

#include <array>
#include <cctype>

namespace rc::codegen {

namespace {
constexpr std::array<std::string_view, 48> kKeywords = {
    "and", "bool", "break", "case", "catch", "char", "class", "const", "continue", "default", "delete",
    "do", "double", "else", "enum", "explicit", "extern", "false", "float", "for", "friend", "goto",
    "if", "inline", "int", "long", "namespace", "new", "not", "operator", "or", "private", "protected",
    "public", "return", "short", "signed", "sizeof", "static", "struct", "switch", "template", "this",
    "true", "union", "unsigned", "void", "while"};
}  // namespace

std::string identifier(std::string_view name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  // `a::b` gives `a__b`: one underscore reads better and cannot clash with reserved names.
  std::string squeezed;
  for (char c : out)
    if (!(c == '_' && !squeezed.empty() && squeezed.back() == '_')) squeezed += c;
  if (squeezed.empty() || std::isdigit(static_cast<unsigned char>(squeezed[0]))) squeezed = "n" + squeezed;
  for (auto k : kKeywords)
    if (squeezed == k) return squeezed + "_";
  return squeezed;
}

std::string concat(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (auto p : pieces) out += p;
  return out;
}

std::string stringLiteral(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

}  // namespace rc::codegen
