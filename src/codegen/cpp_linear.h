// Vectors and matrices in generated code (robochart/linear.h): literals, arithmetic,
// transpose and inverse as C++ expressions of std::array values, step for step as the
// semantics computes them (semantics/vector_values.cpp).
#pragma once

#include <string>

#include "codegen/cpp_expr.h"

namespace rc::codegen {

// A vector or matrix type.
inline bool isLinear(const sema::Type* t) {
  return t && (t->kind == sema::TypeKind::Vector || t->kind == sema::TypeKind::Matrix);
}
// `a op b` (op "+", "-" or "*") where an operand is a vector or matrix.
std::string linearBinary(DefScope& s, const ast::Expr& e, const char* op);
// `-v`, transpose(m), inverse(m).
std::string linearUnary(DefScope& s, const ast::Expr& e);
// `[| a, b |]`, `[| a, b ; c, d |]`; `hint` is the type where the literal goes, if known.
std::string linearLiteral(DefScope& s, const ast::Expr& e, const sema::Type* hint);

}  // namespace rc::codegen
