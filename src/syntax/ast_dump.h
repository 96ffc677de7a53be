// A structural dump of an AST without source ranges: two trees are equal exactly when their
// dumps are. Used by parser tests (golden snippets) and by the print → parse round-trip test.
#pragma once

#include <string>

#include "syntax/ast.h"

namespace rc {

std::string dumpAst(const ast::File& file);
std::string dumpExpr(const ast::Expr& e);
std::string dumpType(const ast::TypeExpr& t);
std::string dumpStmt(const ast::Stmt& s);

}  // namespace rc
