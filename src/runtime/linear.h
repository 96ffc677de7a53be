// Vectors and matrices of generated code (language.md §3, §8): `vector(T, n)` is
// std::array<T, n> and `matrix(T, r, c)` std::array<std::array<T, c>, r> (its rows). Traces
// and scripts spell them as the semantics does (semantics/vector_values.h): as sequences,
// `<1, 2>`, and a matrix as the sequence of its rows, `<<1, 2>, <3, 4>>`.
//
// The arithmetic takes its scalar operations as arguments, so one definition serves both type
// modes: native code passes plain or checked operations, exact code robochart::exact's
// saturating ones, and every element — every partial sum of a dot product too — saturates as
// in the checker.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "data.h"

namespace robochart {

template <typename T>
struct IsArray : std::false_type {};
template <typename T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

// ---- spellings, conversions and defaults --------------------------------------------------------

template <typename T, std::size_t N>
void writeValue(EventText& e, const std::array<T, N>& v) {
  e.append("<");
  writeJoined(e, v.begin(), v.end());
  e.append(">");
}
// Exactly N elements: `<1, 2, 3>` is not a vector(T, 2).
template <typename T, std::size_t N>
bool parseText(TextSpan text, std::array<T, N>& out) {
  TextSpan body;
  if (!inside(text, '<', '>', body)) return false;
  if (N == 0) return body.begin == body.end;
  TextSpan parts[N + 1];
  std::size_t count = 0;
  if (!splitParts(body, parts, N, count) || count != N) return false;
  for (std::size_t k = 0; k < N; ++k)
    if (!parseText(parts[k], out[k])) return false;
  return true;
}
template <typename B, typename A, std::size_t N>
struct Convert<std::array<B, N>, std::array<A, N>> {
  static std::array<B, N> get(const std::array<A, N>& x) {
    std::array<B, N> out{};
    for (std::size_t k = 0; k < N; ++k) out[k] = convert<B>(x[k]);
    return out;
  }
};
// Element by element (a boolean element starts true, semantics.md §3).
template <typename T, std::size_t N>
struct DefaultOf<std::array<T, N>> {
  static std::array<T, N> get() {
    std::array<T, N> out{};
    for (auto& x : out) x = DefaultOf<T>::get();
    return out;
  }
};

namespace linear {

// v[i], 1-based as in RoboChart; outside the vector the model blocks (a data fault here).
template <typename T, std::size_t N>
const T& at(const std::array<T, N>& v, std::int64_t i) {
  if (i < 1 || static_cast<std::size_t>(i) > N) {
    dataFault("blocked: an index outside the vector or matrix (the model stops here)");
    static const T none{};
    return none;
  }
  return v[static_cast<std::size_t>(i - 1)];
}
template <typename T, std::size_t N>
T& ref(std::array<T, N>& v, std::int64_t i) {
  if (i < 1 || static_cast<std::size_t>(i) > N) {
    dataFault("blocked: an index outside the vector or matrix (the model stops here)");
    static T scratch{};
    return scratch;
  }
  return v[static_cast<std::size_t>(i - 1)];
}

// op on corresponding elements of two values of one shape (scalars, vectors or matrices).
template <typename A, typename B, typename Op>
auto zip(const A& a, const B& b, Op op) {
  if constexpr (IsArray<A>::value) {
    using E = decltype(zip(a[0], b[0], op));
    std::array<E, std::tuple_size<A>::value> out{};
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = zip(a[k], b[k], op);
    return out;
  } else {
    return op(a, b);
  }
}

// f on every element (negation; scaling by a scalar the lambda holds).
template <typename A, typename F>
auto map(const A& a, F f) {
  if constexpr (IsArray<A>::value) {
    using E = decltype(map(a[0], f));
    std::array<E, std::tuple_size<A>::value> out{};
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = map(a[k], f);
    return out;
  } else {
    return f(a);
  }
}

// Σ a_k·b_k, left to right: add(…add(mul(a1, b1), mul(a2, b2))…, mul(an, bn)).
template <typename A, typename B, std::size_t N, typename Mul, typename Add>
auto dot(const std::array<A, N>& a, const std::array<B, N>& b, Mul mul, Add add) {
  using R = decltype(mul(a[0], b[0]));
  if constexpr (N == 0) {
    return R{};
  } else {
    R acc = mul(a[0], b[0]);
    for (std::size_t k = 1; k < N; ++k) acc = add(acc, mul(a[k], b[k]));
    return acc;
  }
}

// m · v: each row · v.
template <typename A, typename B, std::size_t R, std::size_t C, typename Mul, typename Add>
auto matVec(const std::array<std::array<A, C>, R>& m, const std::array<B, C>& v, Mul mul, Add add) {
  std::array<decltype(dot(m[0], v, mul, add)), R> out{};
  for (std::size_t i = 0; i < R; ++i) out[i] = dot(m[i], v, mul, add);
  return out;
}

template <typename T, std::size_t R, std::size_t C>
std::array<std::array<T, R>, C> transpose(const std::array<std::array<T, C>, R>& m) {
  std::array<std::array<T, R>, C> out{};
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) out[j][i] = m[i][j];
  return out;
}
// A vector is a one-row matrix (the type checker types transpose(v) so).
template <typename T, std::size_t N>
std::array<std::array<T, N>, 1> transpose(const std::array<T, N>& v) {
  return {v};
}

// a · b: each row of a · each column of b.
template <typename A, typename B, std::size_t R, std::size_t K, std::size_t C, typename Mul, typename Add>
auto matMat(const std::array<std::array<A, K>, R>& a, const std::array<std::array<B, C>, K>& b, Mul mul, Add add) {
  const auto cols = transpose(b);
  std::array<std::array<decltype(dot(a[0], cols[0], mul, add)), C>, R> out{};
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) out[i][j] = dot(a[i], cols[j], mul, add);
  return out;
}

// m⁻¹ by Gauss–Jordan elimination with the largest pivot, in long double; false when m is
// singular.
template <typename T, std::size_t N>
bool invert(const std::array<std::array<T, N>, N>& m, std::array<std::array<long double, N>, N>& out) {
  long double a[N][2 * N];
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < 2 * N; ++j)
      a[i][j] = j < N ? static_cast<long double>(m[i][j]) : (j - N == i ? 1.0L : 0.0L);
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t p = c;
    for (std::size_t i = c + 1; i < N; ++i)
      if (std::fabs(a[i][c]) > std::fabs(a[p][c])) p = i;
    if (std::fabs(a[p][c]) < 1e-12L) return false;
    for (std::size_t j = 0; j < 2 * N; ++j) std::swap(a[p][j], a[c][j]);
    const long double d = a[c][c];
    for (std::size_t j = 0; j < 2 * N; ++j) a[c][j] /= d;
    for (std::size_t i = 0; i < N; ++i) {
      if (i == c || a[i][c] == 0) continue;
      const long double f = a[i][c];
      for (std::size_t j = 0; j < 2 * N; ++j) a[i][j] -= f * a[c][j];
    }
  }
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) out[i][j] = a[i][N + j] == 0 ? 0.0L : a[i][N + j];
  return true;
}

// Native: the inverse with entries of type R; a singular matrix has none, nor has an integer
// matrix whose inverse is not integral, as in the semantics' concrete replay: a data fault.
template <typename R, typename T, std::size_t N>
std::array<std::array<R, N>, N> inverseNative(const std::array<std::array<T, N>, N>& m) {
  std::array<std::array<long double, N>, N> x{};
  std::array<std::array<R, N>, N> out{};
  if (!invert(m, x)) {
    dataFault("inverse of a singular matrix (the model has no value here)");
    return out;
  }
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      // an integer matrix's inverse must be integral, as the semantics' replay requires
      if (!std::is_floating_point<R>::value && std::fabs(x[i][j] - std::round(x[i][j])) > 1e-9L) {
        dataFault("the inverse has an entry that is not an integer (the model has no value here)");
        return out;
      }
      if (std::is_unsigned<R>::value && x[i][j] < -1e-9L) {
        dataFault("blocked: a negative value for a nat (the model stops here)");
        return out;
      }
      out[i][j] = static_cast<R>(std::is_floating_point<R>::value ? x[i][j] : std::round(x[i][j]));
    }
  return out;
}

// Exact: integers in [lo, hi]; an inverse with another entry, or none, saturates — the result
// is the operand, as the checker's inverseOf does.
template <std::size_t N>
std::array<std::array<std::int64_t, N>, N> inverseExact(const std::array<std::array<std::int64_t, N>, N>& m,
                                                        std::int64_t lo, std::int64_t hi) {
  std::array<std::array<long double, N>, N> x{};
  if (!invert(m, x)) return m;
  std::array<std::array<std::int64_t, N>, N> out{};
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      const long double whole = std::round(x[i][j]);
      if (std::fabs(x[i][j] - whole) > 1e-9L || whole < static_cast<long double>(lo) ||
          whole > static_cast<long double>(hi))
        return m;
      out[i][j] = static_cast<std::int64_t>(whole);
    }
  return out;
}

}  // namespace linear
}  // namespace robochart
