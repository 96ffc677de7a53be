#include "codegen/cpp_expr.h"

#include <algorithm>
#include <cstdlib>

#include "codegen/cpp_names.h"
#include "codegen/cpp_types.h"

namespace rc::codegen {

using namespace ast;
using sema::TypeKind;

std::string unsupported(DefScope& scope, SourceRange range, const std::string& what) {
  scope.diags.error("GEN1", range, "code generation does not support " + what + " yet");
  scope.ok = false;
  return "0";
}

namespace {

std::string castTo(const std::string& cppTarget, const std::string& expr) {
  return "static_cast<" + cppTarget + ">(" + expr + ")";
}

// In exact mode every number is already a std::int64_t: no conversions.
std::string numericAs(DefScope& s, const std::string& cppTarget, const std::string& expr) {
  return s.exact ? expr : castTo(cppTarget, expr);
}

std::string constantValue(DefScope& s, const Decl* decl, SourceRange range) {
  auto alias = s.structure.constantAliases.find(decl);
  const Decl* source = alias == s.structure.constantAliases.end() ? decl : alias->second;
  semantics::Value v = s.values.constant(source, s.instanceReference);
  std::string text = valueLiteral(s.model, v, s.model.typeOf(*decl), s.exact);
  if (text.empty()) return unsupported(s, range, "the value of constant '" + decl->name.text + "'");
  return text;
}

std::string enumLiteral(DefScope& s, const Decl* lit, SourceRange range) {
  const auto* e = as<EnumDecl>(s.model.parentOf(*lit));
  if (!e) return unsupported(s, range, "this enumeration literal");
  return enumTypeName(s.model, e) + "::" + identifier(lit->name.text);
}

std::string nameRef(DefScope& s, const Expr& e) {
  const Decl* d = s.model.target(e.name);
  if (!d) return unsupported(s, e.range, "the name '" + e.name.str() + "'");
  if (d->kind == ItemKind::EnumLiteral) return enumLiteral(s, d, e.range);
  if (const auto* v = as<VarDecl>(d); v && v->isConst) return constantValue(s, d, e.range);
  const sema::Type* type = nullptr;
  return emitVariable(s, e.name, &type);
}

std::string numericBinary(DefScope& s, const Expr& e, const char* op) {
  const std::string t = cppType(s.model, s.model.typeOf(e));
  if (!isNumeric(s.model.typeOf(e))) return unsupported(s, e.range, "this operator on non-numbers");
  if (s.exact) {
    const std::string range = exactRange(s, s.model.typeOf(e));
    const std::string o = op;
    const char* fn = o == "+" ? "plus" : o == "-" ? "minus" : o == "*" ? "mult" : o == "/" ? "div" : "mod";
    return concat({"robochart::exact::", fn, "(", emitExpr(s, *e.ops[0]), ", ", emitExpr(s, *e.ops[1]), ", ", range, ")"});
  }
  const std::string a = castTo(t, emitExpr(s, *e.ops[0]));
  const std::string b = castTo(t, emitExpr(s, *e.ops[1]));
  if (std::string(op) == "%" && t == "double") return "std::fmod(" + a + ", " + b + ")";
  return "(" + a + " " + op + " " + b + ")";
}

std::string comparison(DefScope& s, const Expr& e, const char* op) {
  const sema::Type* ta = s.model.typeOf(*e.ops[0]);
  const sema::Type* tb = s.model.typeOf(*e.ops[1]);
  std::string a = emitExpr(s, *e.ops[0]);
  std::string b = emitExpr(s, *e.ops[1]);
  if (isNumeric(ta) && isNumeric(tb)) {
    if (!s.exact) {  // exact: both are std::int64_t already
      const char* t = commonNumericType(ta, tb);
      a = castTo(t, a);
      b = castTo(t, b);
    }
  } else if (std::string(op) != "==" && std::string(op) != "!=") {
    return unsupported(s, e.range, "ordering of non-numbers");
  }
  return "(" + a + " " + op + " " + b + ")";
}

std::string binary(DefScope& s, const Expr& e) {
  switch (e.bop) {
    case BinaryOp::And: return concat({"(", emitExpr(s, *e.ops[0]), " && ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Or: return concat({"(", emitExpr(s, *e.ops[0]), " || ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Implies: return concat({"(!", emitExpr(s, *e.ops[0]), " || ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Iff: return concat({"(", emitExpr(s, *e.ops[0]), " == ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Eq: return comparison(s, e, "==");
    case BinaryOp::Neq: return comparison(s, e, "!=");
    case BinaryOp::Lt: return comparison(s, e, "<");
    case BinaryOp::Le: return comparison(s, e, "<=");
    case BinaryOp::Gt: return comparison(s, e, ">");
    case BinaryOp::Ge: return comparison(s, e, ">=");
    case BinaryOp::Plus: return numericBinary(s, e, "+");
    case BinaryOp::Minus: return numericBinary(s, e, "-");
    case BinaryOp::Mul: return numericBinary(s, e, "*");
    case BinaryOp::Div: return numericBinary(s, e, "/");
    case BinaryOp::Mod: return numericBinary(s, e, "%");
    default: return unsupported(s, e.range, "this operator");
  }
}

std::string call(DefScope& s, const Expr& e) {
  const Decl* d = e.ops.empty() || e.ops[0]->kind != ExprKind::NameRef ? nullptr : s.model.target(e.ops[0]->name);
  const auto* fn = as<FunctionDecl>(d);
  if (!fn) return unsupported(s, e.range, "this call");
  if (fn->params.size() + 1 != e.ops.size()) return unsupported(s, e.range, "this call's arguments");
  if (cppType(s.model, s.model.typeOf(*fn)).empty()) return unsupported(s, e.range, "this function's result type");
  s.functions.insert(fn);
  std::string out = "fn::" + identifier(fn->name.text) + "(";
  for (std::size_t i = 0; i < fn->params.size(); ++i) {
    if (i) out += ", ";
    out += emitExprAs(s, *e.ops[i + 1], s.model.typeOf(*fn->params[i]));
  }
  return out + ")";
}

}  // namespace

std::string emitVariable(DefScope& s, const QualifiedName& name, const sema::Type** type) {
  const Decl* d = s.model.target(name);
  if (!d) return unsupported(s, name.range, "the name '" + name.str() + "'");
  *type = s.model.typeOf(*d);
  if (cppType(s.model, *type, s.exact).empty() || !*type)
    return unsupported(s, name.range, "variables of type " + sema::typeToString(*type));
  if (s.def.variableIndex.count(d)) return "v_" + identifier(d->name.text);
  if (s.def.paramIndex.count(d)) return "p_" + identifier(d->name.text);
  // An operation reads and writes its caller's variables: the same declaration, or for one it
  // requires, the caller's variable of that name (semantics engine: callerVariable).
  const semantics::MachineDef* callee = &s.def;
  for (const auto& [caller, path] : s.callers) {
    if (auto it = caller->variableIndex.find(d); it != caller->variableIndex.end())
      return path + "v_" + identifier(caller->variables[it->second]->name.text);
    const auto& required = callee->sharedVariables;
    if (std::find(required.begin(), required.end(), d) != required.end())
      for (const auto* v : caller->variables)
        if (v->name.text == d->name.text) return path + "v_" + identifier(v->name.text);
    callee = caller;
  }
  if (auto it = s.structure.sharedSlots.find(d); it != s.structure.sharedSlots.end())
    return "ch_.shared" + std::to_string(it->second);
  return unsupported(s, name.range, concat({"'", name.str(), "', a variable shared with other machines or the caller"}));
}

std::string emitExpr(DefScope& s, const Expr& e) {
  const sema::Type* type = s.model.typeOf(e);
  switch (e.kind) {
    case ExprKind::IntLit:
      if (s.exact) return "INT64_C(" + e.text + ")";
      if (type && type->kind == TypeKind::Real) return e.text + ".0";
      if (type && type->kind == TypeKind::Nat) return "UINT64_C(" + e.text + ")";
      return "INT64_C(" + e.text + ")";
    case ExprKind::RealLit: {
      std::string t = e.text;
      if (s.exact) {
        const double d = std::strtod(t.c_str(), nullptr);
        if (d != static_cast<double>(static_cast<std::int64_t>(d)))
          return unsupported(s, e.range, "a real literal that is not an integer with --types exact (core_real holds integers)");
        return "INT64_C(" + std::to_string(static_cast<std::int64_t>(d)) + ")";
      }
      if (t.find_first_of(".eE") == std::string::npos) t += ".0";
      return t;
    }
    case ExprKind::BoolLit: return e.boolValue ? "true" : "false";
    case ExprKind::NameRef: return nameRef(s, e);
    case ExprKind::EnumLit: {
      const Decl* d = s.model.target(e.name);
      if (!d || d->kind != ItemKind::EnumLiteral) return unsupported(s, e.range, "this enumeration literal");
      return enumLiteral(s, d, e.range);
    }
    case ExprKind::Paren: return concat({"(", emitExpr(s, *e.ops[0]), ")"});
    case ExprKind::Unary:
      if (e.uop == UnaryOp::Not) return "(!" + emitExpr(s, *e.ops[0]) + ")";
      if (!isNumeric(type)) return unsupported(s, e.range, "negation of a non-number");
      if (s.exact) return concat({"robochart::exact::neg(", emitExpr(s, *e.ops[0]), ", ", exactRange(s, type), ")"});
      return "(-" + castTo(cppType(s.model, type), emitExpr(s, *e.ops[0])) + ")";
    case ExprKind::Binary: return binary(s, e);
    case ExprKind::IfExpr:
      return concat({"(", emitExpr(s, *e.ops[0]), " ? ", emitExprAs(s, *e.ops[1], type), " : ",
                     emitExprAs(s, *e.ops[2], type), ")"});
    case ExprKind::Since: {
      const Decl* c = s.model.target(e.name);
      auto it = c ? s.def.clockIndex.find(c) : s.def.clockIndex.end();
      if (it == s.def.clockIndex.end()) return unsupported(s, e.range, "this clock");
      return numericAs(s, isNumeric(type) ? cppType(s.model, type) : "std::int64_t", "since(" + std::to_string(it->second) + ")");
    }
    case ExprKind::SinceEntry: {
      const Decl* st = s.model.target(e.name);
      auto it = st ? s.def.nodeIndex.find(st) : s.def.nodeIndex.end();
      if (it == s.def.nodeIndex.end()) return unsupported(s, e.range, "sinceEntry of this state");
      return numericAs(s, isNumeric(type) ? cppType(s.model, type) : "std::int64_t",
                       "sinceEntry(" + std::to_string(s.def.nodes[it->second].depth) + ")");
    }
    case ExprKind::Call: return call(s, e);
    default: return unsupported(s, e.range, "this kind of expression");
  }
}

std::string emitExprAs(DefScope& s, const Expr& e, const sema::Type* target) {
  std::string text = emitExpr(s, e);
  if (isNumeric(target) && !s.exact) return castTo(cppType(s.model, target), text);
  return text;
}

std::string exactRange(DefScope& s, const sema::Type* type) {
  std::int64_t lo = 0, hi = 0;
  if (!s.exact || !s.bounds.range(type, lo, hi)) return {};
  return concat({"INT64_C(", std::to_string(lo), "), INT64_C(", std::to_string(hi), ")"});
}

}  // namespace rc::codegen
