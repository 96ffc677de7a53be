#include "csp/lexer.h"

#include <array>
#include <cctype>

namespace rc::csp {
namespace {

constexpr std::array<std::string_view, 17> kKeywords = {
    "if",      "then",    "else",   "let",   "within", "channel", "datatype", "nametype", "subtype",
    "include", "and",     "or",     "not",   "true",   "false",   "assert",   "transparent"};

// Longest spellings first so that a greedy scan picks `|||` before `||` before `|`.
constexpr std::array<std::string_view, 50> kOps = {
    "[FD=", "<->", "|~|", "|||", "[T=", "[F=", "[|", "|]", "|>", "|\\", "{|", "|}", "[[", "]]", "[>", "[]", "||",
    "/\\",  "->",  "<-",  "..",  "==",  "!=",  "<=", ">=", ":[", "<",  ">",  "=",  "+",  "-",
    "*",    "/",   "%",   "^",   "#",   "&",   "@",  "?",  "!",  ".",  ",",  ":",  ";",  "(",
    ")",    "{",   "}",   "|",   "$"};
constexpr std::array<std::string_view, 4> kSingleBrackets = {"[", "]", "\\", "~"};

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '\''; }

}  // namespace

bool isKeyword(std::string_view word) {
  for (auto k : kKeywords)
    if (k == word) return true;
  return false;
}

std::vector<Token> lex(FileId file, std::string_view text, uint32_t baseOffset, DiagnosticEngine& diags) {
  std::vector<Token> out;
  size_t i = 0;
  const size_t n = text.size();
  // A UTF-8 byte-order mark at the start of a file is not part of the text.
  if (baseOffset == 0 && text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  auto range = [&](size_t b, size_t e) {
    return SourceRange{file, baseOffset + static_cast<uint32_t>(b), baseOffset + static_cast<uint32_t>(e)};
  };
  size_t lineStart = 0, lastTokenLine = SIZE_MAX, line = 0;
  // The layout column, as FDR counts it: a tab advances to the next multiple of 8, so a line
  // indented with "\t" and one indented with " \t" start at the same column (9).
  size_t colPos = 0;
  uint32_t colVal = 0;  // 0-based visual column at colPos
  auto visualColumn = [&](size_t b) {
    if (colPos < lineStart || colPos > b) {
      colPos = lineStart;
      colVal = 0;
    }
    for (; colPos < b; ++colPos) colVal = text[colPos] == '\t' ? (colVal / 8 + 1) * 8 : colVal + 1;
    return colVal + 1;
  };
  auto push = [&](Token t, size_t b) {
    t.column = visualColumn(b);
    t.firstOnLine = lastTokenLine != line;
    lastTokenLine = line;
    out.push_back(std::move(t));
  };
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      ++i;
      ++line;
      lineStart = i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '-' && i + 1 < n && text[i + 1] == '-') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '{' && i + 1 < n && text[i + 1] == '-') {  // block comments nest, as in CSPM
      size_t start = i, depth = 0;
      while (i < n) {
        if (text.compare(i, 2, "{-") == 0) {
          ++depth;
          i += 2;
        } else if (text.compare(i, 2, "-}") == 0) {
          i += 2;
          if (--depth == 0) break;
        } else {
          if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
          }
          ++i;
        }
      }
      if (depth != 0)
        diags.error("CSPLEX", range(start, start + 2), "unterminated block comment: '{-' has no matching '-}'");
      continue;
    }
    size_t start = i;
    if (identStart(c)) {
      while (true) {
        while (i < n && identChar(text[i])) ++i;
        // `::` joins qualified names (test3::OP_op::a) when an identifier follows it.
        if (i + 2 < n && text[i] == ':' && text[i + 1] == ':' && identStart(text[i + 2])) {
          i += 2;
          continue;
        }
        break;
      }
      std::string word(text.substr(start, i - start));
      push({isKeyword(word) ? Tok::Keyword : Tok::Ident, std::move(word), range(start, i)}, start);
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
      push({Tok::Number, std::string(text.substr(start, i - start)), range(start, i)}, start);
      continue;
    }
    // A character literal 'c' (or '\c' for a quote, backslash or n/t): a quote never starts a
    // name (it only continues one, x'), so this cannot be a primed name.
    if (c == '\'') {
      size_t close = i + 2;
      char ch = i + 1 < n ? text[i + 1] : '\0';
      if (ch == '\\' && i + 2 < n) {
        char esc = text[i + 2];
        ch = esc == 'n' ? '\n' : esc == 't' ? '\t' : esc;
        close = i + 3;
      }
      if (close < n && text[close] == '\'' && text[i + 1] != '\n') {
        i = close + 1;
        push({Tok::Char, std::string(1, ch), range(start, i)}, start);
        continue;
      }
    }
    if (c == '"') {
      ++i;
      while (i < n && text[i] != '"' && text[i] != '\n') ++i;
      if (i >= n || text[i] != '"') {
        diags.error("CSPLEX", range(start, i), "unterminated string literal: add a closing '\"'");
        push({Tok::String, std::string(text.substr(start + 1, i - start - 1)), range(start, i)}, start);
        continue;
      }
      ++i;
      push({Tok::String, std::string(text.substr(start + 1, i - start - 2)), range(start, i)}, start);
      continue;
    }
    bool matched = false;
    for (auto op : kOps) {
      if (text.compare(i, op.size(), op) == 0) {
        push({Tok::Op, std::string(op), range(i, i + op.size())}, i);
        i += op.size();
        matched = true;
        break;
      }
    }
    if (!matched) {
      for (auto op : kSingleBrackets) {
        if (text[i] == op[0]) {
          push({Tok::Op, std::string(op), range(i, i + 1)}, i);
          ++i;
          matched = true;
          break;
        }
      }
    }
    if (!matched) {
      diags.error("CSPLEX", range(i, i + 1), std::string("unexpected character '") + c + "' in CSP text");
      ++i;
    }
  }
  push({Tok::End, "", range(n, n)}, n);
  return out;
}

}  // namespace rc::csp
