#include "codegen/cpp_types.h"

#include <cstdio>

#include "codegen/cpp_names.h"

namespace rc::codegen {

using sema::TypeKind;

std::string cppType(const sema::Model& model, const sema::Type* type, bool exact) {
  if (!type || type->kind == TypeKind::Unit) return "robochart::Signal";
  if (exact && isNumeric(type)) return "std::int64_t";
  switch (type->kind) {
    case TypeKind::Nat: return "std::uint64_t";
    case TypeKind::Int: return "std::int64_t";
    case TypeKind::Real: return "double";
    case TypeKind::Boolean: return "bool";
    case TypeKind::Enum: return enumTypeName(model, type->decl);
    case TypeKind::Given: return "std::int64_t";  // the k-th value of a given type is k, as in traces
    default: return {};
  }
}

bool isNumeric(const sema::Type* type) {
  return type && (type->kind == TypeKind::Nat || type->kind == TypeKind::Int || type->kind == TypeKind::Real);
}

std::string enumTypeName(const sema::Model& model, const ast::Decl* enumDecl) {
  auto it = model.qualifiedName.find(enumDecl);
  return identifier(semantics::mangleQualifiedName(it != model.qualifiedName.end() ? it->second : enumDecl->name.text));
}

namespace {
std::string realLiteral(double d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
std::string integerLiteral(std::int64_t n, const sema::Type* type) {
  if (type && type->kind == TypeKind::Nat) return "UINT64_C(" + std::to_string(n < 0 ? 0 : n) + ")";
  return "INT64_C(" + std::to_string(n) + ")";
}
}  // namespace

std::string valueLiteral(const sema::Model& model, const semantics::Value& v, const sema::Type* type, bool exact) {
  using semantics::ValueKind;
  if (!type) return {};
  if (exact && isNumeric(type)) {
    if (v.kind == ValueKind::Int) return integerLiteral(v.i, nullptr);
    if (v.kind == ValueKind::Real && v.r == static_cast<double>(static_cast<std::int64_t>(v.r)))
      return integerLiteral(static_cast<std::int64_t>(v.r), nullptr);
    return {};
  }
  switch (type->kind) {
    case TypeKind::Real:
      if (v.kind == ValueKind::Int || v.kind == ValueKind::Real) return realLiteral(v.asDouble());
      return {};
    case TypeKind::Nat:
    case TypeKind::Int:
      if (v.kind == ValueKind::Int) return integerLiteral(v.i, type);
      if (v.kind == ValueKind::Real) return integerLiteral(static_cast<std::int64_t>(v.r), type);
      return {};
    case TypeKind::Boolean:
      if (v.kind == ValueKind::Bool) return v.i ? "true" : "false";
      return {};
    case TypeKind::Given:
      if (v.kind == ValueKind::Given || v.kind == ValueKind::Int) return integerLiteral(v.i, nullptr);
      return {};
    case TypeKind::Enum: {
      const auto* e = ast::as<ast::EnumDecl>(type->decl);
      if (v.kind != ValueKind::Enum || !e || v.i < 0 || static_cast<std::size_t>(v.i) >= e->literals.size()) return {};
      return enumTypeName(model, type->decl) + "::" + identifier(e->literals[static_cast<std::size_t>(v.i)]->name.text);
    }
    default:
      return {};
  }
}

std::string defaultLiteral(const sema::Model& model, const sema::Type* type, bool exact) {
  if (!type) return {};
  if (exact && isNumeric(type)) return "INT64_C(0)";
  switch (type->kind) {
    case TypeKind::Real: return "0.0";
    case TypeKind::Nat: return "UINT64_C(0)";
    case TypeKind::Int: return "INT64_C(0)";
    case TypeKind::Boolean: return "true";
    case TypeKind::Given: return "INT64_C(0)";
    case TypeKind::Enum: {
      const auto* e = ast::as<ast::EnumDecl>(type->decl);
      if (!e || e->literals.empty()) return {};
      return enumTypeName(model, type->decl) + "::" + identifier(e->literals[0]->name.text);
    }
    default: return {};
  }
}

const char* commonNumericType(const sema::Type* a, const sema::Type* b) {
  auto is = [&](TypeKind k) { return (a && a->kind == k) || (b && b->kind == k); };
  if (is(TypeKind::Real)) return "double";
  if (is(TypeKind::Int)) return "std::int64_t";
  return "std::uint64_t";
}

}  // namespace rc::codegen
