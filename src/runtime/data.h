// Structured values of generated code (decisions.md §8): sequences, sets and function values
// in fixed arrays (no heap once the program runs), tuples as std::tuple, and their spellings in
// traces and scripts exactly as the semantics prints them (semantics::toEventString): `(1, 2)`
// for tuples and records of several fields, `<1, 2>` for sequences, `{0, 1}` for sets (sorted,
// without duplicates, in the semantics' lexicographic order).
//
// A value that cannot be represented (a sequence longer than its capacity) or an expression the
// model cannot evaluate (an index outside a sequence, a function applied outside its domain) is
// a data fault: the first one is kept here, and the generated Module stops the run with a report
// (exit status 3) before the value is used for a visible event.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "script.h"
#include "text.h"
#include "trace.h"

namespace robochart {

// ---- data faults -----------------------------------------------------------------------------

inline const char*& dataFaultSlot() {
  static const char* why = nullptr;
  return why;
}
inline void dataFault(const char* why) {
  if (!dataFaultSlot()) dataFaultSlot() = why;
}
inline bool hasDataFault() { return dataFaultSlot() != nullptr; }
inline const char* dataFaultReason() { return dataFaultSlot() ? dataFaultSlot() : ""; }

// ---- sequences ---------------------------------------------------------------------------------

template <typename T, std::size_t N>
class Seq {
 public:
  using value_type = T;
  static constexpr std::size_t capacity = N;
  Seq() = default;
  Seq(std::initializer_list<T> items) {
    for (const T& x : items) push(x);
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* begin() const { return items_; }
  const T* end() const { return items_ + size_; }
  void push(const T& x) {
    if (size_ == N) {
      dataFault("a sequence is longer than its capacity (generate --seq-capacity)");
      return;
    }
    items_[size_++] = x;
  }
  void add(const T& x) { push(x); }
  // 1-based, as in RoboChart; outside the sequence the model blocks.
  const T& at(std::int64_t i) const {
    if (i < 1 || static_cast<std::size_t>(i) > size_) {
      dataFault("blocked: an index outside the sequence (the model stops here)");
      return fallback();
    }
    return items_[i - 1];
  }
  T& ref(std::int64_t i) {
    if (i < 1 || static_cast<std::size_t>(i) > size_) {
      dataFault("blocked: an index outside the sequence (the model stops here)");
      static T scratch{};
      return scratch;
    }
    return items_[i - 1];
  }
  friend bool operator==(const Seq& a, const Seq& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator!=(const Seq& a, const Seq& b) { return !(a == b); }
  friend bool operator<(const Seq& a, const Seq& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  static const T& fallback() {
    static const T none{};
    return none;
  }
  T items_[N > 0 ? N : 1] = {};
  std::size_t size_ = 0;
};

template <typename T, std::size_t N>
Seq<T, N> concat(const Seq<T, N>& a, const Seq<T, N>& b) {
  Seq<T, N> out = a;
  for (const T& x : b) out.push(x);
  return out;
}
template <typename T, std::size_t N>
const T& head(const Seq<T, N>& s) { return s.at(1); }
template <typename T, std::size_t N>
const T& last(const Seq<T, N>& s) { return s.at(static_cast<std::int64_t>(s.size())); }
template <typename T, std::size_t N>
Seq<T, N> tail(const Seq<T, N>& s) {
  if (s.empty()) dataFault("blocked: tail of the empty sequence (the model stops here)");
  Seq<T, N> out;
  for (std::size_t k = 1; k < s.size(); ++k) out.push(*(s.begin() + k));
  return out;
}
template <typename T, std::size_t N>
Seq<T, N> front(const Seq<T, N>& s) {
  if (s.empty()) dataFault("blocked: front of the empty sequence (the model stops here)");
  Seq<T, N> out;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) out.push(*(s.begin() + k));
  return out;
}
template <typename T, std::size_t N>
Seq<T, N> reverse(const Seq<T, N>& s) {
  Seq<T, N> out;
  for (std::size_t k = s.size(); k-- > 0;) out.push(*(s.begin() + k));
  return out;
}
template <typename T, std::size_t N>
bool contains(const Seq<T, N>& s, const T& x) { return std::find(s.begin(), s.end(), x) != s.end(); }

// ---- sets ----------------------------------------------------------------------------------------

// Sorted and without duplicates, as the semantics keeps them.
template <typename T, std::size_t N>
class Set {
 public:
  using value_type = T;
  static constexpr std::size_t capacity = N;
  Set() = default;
  Set(std::initializer_list<T> items) {
    for (const T& x : items) insert(x);
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* begin() const { return items_; }
  const T* end() const { return items_ + size_; }
  bool member(const T& x) const { return std::binary_search(begin(), end(), x); }
  void insert(const T& x) {
    T* at = std::lower_bound(items_, items_ + size_, x);
    if (at != items_ + size_ && *at == x) return;
    if (size_ == N) {
      dataFault("a set is larger than its capacity (generate --seq-capacity)");
      return;
    }
    for (T* p = items_ + size_; p != at; --p) *p = *(p - 1);
    *at = x;
    ++size_;
  }
  void add(const T& x) { insert(x); }
  friend bool operator==(const Set& a, const Set& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator!=(const Set& a, const Set& b) { return !(a == b); }
  friend bool operator<(const Set& a, const Set& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  T items_[N > 0 ? N : 1] = {};
  std::size_t size_ = 0;
};

template <typename T, std::size_t N>
Set<T, N> setUnion(const Set<T, N>& a, const Set<T, N>& b) {
  Set<T, N> out = a;
  for (const T& x : b) out.insert(x);
  return out;
}
template <typename T, std::size_t N>
Set<T, N> setInter(const Set<T, N>& a, const Set<T, N>& b) {
  Set<T, N> out;
  for (const T& x : a)
    if (b.member(x)) out.insert(x);
  return out;
}
template <typename T, std::size_t N>
Set<T, N> setDiff(const Set<T, N>& a, const Set<T, N>& b) {
  Set<T, N> out;
  for (const T& x : a)
    if (!b.member(x)) out.insert(x);
  return out;
}
template <typename T, std::size_t N>
bool subsetEq(const Set<T, N>& a, const Set<T, N>& b) {
  for (const T& x : a)
    if (!b.member(x)) return false;
  return true;
}
template <typename T, std::size_t N>
bool contains(const Set<T, N>& s, const T& x) { return s.member(x); }
template <typename T, std::size_t N>
Set<T, N> elems(const Seq<T, N>& s) {
  Set<T, N> out;
  for (const T& x : s) out.insert(x);
  return out;
}

// ---- function values -------------------------------------------------------------------------

// A function value `A -> R`: a base (a lambda of the model or one of its functions, as a plain
// function pointer: no captured state) and up to K overriding pairs (`override(f, {(| a, r |)})`).
template <typename A, typename R, std::size_t K>
class Fn {
 public:
  using Base = bool (*)(const A&, R&);
  Fn() = default;
  explicit Fn(Base base) : base_(base) {}
  // A function given by its graph (a constant's value: a set of pairs), without a base.
  static Fn graph(std::initializer_list<std::tuple<A, R>> pairs) {
    Fn out;
    for (const auto& p : pairs) out.set(std::get<0>(p), std::get<1>(p));
    return out;
  }
  bool lookup(const A& a, R& out) const {
    for (std::size_t k = size_; k-- > 0;)
      if (keys_[k] == a) {
        out = values_[k];
        return true;
      }
    return base_ && base_(a, out);
  }
  R operator()(const A& a) const {
    R out{};
    if (!lookup(a, out)) dataFault("blocked: a function applied outside its domain (the model stops here)");
    return out;
  }
  // Overrides are kept sorted by argument, so a graph has one representation (as the
  // semantics' set of pairs).
  void set(const A& a, const R& r) {
    std::size_t k = 0;
    while (k < size_ && keys_[k] < a) ++k;
    if (k < size_ && keys_[k] == a) {
      values_[k] = r;
      return;
    }
    if (size_ == K) {
      dataFault("a function value has more overrides than its capacity (generate --seq-capacity)");
      return;
    }
    for (std::size_t j = size_; j > k; --j) {
      keys_[j] = keys_[j - 1];
      values_[j] = values_[j - 1];
    }
    keys_[k] = a;
    values_[k] = r;
    ++size_;
  }
  // Given by its graph alone (no lambda or function of the model underneath).
  bool isGraph() const { return base_ == nullptr; }
  std::size_t graphSize() const { return size_; }
  std::tuple<A, R> pair(std::size_t k) const { return {keys_[k], values_[k]}; }

  // Two graphs compare as the semantics' sets of pairs. A value with a lambda or function
  // underneath has no finite graph here: comparing it is a data fault, not a guess.
  friend bool operator==(const Fn& a, const Fn& b) { return comparable(a, b) && samePairs(a, b); }
  friend bool operator!=(const Fn& a, const Fn& b) { return !(a == b); }
  friend bool operator<(const Fn& a, const Fn& b) { return comparable(a, b) && fewerPairs(a, b); }

 private:
  static bool comparable(const Fn& a, const Fn& b) {
    if (a.isGraph() && b.isGraph()) return true;
    dataFault("a function value given by a lambda or a function is compared: only function values given by their pairs can be");
    return false;
  }
  static bool samePairs(const Fn& x, const Fn& y) {
    if (x.size_ != y.size_) return false;
    for (std::size_t k = 0; k < x.size_; ++k)
      if (!(x.keys_[k] == y.keys_[k]) || !(x.values_[k] == y.values_[k])) return false;
    return true;
  }
  // The pairs in order, compared lexicographically (as the semantics orders sets of pairs).
  static bool fewerPairs(const Fn& x, const Fn& y) {
    for (std::size_t k = 0; k < x.size_ && k < y.size_; ++k) {
      if (x.keys_[k] < y.keys_[k]) return true;
      if (y.keys_[k] < x.keys_[k]) return false;
      if (x.values_[k] < y.values_[k]) return true;
      if (y.values_[k] < x.values_[k]) return false;
    }
    return x.size_ < y.size_;
  }

  Base base_ = nullptr;
  A keys_[K > 0 ? K : 1] = {};
  R values_[K > 0 ? K : 1] = {};
  std::size_t size_ = 0;
};

// override(f, g) with g a set of pairs: g's pairs win.
template <typename A, typename R, std::size_t K, std::size_t N>
Fn<A, R, K> override(const Fn<A, R, K>& f, const Set<std::tuple<A, R>, N>& pairs) {
  Fn<A, R, K> out = f;
  for (const auto& p : pairs) out.set(std::get<0>(p), std::get<1>(p));
  return out;
}

// ---- set comprehensions ----------------------------------------------------------------------

// `{x : T | P}` as the predicate P: it is only asked whether a value belongs to it (`in`,
// `member`, `filter`), which is what the model's set over the carrier of T answers (every value
// a program holds is in its type's carrier). P is a plain function: what it reads from outside
// is copied when the set is formed (cpp_expr.cpp, captures).
template <typename T>
class SetWhere {
 public:
  using value_type = T;
  using Pred = bool (*)(const T&);
  SetWhere() = default;
  explicit SetWhere(Pred pred) : pred_(pred) {}
  bool member(const T& x) const { return pred_ && pred_(x); }

 private:
  Pred pred_ = nullptr;
};
template <typename T>
bool contains(const SetWhere<T>& s, const T& x) { return s.member(x); }

// The toolkit's filter(s, a): the elements of s in a, in order.
template <typename T, std::size_t N, typename S>
Seq<T, N> filter(const Seq<T, N>& s, const S& a) {
  Seq<T, N> out;
  for (const T& x : s)
    if (a.member(x)) out.push(x);
  return out;
}

// The toolkit's range(x, y): <x, x + 1, ..., y> (empty when y < x).
template <typename S, typename I>
S range(I lo, I hi) {
  S out;
  for (I k = lo; k <= hi && !hasDataFault(); ++k) out.push(static_cast<typename S::value_type>(k));
  return out;
}

// ---- numeric conversions of structured values (native mode) -----------------------------------

// A value where one of a wider numeric type is wanted (`Seq(nat)` where `Seq(real)` is): element
// by element, as RoboChart's subtyping nat ⊑ int ⊑ real allows.
template <typename To, typename From>
struct Convert {
  static To get(const From& x) { return static_cast<To>(x); }
};
template <typename To, typename From>
To convert(const From& x) {
  if constexpr (std::is_same<To, From>::value) return x;
  else return Convert<To, From>::get(x);
}
template <typename B, std::size_t M, typename A, std::size_t N>
struct Convert<Seq<B, M>, Seq<A, N>> {
  static Seq<B, M> get(const Seq<A, N>& x) {
    Seq<B, M> out;
    for (const A& a : x) out.push(convert<B>(a));
    return out;
  }
};
template <typename B, std::size_t M, typename A, std::size_t N>
struct Convert<Set<B, M>, Set<A, N>> {
  static Set<B, M> get(const Set<A, N>& x) {
    Set<B, M> out;
    for (const A& a : x) out.insert(convert<B>(a));
    return out;
  }
};
template <typename... B, typename... A>
struct Convert<std::tuple<B...>, std::tuple<A...>> {
  static std::tuple<B...> get(const std::tuple<A...>& x) {
    return std::apply([](const A&... a) { return std::tuple<B...>(convert<B>(a)...); }, x);
  }
};

// ---- default values (semantics.md §3) -------------------------------------------------------

// The default of a type, for generic code (a type parameter's default): 0, `true`, the first
// literal, empty containers; a record's fields their defaults (the generated struct's members);
// tuples component-wise.
template <typename T>
struct DefaultOf {
  static T get() { return T{}; }
};
template <>
struct DefaultOf<bool> {
  static bool get() { return true; }
};
template <typename... T>
struct DefaultOf<std::tuple<T...>> {
  static std::tuple<T...> get() { return std::tuple<T...>(DefaultOf<T>::get()...); }
};
template <typename T>
T defaultValue() { return DefaultOf<T>::get(); }

// ---- spellings in traces -------------------------------------------------------------------------

template <typename T, std::size_t N>
void writeValue(EventText& e, const Seq<T, N>& s);
template <typename T, std::size_t N>
void writeValue(EventText& e, const Set<T, N>& s);
template <typename... T>
void writeValue(EventText& e, const std::tuple<T...>& t);
template <typename A, typename R, std::size_t K>
void writeValue(EventText& e, const Fn<A, R, K>& f);

template <typename It>
void writeJoined(EventText& e, It from, It to) {
  for (It it = from; it != to; ++it) {
    if (it != from) e.append(", ");
    writeValue(e, *it);
  }
}
template <typename T, std::size_t N>
void writeValue(EventText& e, const Seq<T, N>& s) {
  e.append("<");
  writeJoined(e, s.begin(), s.end());
  e.append(">");
}
template <typename T, std::size_t N>
void writeValue(EventText& e, const Set<T, N>& s) {
  e.append("{");
  writeJoined(e, s.begin(), s.end());
  e.append("}");
}
// `(a, b)`; a record of one field is spelled as that field's value.
template <typename First, typename... Rest>
void writeFields(EventText& e, const First& first, const Rest&... rest) {
  if (sizeof...(Rest) == 0) {
    writeValue(e, first);
    return;
  }
  e.append("(");
  writeValue(e, first);
  ((e.append(", "), writeValue(e, rest)), ...);
  e.append(")");
}
template <typename... T>
void writeValue(EventText& e, const std::tuple<T...>& t) {
  std::apply([&e](const auto&... x) { writeFields(e, x...); }, t);
}
// A function value as the semantics spells it: its graph `{(a, r), ...}`. One with a lambda or
// a function underneath has no finite graph here (a data fault; the pairs known are written).
template <typename A, typename R, std::size_t K>
void writeValue(EventText& e, const Fn<A, R, K>& f) {
  if (!f.isGraph()) dataFault("a function value given by a lambda or a function is written: only function values given by their pairs can be");
  e.append("{");
  for (std::size_t k = 0; k < f.graphSize(); ++k) {
    if (k) e.append(", ");
    writeValue(e, f.pair(k));
  }
  e.append("}");
}
template <typename T>
void appendValue(EventText& e, const T& v) {
  e.append(".");
  writeValue(e, v);
}

// ---- spellings in scripts --------------------------------------------------------------------

// The parts of `text` separated by `sep` (a comma, or the dot between a constructor's fields)
// outside brackets and strings, spaces around them dropped; false when there are more than `max`.
inline bool splitParts(TextSpan text, TextSpan* parts, std::size_t max, std::size_t& count, char sep = ',') {
  count = 0;
  int depth = 0;
  bool quoted = false;  // inside a string ("a, b" is one part)
  const char* start = text.begin;
  for (const char* p = text.begin;; ++p) {
    if (p != text.end && *p == '"') quoted = !quoted;
    if (quoted && p != text.end) continue;
    if (p == text.end || (*p == sep && depth == 0)) {
      if (count == max) return false;
      parts[count++] = trimmed(TextSpan{start, p});
      if (p == text.end) break;
      start = p + 1;
      continue;
    }
    if (*p == '(' || *p == '<' || *p == '{') ++depth;
    if (*p == ')' || *p == '>' || *p == '}') --depth;
  }
  return true;
}
// The inside of `open … close`, or false.
inline bool inside(TextSpan text, char open, char close, TextSpan& out) {
  text = trimmed(text);
  if (text.end - text.begin < 2 || *text.begin != open || *(text.end - 1) != close) return false;
  out = trimmed(TextSpan{text.begin + 1, text.end - 1});
  return true;
}

template <typename T, std::size_t N>
bool parseText(TextSpan text, Seq<T, N>& out);
template <typename T, std::size_t N>
bool parseText(TextSpan text, Set<T, N>& out);
template <typename... T>
bool parseText(TextSpan text, std::tuple<T...>& out);
template <typename A, typename R, std::size_t K>
bool parseText(TextSpan text, Fn<A, R, K>& out);

template <typename C, std::size_t N>
bool parseElements(TextSpan text, char open, char close, C& out) {
  TextSpan body;
  if (!inside(text, open, close, body)) return false;
  out = C{};
  if (body.begin == body.end) return true;
  TextSpan parts[N + 1];
  std::size_t count = 0;
  if (!splitParts(body, parts, N, count)) return false;
  for (std::size_t k = 0; k < count; ++k) {
    typename C::value_type x{};
    if (!parseText(parts[k], x)) return false;
    out.add(x);
  }
  return true;
}
template <typename T, std::size_t N>
bool parseText(TextSpan text, Seq<T, N>& out) { return parseElements<Seq<T, N>, N>(text, '<', '>', out); }
template <typename T, std::size_t N>
bool parseText(TextSpan text, Set<T, N>& out) { return parseElements<Set<T, N>, N>(text, '{', '}', out); }

// `(a, b)` into the fields; a single field is its value alone.
template <typename... T>
bool parseFields(TextSpan text, T&... fields) {
  constexpr std::size_t n = sizeof...(T);
  TextSpan parts[n + 1];
  std::size_t count = 0;
  if (n == 1) {
    parts[0] = trimmed(text);
  } else {
    TextSpan body;
    if (!inside(text, '(', ')', body) || !splitParts(body, parts, n, count) || count != n) return false;
  }
  std::size_t k = 0;
  return (parseText(parts[k++], fields) && ...);
}
template <typename... T>
bool parseText(TextSpan text, std::tuple<T...>& out) {
  return std::apply([&text](auto&... x) { return parseFields(text, x...); }, out);
}

// ---- enumeration literals with parameters (datatype constructors) ------------------------------

// Their arguments follow the literal's name as fields, as the semantics spells them:
// `Pkg_Cmd_turn.2.false`.
template <typename... T>
void writeArguments(EventText& e, const std::tuple<T...>& args) {
  std::apply([&e](const auto&... x) { ((e.append("."), writeValue(e, x)), ...); }, args);
}
// `text` is one of `names` followed by a dot: `rest` is what follows.
inline bool constructorArguments(TextSpan text, std::initializer_list<const char*> names, TextSpan& rest) {
  text = trimmed(text);
  for (const char* name : names) {
    const char* p = text.begin;
    const char* n = name;
    for (; *n && p != text.end && *p == *n; ++p, ++n) {
    }
    if (*n || p == text.end || *p != '.') continue;
    rest = TextSpan{p + 1, text.end};
    return true;
  }
  return false;
}
// The fields after the name; one argument takes all of it (a real's own dot stays in it).
template <typename... T>
bool parseArguments(TextSpan text, std::tuple<T...>& out) {
  constexpr std::size_t n = sizeof...(T);
  TextSpan parts[n + 1];
  std::size_t count = 1;
  parts[0] = trimmed(text);
  if (n > 1 && (!splitParts(text, parts, n, count, '.') || count != n)) return false;
  std::size_t k = 0;
  return std::apply([&](auto&... x) { return (parseText(parts[k++], x) && ...); }, out);
}
// A function value in a script: its graph `{(a, r), ...}`; false for two pairs with one argument.
template <typename A, typename R, std::size_t K>
bool parseText(TextSpan text, Fn<A, R, K>& out) {
  Set<std::tuple<A, R>, K> pairs;
  if (!parseText(text, pairs)) return false;
  out = Fn<A, R, K>{};
  for (const auto& p : pairs) {
    R seen{};
    if (out.lookup(std::get<0>(p), seen)) return false;
    out.set(std::get<0>(p), std::get<1>(p));
  }
  return true;
}
template <typename T>
bool parseScriptValue(const std::string& text, T& out) {
  return parseText(TextSpan{text.data(), text.data() + text.size()}, out);
}

// ---- helpers for exact-mode range checks -------------------------------------------------------

template <typename C, typename P>
bool allOf(const C& c, P p) {
  for (const auto& x : c)
    if (!p(x)) return false;
  return true;
}

}  // namespace robochart

// Vectors and matrices build on the spellings above.
#include "linear.h"
// Relations are sets of pairs with the relation_toolkit's functions.
#include "relations.h"
// The rest of the set and sequence toolkits that generated code computes.
#include "toolkit_more.h"
// The function_toolkit's predicates, funcomp and squash, on sets of pairs.
#include "function_toolkit.h"
