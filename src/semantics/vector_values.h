// Vectors and matrices as values (language.md §3, §8). A `vector(T, n)` is a sequence of
// exactly n values of T and a `matrix(T, r, c)` a sequence of r rows, each a sequence of c
// values, so the state encoding, equality, the order and the event spelling (`<1, 2>`,
// `<<1, 2>, <3, 4>>`, as CSP spells sequences) are those of sequences; only the shape is
// fixed by the type. The arithmetic below works element by element through
// ValueDomain::arith, so each element saturates as a scalar of T would.
#pragma once

#include <cstdint>
#include <string>

#include "sema/types.h"
#include "semantics/domain.h"
#include "semantics/value.h"

namespace rc::semantics {

// A matrix's rows (1 for a vector) and a vector's length or a matrix's columns; an unknown
// dimension (a type error already reported) counts as 0.
inline std::int64_t shapeRows(const sema::Type* t) {
  return t->kind == sema::TypeKind::Matrix ? (t->dims.empty() || t->dims[0] < 0 ? 0 : t->dims[0]) : 1;
}
inline std::int64_t shapeColumns(const sema::Type* t) {
  const std::size_t k = t->kind == sema::TypeKind::Matrix ? 1 : 0;
  return t->dims.size() <= k || t->dims[k] < 0 ? 0 : t->dims[k];
}

// Whether `v` is a sequence of the type's shape (elements unchecked).
inline bool hasShape(const Value& v, const sema::Type* t) {
  auto isSeqOf = [](const Value& s, std::int64_t n) {
    return s.kind == ValueKind::Seq && !s.isString() && s.elems.size() == static_cast<std::size_t>(n);
  };
  if (t->kind == sema::TypeKind::Vector) return isSeqOf(v, shapeColumns(t));
  if (!isSeqOf(v, shapeRows(t))) return false;
  for (const Value& row : v.elems)
    if (!isSeqOf(row, shapeColumns(t))) return false;
  return true;
}

// Calls f(element) on every element of a vector, or of every row of a matrix, that has the
// right nesting (a value of another shape is left alone: membership rejects it). V is Value or
// const Value.
template <class V, class F> void forEachElement(V& v, const sema::Type* t, F f) {
  if (v.kind != ValueKind::Seq) return;
  for (auto& e : v.elems) {
    if (t->kind == sema::TypeKind::Vector) {
      f(e);
    } else if (e.kind == ValueKind::Seq) {
      for (auto& x : e.elems) f(x);
    }
  }
}

// Every sequence of exactly n elements drawn from `base` (sorted), in the order of `compare`;
// false when there would be more than `limit`.
bool allSequences(const std::vector<Value>& base, std::size_t n, std::size_t limit, std::vector<Value>& out);

// The result of an operation on vectors or matrices: Ok, or Error with `why`; `saturated` is
// set when some element left its type (the result keeps the left operand there, as scalars do).
struct LinearOutcome {
  EvalStatus status = EvalStatus::Ok;
  std::string why;
  bool saturated = false;
};

// `a op b` (op as ValueDomain::arith: 0 +, 1 -, 2 *) where at least one operand is a vector or
// matrix: + and - element by element (same shape), scalar × vector/matrix and back, vector ·
// vector (dot product: the sum of the products, left to right), matrix × matrix and
// matrix × vector. `ta`, `tb` and `result` are the static types.
LinearOutcome linearArith(const ValueDomain& dom, int op, const Value& a, const sema::Type* ta, const Value& b,
                          const sema::Type* tb, const sema::Type* result, Value& out);
// `-v`, element by element.
LinearOutcome linearNeg(const ValueDomain& dom, const Value& v, const sema::Type* result, Value& out);
// transpose(m); a vector is a one-row matrix, so its transpose is a column (typecheck_expr).
Value transposeOf(const Value& v, const sema::Type* operand);
// inverse(m) of a square matrix, by Gauss–Jordan elimination; `result` is its type, a matrix
// of reals. In the concrete domain the entries are reals and a singular matrix is an Error. In
// the finite domain (integer values) an inverse whose entries are not all integers of core_real
// — or a singular matrix — saturates: the result stays the operand, as a scalar operation that
// leaves its type does.
LinearOutcome inverseOf(const ValueDomain& dom, const Value& m, const sema::Type* result, Value& out);

}  // namespace rc::semantics
