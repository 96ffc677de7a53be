// The function_toolkit's predicates, the relation_toolkit's `funcomp` and the sequence_toolkit's
// `squash` in generated code, computed as the semantics computes them (src/semantics/toolkit.cpp)
// on a set of pairs. The semantics holds every function value as its graph; here a relation is
// its set of pairs already, and a function value (`Fn`) is turned into one by `pairsOf`: its
// pairs, or for one with a lambda or a model function underneath its pairs over the carrier of
// its argument type when that is finite (given as a list); otherwise it has no finite graph in
// the program, and asking for it is a data fault (as comparing it is).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <tuple>

#include "data.h"

namespace robochart {

// A relation (or a set of pairs): itself.
template <typename P, std::size_t N>
const Set<P, N>& pairsOf(const Set<P, N>& r) { return r; }
// A function value given by its pairs: those pairs, sorted as the semantics' set of them.
template <typename A, typename R, std::size_t K>
Set<std::tuple<A, R>, K> pairsOf(const Fn<A, R, K>& f) {
  Set<std::tuple<A, R>, K> out;
  if (!f.isGraph()) {
    dataFault("a function value given by a lambda or a function has no finite graph here (the function_toolkit needs one)");
    return out;
  }
  for (std::size_t k = 0; k < f.graphSize(); ++k) out.insert(f.pair(k));
  return out;
}

// The type of component K of a relation's pairs (the list of a carrier is not deduced from it).
template <std::size_t K, typename R>
using PairPart = typename std::tuple_element<K, typename R::value_type>::type;
template <typename T>
struct Same {
  using type = T;
};

// A function value with the carrier of its argument type at hand (a finite type): one with a
// lambda or a model function underneath has the pairs (x, f(x)) for every x of the carrier where
// it is defined, as the semantics forms a lambda's graph; one given by its pairs, those.
template <typename A, typename R, std::size_t K>
Set<std::tuple<A, R>, K> pairsOf(const Fn<A, R, K>& f, std::initializer_list<typename Same<A>::type> carrier) {
  if (f.isGraph()) return pairsOf(f);
  Set<std::tuple<A, R>, K> out;
  for (const A& x : carrier) {
    R r{};
    if (f.lookup(x, r)) out.insert(std::tuple<A, R>(x, r));
    if (hasDataFault()) break;  // the body has no value at x: neither has the graph
  }
  return out;
}

// No argument with two images: pairs are sorted by their first component, so two such are
// neighbours.
template <typename R>
bool isFunctionGraph(const R& r) {
  const typename R::value_type* before = nullptr;
  for (const auto& p : r) {
    if (before && std::get<0>(*before) == std::get<0>(p)) return false;
    before = &p;
  }
  return true;
}
// A function graph with as many images as pairs.
template <typename R>
bool isInjection(const R& r) {
  if (!isFunctionGraph(r)) return false;
  Set<PairPart<1, R>, R::capacity> images;
  for (const auto& p : r) images.insert(std::get<1>(p));
  return images.size() == r.size();
}
// Every value of `carrier` is component K of some pair (the carrier is a subset of the domain,
// K = 0, or of the range, K = 1).
template <std::size_t K, typename R>
bool covers(const R& r, std::initializer_list<PairPart<K, R>> carrier) {
  for (const auto& x : carrier) {
    bool found = false;
    for (const auto& p : r) found = found || std::get<K>(p) == x;
    if (!found) return false;
  }
  return true;
}
template <typename R>
bool isTotal(const R& r, std::initializer_list<PairPart<0, R>> xs) {
  return isFunctionGraph(r) && covers<0>(r, xs);
}
template <typename R>
bool isTotalInjection(const R& r, std::initializer_list<PairPart<0, R>> xs) {
  return isInjection(r) && covers<0>(r, xs);
}
template <typename R>
bool isSurjection(const R& r, std::initializer_list<PairPart<1, R>> ys) {
  return isFunctionGraph(r) && covers<1>(r, ys);
}
template <typename R>
bool isTotalSurjection(const R& r, std::initializer_list<PairPart<0, R>> xs, std::initializer_list<PairPart<1, R>> ys) {
  return isFunctionGraph(r) && covers<0>(r, xs) && covers<1>(r, ys);
}
template <typename R>
bool isBijection(const R& r, std::initializer_list<PairPart<0, R>> xs, std::initializer_list<PairPart<1, R>> ys) {
  return isInjection(r) && covers<0>(r, xs) && covers<1>(r, ys);
}

// Two sets with an element in common.
template <typename S>
bool meet(const S& a, const S& b) {
  for (const auto& x : a)
    if (b.member(x)) return true;
  return false;
}
// disjoint(f): the sets of two pairs with different labels have nothing in common (the same
// label twice is not compared, as in the semantics).
template <typename R>
bool disjoint(const R& r) {
  for (const auto* p = r.begin(); p != r.end(); ++p)
    for (const auto* q = p + 1; q != r.end(); ++q)
      if (!(std::get<0>(*p) == std::get<0>(*q)) && meet(std::get<1>(*p), std::get<1>(*q))) return false;
  return true;
}
// partitions(f, a): disjoint, and the sets together are a.
template <typename R>
bool partitions(const R& r, const PairPart<1, R>& a) {
  if (!disjoint(r)) return false;
  PairPart<1, R> all;
  for (const auto& p : r)
    for (const auto& x : std::get<1>(p)) all.insert(x);
  return all == a;
}

// squash(f): the images in the order of their arguments (the order of the pairs).
template <typename Out, typename R>
Out squash(const R& r) {
  Out out;
  for (const auto& p : r) out.add(std::get<1>(p));
  return out;
}

}  // namespace robochart
