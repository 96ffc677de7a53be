// Names in the canonical printer: a name that is a reserved word is written with a `^` escape.
#include "syntax/lexer.h"
#include "syntax/printer_detail.h"

namespace rc::printer_detail {

// Only the lexer's keywords are reserved. The assertion words (`set`, `of`, `refines`, …) are
// identifiers that the parser recognises in context, so a name spelled that way parsed as a
// name and prints back as one; escaping it would change `Name::escaped`.
bool isReserved(std::string_view word, const PrintContext&) {
  return keywordKind(word) != TokenKind::Ident;
}

void printName(std::string& out, const ast::Name& n, const PrintContext& ctx) {
  if (n.escaped || isReserved(n.text, ctx)) out += '^';
  out += n.text;
}

void printQName(std::string& out, const ast::QualifiedName& q, const PrintContext& ctx) {
  for (size_t i = 0; i < q.parts.size(); ++i) {
    if (i) out += "::";
    printName(out, q.parts[i], ctx);
  }
  if (q.wildcard) out += "::*";
}

}  // namespace rc::printer_detail
