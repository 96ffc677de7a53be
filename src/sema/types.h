// Semantic types of RoboChart (language.md §3, §8), interned: two equal types are the same
// pointer, so `==` on `const Type*` is structural equality.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "syntax/ast.h"

namespace rc::sema {

enum class TypeKind {
  Error,     // the type of an ill-typed expression; compatible with everything (no cascades)
  Nat, Int, Real, Boolean, String,
  Given,     // `type T` — decl
  Record,    // datatype/record — decl
  Enum,      // enumeration — decl
  Set,       // args[0]
  Seq,       // args[0]
  Product,   // args (≥ 2)
  Function,  // args[0] -> args[1]
  Relation,  // args[0] <-> args[1]
  Vector,    // args[0], dims[0]
  Matrix,    // args[0], dims[0] rows, dims[1] columns
  TypeVar,   // ?X — name
  Unit,      // "no value": the type of an untyped event / a call of an operation
};

struct Type {
  TypeKind kind = TypeKind::Error;
  const ast::Decl* decl = nullptr;   // Given, Record, Enum
  std::vector<const Type*> args;
  std::vector<int64_t> dims;         // Vector, Matrix; -1 when not a known constant
  std::string name;                  // TypeVar
};

class TypeTable {
 public:
  const Type* error() { return prim(TypeKind::Error); }
  const Type* nat() { return prim(TypeKind::Nat); }
  const Type* integer() { return prim(TypeKind::Int); }
  const Type* real() { return prim(TypeKind::Real); }
  const Type* boolean() { return prim(TypeKind::Boolean); }
  const Type* string() { return prim(TypeKind::String); }
  const Type* unit() { return prim(TypeKind::Unit); }
  const Type* named(TypeKind kind, const ast::Decl* decl);  // Given, Record, Enum
  const Type* setOf(const Type* t) { return make(TypeKind::Set, {t}); }
  const Type* seqOf(const Type* t) { return make(TypeKind::Seq, {t}); }
  const Type* product(std::vector<const Type*> ts) { return make(TypeKind::Product, std::move(ts)); }
  const Type* function(const Type* a, const Type* b) { return make(TypeKind::Function, {a, b}); }
  const Type* relation(const Type* a, const Type* b) { return make(TypeKind::Relation, {a, b}); }
  const Type* vector(const Type* t, int64_t n) { return make(TypeKind::Vector, {t}, {n}); }
  const Type* matrix(const Type* t, int64_t r, int64_t c) { return make(TypeKind::Matrix, {t}, {r, c}); }
  const Type* typeVar(const std::string& name);

  const Type* make(TypeKind kind, std::vector<const Type*> args, std::vector<int64_t> dims = {},
                   const ast::Decl* decl = nullptr, std::string name = {});

 private:
  const Type* prim(TypeKind k) { return make(k, {}); }
  using Key = std::tuple<int, const ast::Decl*, std::vector<const Type*>, std::vector<int64_t>, std::string>;
  std::map<Key, const Type*> interned_;
  std::deque<Type> storage_;  // stable addresses
};

// "nat", "Set(Loc)", "real * nat", "?X" — as a user would write it.
std::string typeToString(const Type* t);

// Is a value of type `actual` acceptable where `expected` is required? Subtyping nat ⊑ int ⊑ real
// on primitives only (also inside Set/Seq/Product components, as RoboTool's type provider does);
// Error is compatible with everything; TypeVars are handled by the caller's unification.
bool compatible(const Type* expected, const Type* actual);

}  // namespace rc::sema
