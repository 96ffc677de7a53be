#include "codegen/cpp_function_toolkit.h"

#include <set>

#include "codegen/cpp_types.h"

namespace rc::codegen {

using namespace ast;
using sema::TypeKind;

namespace {

// A relation, or a set of pairs written as one (`{(| 1, 2 |)}`).
bool isPairSet(const sema::Type* t) {
  t = relationAsSet(t);
  const sema::Type* p = t && t->kind == TypeKind::Set && !t->args.empty() ? t->args[0] : nullptr;
  return p && p->kind == TypeKind::Product && p->args.size() == 2;
}

struct Call {
  DefScope& s;
  const FunctionDecl& fn;
  const Expr& e;

  const std::string& name() const { return fn.name.text; }
  std::size_t arity() const { return e.ops.size() - 1; }
  const sema::Type* argType(std::size_t k) const { return s.model.typeOf(*e.ops[k + 1]); }

  std::string refuse(const std::string& why) { return unsupported(s, e.range, "'" + name() + "' " + why); }

  // Argument k as its set of pairs: a relation as it is, a function value's graph (over the
  // carrier of its argument type when that is finite here, for one with a lambda underneath). A
  // sequence (which the type checker lets stand for a function from nat) is not a set of pairs in
  // the semantics, which has no value there.
  std::string pairs(std::size_t k) {
    const sema::Type* t = argType(k);
    if (!t || (t->kind != TypeKind::Function && !isPairSet(t)))
      return refuse("of a value that is not a relation or a function (" + sema::typeToString(t) + ")");
    const std::string value = emitExpr(s, *e.ops[k + 1]);
    if (t->kind == TypeKind::Function && t->args.size() == 2)
      if (std::string list; valuesOf(t->args[0], list)) return "robochart::pairsOf(" + value + ", " + list + ")";
    return "robochart::pairsOf(" + value + ")";
  }

  // The carrier of `x` as a braced list, when it is finite here (at most 4096 values) and every
  // value has a C++ literal; `why` says why not.
  bool valuesOf(const sema::Type* x, std::string& list, std::string* why = nullptr) {
    std::string reason;
    const auto* values = s.values.domain().carrier(x, &reason, 4096);
    if (why) *why = reason;
    if (!values) return false;
    list.assign(1, '{');
    for (const semantics::Value& v : *values) {
      const std::string text = valueLiteral(s.model, v, x, s.exact);
      if (text.empty()) return false;
      if (list.size() > 1) list += ", ";
      list += text;
    }
    list += '}';
    return true;
  }

  // The type of the second components of argument k's pairs.
  const sema::Type* target(std::size_t k) const {
    const sema::Type* t = argType(k);
    if (t && t->kind == TypeKind::Function && t->args.size() == 2) return t->args[1];
    return isPairSet(t) ? relationAsSet(t)->args[0]->args[1] : nullptr;
  }

  // The carrier of the source (side 0) or target (1) of argument k's static type, as a braced
  // list: the engine takes it from that type, so it must be a function or relation type.
  std::string carrier(std::size_t k, std::size_t side) {
    const sema::Type* t = argType(k);
    if (!t || (t->kind != TypeKind::Function && t->kind != TypeKind::Relation) || t->args.size() != 2)
      return refuse("of a value whose type is not a function type (" + sema::typeToString(t) + ")");
    const sema::Type* x = t->args[side];
    std::string list, why;
    if (valuesOf(x, list, &why)) return list;
    // (appended piece by piece: GCC 12 warns wrongly about `"…" + std::string` here)
    std::string what = "over ";
    what += sema::typeToString(x);
    if (!why.empty()) {
      what += " (";
      what += why;
      what += ')';
    }
    return refuse(what);
  }
};

}  // namespace

bool functionToolkitCall(DefScope& s, const FunctionDecl& fn, const Expr& e, std::string& out) {
  static const std::set<std::string> names = {
      "isTotal",  "isInjection",      "isTotalInjection",  "isSurjection", "isTotalSurjection", "isBijection",
      "isFinite", "isFiniteFunction", "isFiniteInjection", "disjoint",     "partitions",        "funcomp",
      "squash"};
  if (!names.count(fn.name.text)) return false;
  Call c{s, fn, e};
  const std::string& name = c.name();
  const std::size_t n = c.arity();
  const std::size_t expected = name == "partitions" || name == "funcomp" ? 2 : 1;
  if (n != expected) {
    out = c.refuse("with " + std::to_string(n) + " arguments");
    return true;
  }
  // Every value is finite here, as in the semantics (its argument is still evaluated).
  if (name == "isFinite") {
    out = "(static_cast<void>(" + emitExpr(s, *e.ops[1]) + "), true)";
    return true;
  }
  const std::string f = c.pairs(0);
  if (name == "isFiniteFunction") {
    out = "robochart::isFunctionGraph(" + f + ")";
  } else if (name == "isInjection" || name == "isFiniteInjection") {
    out = "robochart::isInjection(" + f + ")";
  } else if (name == "isTotal" || name == "isTotalInjection") {
    out = "robochart::" + name + "(" + f + ", " + c.carrier(0, 0) + ")";
  } else if (name == "isSurjection") {
    out = "robochart::isSurjection(" + f + ", " + c.carrier(0, 1) + ")";
  } else if (name == "isTotalSurjection" || name == "isBijection") {
    out = "robochart::" + name + "(" + f + ", " + c.carrier(0, 0) + ", " + c.carrier(0, 1) + ")";
  } else if (name == "disjoint") {
    out = "robochart::disjoint(" + f + ")";
  } else if (name == "partitions") {
    // The set is compared with the union of the relation's sets: converted to their type.
    const sema::Type* target = c.target(0);
    if (!target || target->kind != TypeKind::Set) out = c.refuse("of a relation whose targets are not sets");
    else out = "robochart::partitions(" + f + ", " + emitExprAs(s, *e.ops[2], target) + ")";
  } else {
    // funcomp(g, f) is relcomp(f, g); squash gives a sequence. Both results are named first
    // (their capacity comes from the model's types).
    const std::string result = cppType(s.model, s.model.typeOf(e), s.exact);
    if (result.empty()) out = c.refuse("with this result type");
    else if (name == "squash") out = "robochart::squash<" + result + ">(" + f + ")";
    else out = "robochart::relcomp<" + result + ">(" + c.pairs(1) + ", " + f + ")";
  }
  return true;
}

}  // namespace rc::codegen
