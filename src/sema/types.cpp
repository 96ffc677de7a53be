#include "sema/types.h"

// GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string&&` (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

namespace rc::sema {

const Type* TypeTable::make(TypeKind kind, std::vector<const Type*> args, std::vector<int64_t> dims,
                            const ast::Decl* decl, std::string name) {
  Key key{static_cast<int>(kind), decl, args, dims, name};
  auto it = interned_.find(key);
  if (it != interned_.end()) return it->second;
  Type& t = storage_.emplace_back();
  t.kind = kind;
  t.decl = decl;
  t.args = std::move(args);
  t.dims = std::move(dims);
  t.name = std::move(name);
  interned_.emplace(std::move(key), &t);
  return &t;
}

const Type* TypeTable::named(TypeKind kind, const ast::Decl* decl) { return make(kind, {}, {}, decl); }

const Type* TypeTable::typeVar(const std::string& name) { return make(TypeKind::TypeVar, {}, {}, nullptr, name); }

namespace {

std::string dim(int64_t d) { return d < 0 ? std::string("?") : std::to_string(d); }

// Components of a product are printed in parentheses when they are themselves products or
// function/relation types, so that the text reads back as the same type.
std::string component(const Type* t) {
  if (t && (t->kind == TypeKind::Product || t->kind == TypeKind::Function || t->kind == TypeKind::Relation))
    return "(" + typeToString(t) + ")";
  return typeToString(t);
}

}  // namespace

std::string typeToString(const Type* t) {
  if (!t) return "<untyped>";
  switch (t->kind) {
    case TypeKind::Error: return "<error>";
    case TypeKind::Nat: return "nat";
    case TypeKind::Int: return "int";
    case TypeKind::Real: return "real";
    case TypeKind::Boolean: return "boolean";
    case TypeKind::String: return "string";
    case TypeKind::Given:
    case TypeKind::Record:
    case TypeKind::Enum: return t->decl ? t->decl->name.text : "<type>";
    case TypeKind::Set: return "Set(" + typeToString(t->args[0]) + ")";
    case TypeKind::Seq: return "Seq(" + typeToString(t->args[0]) + ")";
    case TypeKind::Product: {
      std::string s;
      for (size_t i = 0; i < t->args.size(); ++i) { if (i) s += " * "; s += component(t->args[i]); }
      return s;
    }
    case TypeKind::Function: return component(t->args[0]) + " -> " + typeToString(t->args[1]);
    case TypeKind::Relation: return component(t->args[0]) + " <-> " + typeToString(t->args[1]);
    case TypeKind::Vector: return "vector(" + typeToString(t->args[0]) + ", " + dim(t->dims[0]) + ")";
    case TypeKind::Matrix:
      return "matrix(" + typeToString(t->args[0]) + ", " + dim(t->dims[0]) + ", " + dim(t->dims[1]) + ")";
    case TypeKind::TypeVar: return "?" + t->name;
    case TypeKind::Unit: return "no value";
  }
  return "<type>";
}

namespace {

int numericRank(TypeKind k) {
  switch (k) {
    case TypeKind::Nat: return 1;
    case TypeKind::Int: return 2;
    case TypeKind::Real: return 3;
    default: return 0;
  }
}

bool dimsFit(const std::vector<int64_t>& e, const std::vector<int64_t>& a) {
  if (e.size() != a.size()) return false;
  for (size_t i = 0; i < e.size(); ++i)
    if (e[i] >= 0 && a[i] >= 0 && e[i] != a[i]) return false;
  return true;
}

bool argsFit(const Type* e, const Type* a) {
  if (e->args.size() != a->args.size()) return false;
  for (size_t i = 0; i < e->args.size(); ++i)
    if (!compatible(e->args[i], a->args[i])) return false;
  return true;
}

// A relation A <-> B is the set of pairs Set(A * B); a function is a relation.
bool pairSetFits(const Type* elem, const Type* a, const Type* b) {
  if (elem->kind == TypeKind::Error) return true;
  return elem->kind == TypeKind::Product && elem->args.size() == 2 && compatible(elem->args[0], a) &&
         compatible(elem->args[1], b);
}

// A sequence as a set of pairs: (element, index) as language.md §3.2 says, or (index, element)
// as in Z.
bool seqPairFits(const Type* elem, const Type* t) {
  if (elem->kind != TypeKind::Product || elem->args.size() != 2) return false;
  auto isIndex = [](const Type* x) { return x->kind == TypeKind::Nat || x->kind == TypeKind::Int || x->kind == TypeKind::Error; };
  return (compatible(elem->args[0], t) && isIndex(elem->args[1])) || (isIndex(elem->args[0]) && compatible(elem->args[1], t));
}

}  // namespace

bool compatible(const Type* expected, const Type* actual) {
  if (!expected || !actual) return true;
  if (expected == actual) return true;
  if (expected->kind == TypeKind::Error || actual->kind == TypeKind::Error) return true;
  // Type variables are the business of the caller's unification; accept them here.
  if (expected->kind == TypeKind::TypeVar || actual->kind == TypeKind::TypeVar) return true;
  int re = numericRank(expected->kind), ra = numericRank(actual->kind);
  if (re && ra) return ra <= re;
  switch (expected->kind) {
    case TypeKind::Set:
      if (actual->kind == TypeKind::Set) return compatible(expected->args[0], actual->args[0]);
      if (actual->kind == TypeKind::Relation || actual->kind == TypeKind::Function)
        return pairSetFits(expected->args[0], actual->args[0], actual->args[1]);
      // RoboTool treats a sequence as a set: its own library compares a Seq(int) result with a
      // set comprehension of ints (sequence_toolkit::range). Accept the elements, or the
      // (element, index) pairs.
      if (actual->kind == TypeKind::Seq)
        return compatible(expected->args[0], actual->args[0]) || seqPairFits(expected->args[0], actual->args[0]);
      return false;
    case TypeKind::Seq:
      return actual->kind == TypeKind::Seq && compatible(expected->args[0], actual->args[0]);
    case TypeKind::Product:
      return actual->kind == TypeKind::Product && argsFit(expected, actual);
    case TypeKind::Relation:
      if (actual->kind == TypeKind::Relation || actual->kind == TypeKind::Function) return argsFit(expected, actual);
      if (actual->kind == TypeKind::Set && actual->args[0]->kind == TypeKind::Product &&
          actual->args[0]->args.size() == 2)
        return compatible(expected->args[0], actual->args[0]->args[0]) &&
               compatible(expected->args[1], actual->args[0]->args[1]);
      if (actual->kind == TypeKind::Set && actual->args[0]->kind == TypeKind::Error) return true;
      return false;
    case TypeKind::Function:
      return actual->kind == TypeKind::Function && argsFit(expected, actual);
    case TypeKind::Vector:
    case TypeKind::Matrix:
      return actual->kind == expected->kind && dimsFit(expected->dims, actual->dims) && argsFit(expected, actual);
    default:
      return false;
  }
}

}  // namespace rc::sema
