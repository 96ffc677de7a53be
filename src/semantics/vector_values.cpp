// Arithmetic on vectors and matrices (vector_values.h). Every scalar step goes through
// ValueDomain::arith with the element type of the result, so a finite run saturates each
// element (and each partial sum of a dot product) exactly as the same scalar expression would.
#include "semantics/vector_values.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rc::semantics {

bool allSequences(const std::vector<Value>& base, std::size_t n, std::size_t limit, std::vector<Value>& out) {
  std::size_t total = 1;
  for (std::size_t k = 0; k < n; ++k) {
    if (base.empty()) {
      total = 0;
      break;
    }
    if (total > limit / base.size()) return false;
    total *= base.size();
  }
  if (total > limit) return false;
  out.clear();
  std::vector<std::size_t> idx(n, 0);
  for (std::size_t m = 0; m < total; ++m) {
    std::vector<Value> elems;
    elems.reserve(n);
    for (std::size_t k = 0; k < n; ++k) elems.push_back(base[idx[k]]);
    out.push_back(Value::seq(std::move(elems)));
    for (std::size_t k = n; k-- > 0;) {  // odometer, last element fastest: sorted output
      if (++idx[k] < base.size()) break;
      idx[k] = 0;
    }
  }
  return true;
}

namespace {

enum class Shape { Scalar, Vector, Matrix };

// The static type decides; without one (an untyped helper value), a sequence of sequences is
// a matrix and any other sequence a vector.
Shape shapeOf(const Value& v, const sema::Type* t) {
  if (t && t->kind == sema::TypeKind::Vector) return Shape::Vector;
  if (t && t->kind == sema::TypeKind::Matrix) return Shape::Matrix;
  if (v.kind != ValueKind::Seq) return Shape::Scalar;
  if (!v.elems.empty() && std::all_of(v.elems.begin(), v.elems.end(),
                                      [](const Value& r) { return r.kind == ValueKind::Seq; }))
    return Shape::Matrix;
  return Shape::Vector;
}

const sema::Type* elementType(const sema::Type* t) {
  if (t && (t->kind == sema::TypeKind::Vector || t->kind == sema::TypeKind::Matrix) && !t->args.empty())
    return t->args[0];
  return t;
}

// One scalar step, folding its saturation and failure into `r`.
bool step(const ValueDomain& dom, int op, const Value& a, const Value& b, const sema::Type* el, Value& out,
          LinearOutcome& r) {
  bool sat = false;
  if (dom.arith(op, a, b, el, out, &r.why, &sat) != EvalStatus::Ok) {
    r.status = EvalStatus::Error;
    return false;
  }
  r.saturated = r.saturated || sat;
  return true;
}

LinearOutcome fail(std::string why) {
  LinearOutcome r;
  r.status = EvalStatus::Error;
  r.why = std::move(why);
  return r;
}

// The columns of a matrix value, as sequences (its transpose's rows).
std::vector<Value> columnsOf(const Value& m) {
  std::vector<Value> cols;
  if (m.elems.empty()) return cols;
  const std::size_t c = m.elems[0].elems.size();
  for (std::size_t j = 0; j < c; ++j) {
    std::vector<Value> col;
    for (const Value& row : m.elems) col.push_back(j < row.elems.size() ? row.elems[j] : Value::integer(0));
    cols.push_back(Value::seq(std::move(col)));
  }
  return cols;
}

// Σ x_k·y_k, left to right: Plus(…Plus(Mult(x1, y1), Mult(x2, y2))…, Mult(xn, yn)).
bool dot(const ValueDomain& dom, const Value& x, const Value& y, const sema::Type* el, Value& out,
         LinearOutcome& r) {
  if (x.elems.size() != y.elems.size()) {
    r = fail("a product of a vector of " + std::to_string(x.elems.size()) + " elements and one of " +
             std::to_string(y.elems.size()));
    return false;
  }
  if (x.elems.empty()) {
    out = dom.kind() == DomainKind::Concrete && el && el->kind == sema::TypeKind::Real ? Value::real(0)
                                                                                       : Value::integer(0);
    return true;
  }
  if (!step(dom, 2, x.elems[0], y.elems[0], el, out, r)) return false;
  for (std::size_t k = 1; k < x.elems.size(); ++k) {
    Value p, sum;
    if (!step(dom, 2, x.elems[k], y.elems[k], el, p, r)) return false;
    if (!step(dom, 0, out, p, el, sum, r)) return false;
    out = std::move(sum);
  }
  return true;
}

// Element by element over two values of one shape (depth 1: vector, 2: matrix).
bool zip(const ValueDomain& dom, int op, const Value& a, const Value& b, int depth, const sema::Type* el,
         Value& out, LinearOutcome& r) {
  if (depth == 0) return step(dom, op, a, b, el, out, r);
  if (a.kind != ValueKind::Seq || b.kind != ValueKind::Seq || a.elems.size() != b.elems.size()) {
    r = fail("vectors or matrices of different sizes");
    return false;
  }
  std::vector<Value> elems(a.elems.size());
  for (std::size_t k = 0; k < a.elems.size(); ++k)
    if (!zip(dom, op, a.elems[k], b.elems[k], depth - 1, el, elems[k], r)) return false;
  out = Value::seq(std::move(elems));
  return true;
}

// s × every element of v (scalarLeft) or every element × s, keeping the operands' order.
bool scale(const ValueDomain& dom, const Value& s, const Value& v, bool scalarLeft, int depth,
           const sema::Type* el, Value& out, LinearOutcome& r) {
  if (depth == 0) return scalarLeft ? step(dom, 2, s, v, el, out, r) : step(dom, 2, v, s, el, out, r);
  if (v.kind != ValueKind::Seq) {
    r = fail("a vector or matrix that is not a sequence");
    return false;
  }
  std::vector<Value> elems(v.elems.size());
  for (std::size_t k = 0; k < v.elems.size(); ++k)
    if (!scale(dom, s, v.elems[k], scalarLeft, depth - 1, el, elems[k], r)) return false;
  out = Value::seq(std::move(elems));
  return true;
}

}  // namespace

LinearOutcome linearArith(const ValueDomain& dom, int op, const Value& a, const sema::Type* ta, const Value& b,
                          const sema::Type* tb, const sema::Type* result, Value& out) {
  LinearOutcome r;
  const Shape sa = shapeOf(a, ta), sb = shapeOf(b, tb);
  const sema::Type* el = elementType(result);
  auto depth = [](Shape s) { return s == Shape::Matrix ? 2 : s == Shape::Vector ? 1 : 0; };
  if (op == 0 || op == 1) {
    if (sa != sb) return fail("+ and - need two vectors or two matrices of one size");
    zip(dom, op, a, b, depth(sa), el, out, r);
    return r;
  }
  if (op != 2) return fail("only +, - and * apply to vectors and matrices");
  if (sa == Shape::Scalar || sb == Shape::Scalar) {
    const bool left = sa == Shape::Scalar;
    scale(dom, left ? a : b, left ? b : a, left, depth(left ? sb : sa), el, out, r);
    return r;
  }
  if (sa == Shape::Vector && sb == Shape::Vector) {
    dot(dom, a, b, el, out, r);
    return r;
  }
  if (sa == Shape::Vector) return fail("a vector on the left of a matrix");
  // matrix × vector: each row · the vector; matrix × matrix: each row · each column.
  const std::vector<Value> cols = sb == Shape::Matrix ? columnsOf(b) : std::vector<Value>{};
  std::vector<Value> rows;
  for (const Value& row : a.elems) {
    if (sb == Shape::Vector) {
      Value x;
      if (!dot(dom, row, b, el, x, r)) return r;
      rows.push_back(std::move(x));
      continue;
    }
    if (!b.elems.empty() && row.elems.size() != b.elems.size())
      return fail("a product of matrices whose sizes do not match");
    std::vector<Value> entries;
    for (const Value& col : cols) {
      Value x;
      if (!dot(dom, row, col, el, x, r)) return r;
      entries.push_back(std::move(x));
    }
    rows.push_back(Value::seq(std::move(entries)));
  }
  out = Value::seq(std::move(rows));
  return r;
}

LinearOutcome linearNeg(const ValueDomain& dom, const Value& v, const sema::Type* result, Value& out) {
  LinearOutcome r;
  const sema::Type* el = elementType(result);
  if (v.kind != ValueKind::Seq) {
    if (dom.neg(v, el, out) != EvalStatus::Ok) r = fail("cannot negate " + toSourceString(v) + " in this domain");
    return r;
  }
  std::vector<Value> elems(v.elems.size());
  bool saturated = false;
  for (std::size_t k = 0; k < v.elems.size(); ++k) {
    r = linearNeg(dom, v.elems[k], result, elems[k]);
    if (r.status != EvalStatus::Ok) return r;
    // ValueDomain::neg keeps the operand when -x leaves the type: that is saturation
    saturated = saturated || r.saturated ||
                (v.elems[k].kind != ValueKind::Seq && elems[k] == v.elems[k] && v.elems[k].asDouble() != 0);
  }
  r.saturated = saturated;
  out = Value::seq(std::move(elems));
  return r;
}

Value transposeOf(const Value& v, const sema::Type* operand) {
  if (shapeOf(v, operand) == Shape::Vector) return Value::seq({v});  // a vector is one row
  return Value::seq(columnsOf(v));
}

LinearOutcome inverseOf(const ValueDomain& dom, const Value& m, const sema::Type* result, Value& out) {
  LinearOutcome r;
  const std::size_t n = m.elems.size();
  for (const Value& row : m.elems)
    if (row.kind != ValueKind::Seq || row.elems.size() != n) return fail("inverse needs a square matrix");
  // [m | I] reduced to [I | m⁻¹], choosing the largest pivot of each column.
  std::vector<std::vector<double>> a(n, std::vector<double>(2 * n, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) a[i][j] = m.elems[i].elems[j].asDouble();
    a[i][n + i] = 1.0;
  }
  bool singular = false;
  for (std::size_t c = 0; c < n && !singular; ++c) {
    std::size_t p = c;
    for (std::size_t i = c + 1; i < n; ++i)
      if (std::fabs(a[i][c]) > std::fabs(a[p][c])) p = i;
    if (std::fabs(a[p][c]) < 1e-12) {
      singular = true;
      break;
    }
    std::swap(a[p], a[c]);
    const double d = a[c][c];
    for (double& x : a[c]) x /= d;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == c || a[i][c] == 0) continue;
      const double f = a[i][c];
      for (std::size_t j = 0; j < 2 * n; ++j) a[i][j] -= f * a[c][j];
    }
  }
  if (singular && dom.kind() == DomainKind::Concrete) return fail("inverse of a singular matrix");
  // The type checker types an inverse as a matrix of reals; in the finite domain those are the
  // integers of core_real.
  const sema::Type* el = elementType(result);
  std::vector<Value> rows;
  for (std::size_t i = 0; i < n && !singular; ++i) {
    std::vector<Value> entries;
    for (std::size_t j = 0; j < n; ++j) {
      const double x = a[i][n + j] == 0 ? 0.0 : a[i][n + j];  // no -0
      if (dom.kind() == DomainKind::Concrete) {
        if (el && el->kind == sema::TypeKind::Real) {
          entries.push_back(Value::real(x));
          continue;
        }
        // an integer matrix's inverse is a value of its type only when it is integral
        const double whole = std::round(x);
        if (std::fabs(x - whole) > 1e-9 || std::fabs(whole) > 9e15)
          return fail("the inverse has an entry that is not an integer (" + toSourceString(Value::real(x)) +
                      "): declare the matrix's elements real");
        entries.push_back(Value::integer(static_cast<std::int64_t>(whole)));
        continue;
      }
      const double whole = std::round(x);
      if (std::fabs(x - whole) > 1e-9 || std::fabs(whole) > 9e15 ||
          !dom.contains(el, Value::integer(static_cast<std::int64_t>(whole)))) {
        singular = true;  // not a value of the finite type: saturate as a whole
        break;
      }
      entries.push_back(Value::integer(static_cast<std::int64_t>(whole)));
    }
    rows.push_back(Value::seq(std::move(entries)));
  }
  if (singular) {
    r.saturated = true;
    out = m;
    return r;
  }
  out = Value::seq(std::move(rows));
  return r;
}

}  // namespace rc::semantics
