// Private to typecheck*.cpp: the type checker (language.md §3, §8; wellformedness.md §F).
#pragma once

// GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string&&`
// (GCC bug 105329); message building here does that a lot.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <map>
#include <string>

#include "sema/model.h"

namespace rc::sema::detail {

class TypeChecker {
 public:
  TypeChecker(Model& m, DiagnosticEngine& d) : model_(m), diags_(d), tt_(m.types) {}
  void run();

 private:
  // --- typecheck.cpp: declarations, machines, statements
  void checkItem(const ast::Item& item);
  void checkVarList(const ast::VarList& vl, const ast::Item* owner);
  void checkNodeContainer(const ast::ContainerDecl& c);
  void checkTransition(const ast::TransitionDecl& t);
  void checkComm(const ast::Communication& c);
  void checkStmt(const ast::Stmt* s);
  void checkCall(const ast::Stmt& s);
  void checkAssign(const ast::Stmt& s);
  void checkTypeExpr(const ast::TypeExpr* t);
  void checkAssertionFile(const ast::File& f);
  void requireBoolean(const ast::Expr* e, const std::string& code, const std::string& what);

  // --- typecheck_expr.cpp: expressions
 public:
  // Types `e` (and everything below it), records it in model.exprType and returns it. `hint` is
  // the type the context expects, used only to type empty literals (`{}`, `<>`).
  const Type* expr(const ast::Expr* e, const Type* hint = nullptr);

 private:
  const Type* exprUncached(const ast::Expr& e, const Type* hint);
  const Type* nameType(const ast::Expr& e);
  const Type* unary(const ast::Expr& e);
  const Type* binary(const ast::Expr& e);
  const Type* index(const ast::Expr& e);
  const Type* call(const ast::Expr& e);
  const Type* callFunction(const ast::Expr& e, const ast::FunctionDecl& f);
  const Type* callConstructor(const ast::Expr& e, const ast::EnumLiteralDecl& l);
  const Type* field(const ast::Expr& e);
  const Type* recordLit(const ast::Expr& e);
  const Type* enumTypeOf(const ast::EnumLiteralDecl& l);
  const Type* functionValueType(const ast::FunctionDecl& f);

 public:
  // Types
  const Type* lub(const Type* a, const Type* b);
  bool unify(const Type* param, const Type* arg, std::map<std::string, const Type*>& bindings);
  // Replaces bound type variables; unbound ones become Error (or stay, for messages).
  const Type* substitute(const Type* t, const std::map<std::string, const Type*>& bindings, bool keepUnbound = false);
  const Type* indexInto(const Type* base, const std::vector<const ast::Expr*>& idx, SourceRange range);
  const Type* fieldOf(const Type* base, const ast::Name& f, SourceRange range);

 private:
  const Type* error() { return tt_.error(); }
  const Type* fail(const std::string& code, SourceRange range, const std::string& message);

  Model& model_;
  DiagnosticEngine& diags_;
  TypeTable& tt_;
  const Type* result_ = nullptr;  // type of `result` in a function's postconditions
};

bool isNumeric(const Type* t);
bool isError(const Type* t);
bool isIntegral(const Type* t);  // nat or int (or Error)

}  // namespace rc::sema::detail
