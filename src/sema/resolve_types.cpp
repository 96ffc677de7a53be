// The Types that type expressions denote, and the declared types of declarations.
#include <optional>
#include <string>

#include "sema/resolve_resolver.h"

namespace rc::sema::detail {

using namespace ast;

const Type* primitiveFor(Model& m, const Decl* d) {
  if (!d || d->kind != ItemKind::GivenType) return nullptr;
  auto f = m.fileOf.find(d);
  if (f == m.fileOf.end() || packageOf(*f->second) != "core") return nullptr;
  const std::string& n = d->name.text;
  if (n == "nat") return m.types.nat();
  if (n == "int") return m.types.integer();
  if (n == "real") return m.types.real();
  if (n == "boolean") return m.types.boolean();
  if (n == "string") return m.types.string();
  return nullptr;
}

namespace {

const Expr* stripParens(const Expr* e) {
  while (e && e->kind == ExprKind::Paren && !e->ops.empty()) e = e->ops[0].get();
  return e;
}

bool isIntegerType(const Type* t) {
  return t && (t->kind == TypeKind::Nat || t->kind == TypeKind::Int || t->kind == TypeKind::Error);
}

// The value of an integer literal used as a size; -1 when it does not fit in 64 bits (a size
// that large could never be a vector's: it is reported, not taken as an unknown size).
int64_t literalSize(const Expr* lit, const Expr* use, const std::string& via, DiagnosticEngine& diags) {
  try {
    return std::stoll(lit->text);
  } catch (...) {
    std::string msg = "the size ";
    msg.append(lit->text).append(" of a vector or matrix");
    if (!via.empty()) msg.append(" (the value of constant '").append(via).append("')");
    msg.append(" is too large: a size must be at most 9223372036854775807; give a smaller size");
    diags.error("VectorDim", use->range, msg);
    return -1;
  }
}

// The value of a constant's initialiser made of integer literals, constants initialised so,
// parentheses, unary minus and + - * %; nullopt for anything else (a constant set at
// instantiation has no value here; `/` is real division) and when a step takes % of a negative
// number or by zero or less; nullopt with `overflow` set when a literal or a step leaves 64 bits.
std::optional<int64_t> constantInteger(Model& m, const Expr* e, int depth, bool& overflow) {
  e = stripParens(e);
  if (!e || depth > 32) return std::nullopt;
  switch (e->kind) {
    case ExprKind::IntLit:
      try {
        return std::stoll(e->text);
      } catch (...) {
        overflow = true;
        return std::nullopt;
      }
    case ExprKind::NameRef: {
      const auto* v = as<VarDecl>(m.target(e->name));
      if (!v || !v->isConst || !v->init) return std::nullopt;
      return constantInteger(m, v->init.get(), depth + 1, overflow);
    }
    case ExprKind::Unary: {
      if (e->uop != UnaryOp::Neg || e->ops.empty()) return std::nullopt;
      const auto x = constantInteger(m, e->ops[0].get(), depth + 1, overflow);
      if (x && *x == INT64_MIN) overflow = true;
      if (!x || *x == INT64_MIN) return std::nullopt;
      return -*x;
    }
    case ExprKind::Binary: {
      if (e->ops.size() < 2) return std::nullopt;
      const auto a = constantInteger(m, e->ops[0].get(), depth + 1, overflow), b = constantInteger(m, e->ops[1].get(), depth + 1, overflow);
      if (!a || !b) return std::nullopt;
      int64_t r = 0;
      switch (e->bop) {
        case BinaryOp::Plus:
          if (__builtin_add_overflow(*a, *b, &r)) overflow = true;
          return overflow ? std::nullopt : std::optional<int64_t>(r);
        case BinaryOp::Minus:
          if (__builtin_sub_overflow(*a, *b, &r)) overflow = true;
          return overflow ? std::nullopt : std::optional<int64_t>(r);
        case BinaryOp::Mul:
          if (__builtin_mul_overflow(*a, *b, &r)) overflow = true;
          return overflow ? std::nullopt : std::optional<int64_t>(r);
        case BinaryOp::Mod:
          if (*a < 0 || *b <= 0) return std::nullopt;
          return *a % *b;
        default: return std::nullopt;
      }
    }
    default: return std::nullopt;
  }
}

// The size of a vector or matrix: an integer literal, or a constant of integer type (its value
// when its initialiser is a constant integer expression, else unknown = -1: a constant set at
// instantiation).
int64_t dimension(Model& m, const Expr* e, DiagnosticEngine& diags) {
  const Expr* x = stripParens(e);
  if (!x) return -1;
  if (x->kind == ExprKind::IntLit) return literalSize(x, e, "", diags);
  if (x->kind == ExprKind::NameRef) {
    const auto* v = as<VarDecl>(m.target(x->name));
    if (!v && !m.qnTarget.count(&x->name)) return -1;  // unresolved: reported already
    if (v && v->isConst) {
      const Type* t = v->type ? typeFromExpr(m, v->type.get(), diags) : nullptr;
      if (isIntegerType(t)) {
        const Expr* init = stripParens(v->init.get());
        if (init && init->kind == ExprKind::IntLit) return literalSize(init, e, v->name.text, diags);
        bool overflow = false;
        if (const auto value = constantInteger(m, init, 1, overflow)) return *value;
        if (overflow)
          diags.error("VectorDim", e->range,
                      "the size of a vector or matrix (the value of constant '" + v->name.text +
                          "') is too large: a size must be at most 9223372036854775807; give a smaller size");
        return -1;
      }
      diags.error("VectorDim", e->range,
                  "the size of a vector or matrix must be an integer, but constant '" + v->name.text +
                      "' has type " + typeToString(t));
      return -1;
    }
  }
  diags.error("VectorDim", e->range,
              "the size of a vector or matrix must be an integer literal or an integer constant");
  return -1;
}

}  // namespace

const Type* typeFromExpr(Model& m, const TypeExpr* t, DiagnosticEngine& diags) {
  if (!t) return m.types.error();
  if (auto it = m.typeExprType.find(t); it != m.typeExprType.end()) return it->second;
  TypeTable& tt = m.types;
  auto arg = [&](size_t i) { return i < t->args.size() ? typeFromExpr(m, t->args[i].get(), diags) : tt.error(); };
  const Type* r = tt.error();
  switch (t->kind) {
    case TypeExprKind::Named: {
      const Decl* d = m.target(t->name);
      if (const Type* p = primitiveFor(m, d))
        r = p;
      else if (d && d->kind == ItemKind::GivenType)
        r = tt.named(TypeKind::Given, d);
      else if (d && d->kind == ItemKind::Record)
        r = tt.named(TypeKind::Record, d);
      else if (d && d->kind == ItemKind::Enumeration)
        r = tt.named(TypeKind::Enum, d);
      break;
    }
    case TypeExprKind::Set: r = tt.setOf(arg(0)); break;
    case TypeExprKind::Seq: r = tt.seqOf(arg(0)); break;
    case TypeExprKind::TypeVar:
      r = tt.typeVar(t->name.parts.empty() ? std::string("?") : t->name.parts[0].text);
      break;
    case TypeExprKind::Product: {
      std::vector<const Type*> ts;
      for (size_t i = 0; i < t->args.size(); ++i) ts.push_back(arg(i));
      r = ts.size() >= 2 ? tt.product(std::move(ts)) : (ts.empty() ? tt.error() : ts[0]);
      break;
    }
    case TypeExprKind::Function: r = tt.function(arg(0), arg(1)); break;
    case TypeExprKind::Relation: r = tt.relation(arg(0), arg(1)); break;
    case TypeExprKind::Vector:
      r = tt.vector(arg(0), t->dims.empty() ? -1 : dimension(m, t->dims[0].get(), diags));
      break;
    case TypeExprKind::Matrix:
      r = tt.matrix(arg(0), t->dims.size() < 1 ? -1 : dimension(m, t->dims[0].get(), diags),
                    t->dims.size() < 2 ? -1 : dimension(m, t->dims[1].get(), diags));
      break;
    case TypeExprKind::Paren: r = arg(0); break;
  }
  m.typeExprType[t] = r;
  return r;
}

void Resolver::computeDeclTypes() {
  for (const TypeExpr* t : typeExprs_) typeFromExpr(model_, t, diags_);
  for (const auto& [d, t] : typedDecls_) {
    if (d->kind == ItemKind::Event && !t)
      model_.declType[d] = model_.types.unit();
    else
      model_.declType[d] = typeFromExpr(model_, t, diags_);
  }
  for (const auto& [n, t] : typedBinders_) model_.binderType[n] = typeFromExpr(model_, t, diags_);
}

}  // namespace rc::sema::detail
