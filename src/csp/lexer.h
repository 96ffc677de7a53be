#pragma once
// Lexer for the CSPM subset (machine-readable CSP) found in instantiations.csp files and in the
// csp blocks of .assertions files. It knows nothing of RoboChart.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "syntax/diagnostics.h"
#include "syntax/source.h"

namespace rc::csp {

enum class Tok {
  End,
  Ident,    // letters, digits, '_', '\'' and '::' qualification: test3::OP_op::a
  Number,   // decimal integer
  String,   // "..." (text holds the raw contents without quotes)
  Char,     // 'c' or '\c' (text holds the one character)
  Keyword,  // reserved words, see isKeyword()
  Op,       // operators and punctuation; text holds the spelling
};

struct Token {
  Tok kind = Tok::End;
  std::string text;
  SourceRange range;
  uint32_t column = 1;       // 1-based column inside the lexed text, tabs to multiples of 8 (layout rule)
  bool firstOnLine = false;  // no other token precedes it on its line of the lexed text
  bool is(Tok k, std::string_view t) const { return kind == k && text == t; }
  bool isOp(std::string_view t) const { return is(Tok::Op, t); }
  bool isKw(std::string_view t) const { return is(Tok::Keyword, t); }
};

bool isKeyword(std::string_view word);

// Lexes `text`, which lies in file `file` starting at byte `baseOffset` (so a csp block inside an
// .assertions file reports positions of that file). Errors go to `diags` with code "CSPLEX".
// The result always ends with a Tok::End token.
std::vector<Token> lex(FileId file, std::string_view text, uint32_t baseOffset, DiagnosticEngine& diags);

}  // namespace rc::csp
