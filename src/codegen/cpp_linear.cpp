#include "codegen/cpp_linear.h"

#include "codegen/cpp_names.h"
#include "codegen/cpp_types.h"

namespace rc::codegen {

using namespace ast;
using sema::TypeKind;

namespace {

std::string castTo(const std::string& cppTarget, const std::string& expr) {
  return "static_cast<" + cppTarget + ">(" + expr + ")";
}
std::string cppOf(DefScope& s, const sema::Type* t) { return cppType(s.model, t, s.exact); }

// One scalar step on elements of type `el` as a lambda, the same step numericBinary emits for
// two numbers (robochart/linear.h applies it element by element).
std::string elementStep(DefScope& s, const std::string& op, const sema::Type* el) {
  const char* fn = op == "+" ? "plus" : op == "-" ? "minus" : "mult";
  const std::string t = s.exact ? "std::int64_t" : cppType(s.model, el);
  std::string body;
  if (s.exact) body = concat({"robochart::exact::", fn, "(x, y, ", exactRange(s, el), ")"});
  else if (t == "double") body = "x " + op + " y";
  else body = concat({"robochart::native::", fn, "(x, y)"});
  return "[](" + t + " x, " + t + " y) { return " + body + "; }";
}

// + and - element by element, scalar × vector/matrix (either side), vector · vector, matrix ×
// vector and matrix × matrix: the semantics' vector_values.cpp, step for step.
}  // namespace

std::string linearBinary(DefScope& s, const Expr& e, const char* op) {
  const sema::Type* ta = s.model.typeOf(*e.ops[0]);
  const sema::Type* tb = s.model.typeOf(*e.ops[1]);
  const sema::Type* tr = s.model.typeOf(e);
  const sema::Type* el = isLinear(tr) ? tr->args[0] : tr;
  const std::string o = op;
  if (!isNumeric(el) || (o != "+" && o != "-" && o != "*") || (!isLinear(tr) && !isNumeric(tr)))
    return unsupported(s, e.range, "this operator on vectors or matrices");
  const std::string a = emitExpr(s, *e.ops[0]), b = emitExpr(s, *e.ops[1]);
  if (o != "*") return concat({"robochart::linear::zip(", a, ", ", b, ", ", elementStep(s, o, el), ")"});
  const std::string mul = elementStep(s, "*", el), add = elementStep(s, "+", el);
  if (!isLinear(ta) || !isLinear(tb)) {
    // the scalar is evaluated once and keeps its side of each product
    const bool left = !isLinear(ta);
    const std::string t = s.exact ? "std::int64_t" : cppType(s.model, el);
    const std::string k = s.exact ? (left ? a : b) : castTo(t, left ? a : b);
    return concat({"robochart::linear::map(", left ? b : a, ", [k = ", k, ", f = ", mul, "](", t, " x) { return ",
                   left ? "f(k, x)" : "f(x, k)", "; })"});
  }
  if (ta->kind == TypeKind::Vector && tb->kind == TypeKind::Vector)
    return concat({"robochart::linear::dot(", a, ", ", b, ", ", mul, ", ", add, ")"});
  if (ta->kind == TypeKind::Matrix && tb->kind == TypeKind::Vector)
    return concat({"robochart::linear::matVec(", a, ", ", b, ", ", mul, ", ", add, ")"});
  if (ta->kind == TypeKind::Matrix && tb->kind == TypeKind::Matrix)
    return concat({"robochart::linear::matMat(", a, ", ", b, ", ", mul, ", ", add, ")"});
  return unsupported(s, e.range, "a vector on the left of a matrix");
}

// `-v`, transpose(m) and inverse(m).
std::string linearUnary(DefScope& s, const Expr& e) {
  const sema::Type* type = s.model.typeOf(e);
  const sema::Type* el = isLinear(type) ? type->args[0] : nullptr;
  if (!isNumeric(el) && e.kind != ExprKind::Transpose) return unsupported(s, e.range, "this operation on vectors or matrices");
  const std::string v = emitExpr(s, *e.ops[0]);
  if (e.kind == ExprKind::Transpose) return "robochart::linear::transpose(" + v + ")";
  if (e.kind == ExprKind::Inverse) {
    if (!s.exact) return "robochart::linear::inverseNative<" + cppType(s.model, el) + ">(" + v + ")";
    // as the checker: integral entries within the range of the element type, core_real's
    std::int64_t lo = 0, hi = 0;
    if (!s.bounds.range(el, lo, hi))
      return unsupported(s, e.range, "inverse with this element type");
    return concat({"robochart::linear::inverseExact(", v, ", INT64_C(", std::to_string(lo), "), INT64_C(",
                   std::to_string(hi), "))"});
  }
  std::string step;
  const std::string t = s.exact ? "std::int64_t" : cppType(s.model, el);
  if (s.exact) step = concat({"robochart::exact::neg(x, ", exactRange(s, el), ")"});
  else if (t == "double") step = "-x";
  else step = "robochart::native::neg(robochart::native::toInt(x))";
  return concat({"robochart::linear::map(", v, ", [](", t, " x) { return static_cast<", t, ">(", step, "); })"});
}

// `[| a, b |]` and `[| a, b ; c, d |]`: the array type from where the literal goes when that is
// a vector or matrix of the same shape (a literal of nats where reals are wanted), else its own.
std::string linearLiteral(DefScope& s, const Expr& e, const sema::Type* hint) {
  const sema::Type* type = s.model.typeOf(e);
  if (hint && type && hint->kind == type->kind && hint->dims == type->dims && !cppOf(s, hint).empty()) type = hint;
  const std::string cpp = cppOf(s, type);
  if (cpp.empty() || !isLinear(type)) return unsupported(s, e.range, "a literal of type " + sema::typeToString(type));
  const std::size_t cols = e.kind == ExprKind::MatrixLit ? e.cols : e.ops.size();
  std::string out = cpp + "{{";
  for (std::size_t k = 0; k < e.ops.size(); ++k) {
    if (e.kind == ExprKind::MatrixLit && k % cols == 0) out += k ? "}}, {{" : "{{";
    else if (k) out += ", ";
    out += emitExprAs(s, *e.ops[k], type->args[0]);
  }
  return out + (e.kind == ExprKind::MatrixLit && !e.ops.empty() ? "}}}}" : "}}");
}

}  // namespace rc::codegen
