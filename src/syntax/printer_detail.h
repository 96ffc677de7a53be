// Internal pieces of the canonical printer (printer.h), shared by its source files.
// Every function appends to `out`; nothing here adds parentheses the tree does not have:
// Paren nodes are kept by the parser, so printing the tree as it is parses back to it.
#pragma once

#include <string>
#include <string_view>

#include "syntax/ast.h"

namespace rc::printer_detail {

// What the printer needs to know about the file being printed.
struct PrintContext {
  bool assertions = false;  // the assertion grammar reserves more words
};

// True when `word` is reserved in the grammar of the file and must be written `^word`.
bool isReserved(std::string_view word, const PrintContext& ctx);

void printName(std::string& out, const ast::Name& n, const PrintContext& ctx);
void printQName(std::string& out, const ast::QualifiedName& q, const PrintContext& ctx);

void printType(std::string& out, const ast::TypeExpr& t, const PrintContext& ctx);
void printExpr(std::string& out, const ast::Expr& e, const PrintContext& ctx);
void printCommunication(std::string& out, const ast::Communication& c, const PrintContext& ctx);
void printStmt(std::string& out, const ast::Stmt& s, const PrintContext& ctx);

}  // namespace rc::printer_detail
