// The toolkit functions, one small lambda each over the value representation.
#include "semantics/toolkit.h"

#include <algorithm>
#include <functional>
#include <map>

namespace rc::semantics {

namespace {

using Args = std::vector<Value>;

bool member(const Value& set, const Value& v) {
  return std::binary_search(set.elems.begin(), set.elems.end(), v);
}

Value setUnion(const Value& a, const Value& b) {
  std::vector<Value> e = a.elems;
  e.insert(e.end(), b.elems.begin(), b.elems.end());
  return Value::set(std::move(e));
}
Value setInter(const Value& a, const Value& b) {
  std::vector<Value> e;
  for (const Value& x : a.elems)
    if (member(b, x)) e.push_back(x);
  return Value::set(std::move(e));
}
Value setDiff(const Value& a, const Value& b) {
  std::vector<Value> e;
  for (const Value& x : a.elems)
    if (!member(b, x)) e.push_back(x);
  return Value::set(std::move(e));
}
bool subsetEq(const Value& a, const Value& b) {
  for (const Value& x : a.elems)
    if (!member(b, x)) return false;
  return true;
}

Value pair(Value a, Value b) { return Value::tuple({std::move(a), std::move(b)}); }

Value domOf(const Value& r) {
  std::vector<Value> e;
  for (const Value& p : r.elems) e.push_back(p.elems[0]);
  return Value::set(std::move(e));
}
Value ranOf(const Value& r) {
  std::vector<Value> e;
  for (const Value& p : r.elems) e.push_back(p.elems[1]);
  return Value::set(std::move(e));
}
Value relComp(const Value& r, const Value& s) {
  std::vector<Value> e;
  for (const Value& p : r.elems)
    for (const Value& q : s.elems)
      if (p.elems[1] == q.elems[0]) e.push_back(pair(p.elems[0], q.elems[1]));
  return Value::set(std::move(e));
}
Value trClosure(const Value& r) {
  Value c = r;
  for (;;) {
    Value next = setUnion(c, relComp(c, r));
    if (next == c) return c;
    c = std::move(next);
  }
}
bool isFunctionGraph(const Value& f) {
  for (size_t k = 1; k < f.elems.size(); ++k)
    if (f.elems[k - 1].elems[0] == f.elems[k].elems[0]) return false;
  return true;
}
bool isInjective(const Value& f) {
  Value r = ranOf(f);
  return isFunctionGraph(f) && r.elems.size() == f.elems.size();
}
bool isPairSet(const Value& v) {
  if (v.kind != ValueKind::Set) return false;
  for (const Value& p : v.elems)
    if (p.kind != ValueKind::Tuple || p.elems.size() != 2) return false;
  return true;
}

struct Context {
  const ToolkitCall& call;
  Value& out;
  std::string& message;

  const Value& arg(size_t k) const { return call.args[k]; }
  const sema::Type* argType(size_t k) const { return k < call.argTypes.size() ? call.argTypes[k] : nullptr; }
  EvalStatus ok(Value v) {
    out = std::move(v);
    return EvalStatus::Ok;
  }
  EvalStatus blocked(std::string m) {
    message = call.name + ": " + std::move(m);
    return EvalStatus::Blocked;
  }
  EvalStatus error(std::string m) {
    message = call.name + ": " + std::move(m);
    return EvalStatus::Error;
  }
  // The carrier of argument k's component `c` of a Function/Relation type (0 = source, 1 = target).
  const std::vector<Value>* side(const sema::Type* t, size_t c) {
    if (!t || (t->kind != sema::TypeKind::Function && t->kind != sema::TypeKind::Relation) || t->args.size() != 2) {
      message = call.name + ": the static type of the argument is not a function type";
      return nullptr;
    }
    std::string why;
    const auto* carrier = call.domain.carrier(t->args[c], &why);
    if (!carrier) message = call.name + ": " + why;
    return carrier;
  }
};

using Impl = std::function<EvalStatus(Context&)>;

const std::map<std::string, std::pair<size_t, Impl>>& table() {
  static const std::map<std::string, std::pair<size_t, Impl>> t = {
      // set_toolkit
      {"notin", {2, [](Context& c) { return c.ok(Value::boolean(!member(c.arg(1), c.arg(0)))); }}},
      {"subseteq", {2, [](Context& c) { return c.ok(Value::boolean(subsetEq(c.arg(0), c.arg(1)))); }}},
      {"subset", {2, [](Context& c) {
         return c.ok(Value::boolean(subsetEq(c.arg(0), c.arg(1)) && c.arg(0).elems.size() < c.arg(1).elems.size()));
       }}},
      {"union", {2, [](Context& c) { return c.ok(setUnion(c.arg(0), c.arg(1))); }}},
      {"inter", {2, [](Context& c) { return c.ok(setInter(c.arg(0), c.arg(1))); }}},
      {"diff", {2, [](Context& c) { return c.ok(setDiff(c.arg(0), c.arg(1))); }}},
      {"symetric_diff", {2, [](Context& c) {
         return c.ok(setUnion(setDiff(c.arg(0), c.arg(1)), setDiff(c.arg(1), c.arg(0))));
       }}},
      {"Union", {1, [](Context& c) {
         Value u = Value::set({});
         for (const Value& s : c.arg(0).elems) u = setUnion(u, s);
         return c.ok(u);
       }}},
      {"Inter", {1, [](Context& c) {
         if (c.arg(0).elems.empty()) return c.blocked("the intersection of no sets is not finite");
         Value u = c.arg(0).elems[0];
         for (const Value& s : c.arg(0).elems) u = setInter(u, s);
         return c.ok(u);
       }}},
      // relation_toolkit
      {"first", {1, [](Context& c) { return c.ok(c.arg(0).elems.at(0)); }}},
      {"second", {1, [](Context& c) { return c.ok(c.arg(0).elems.at(1)); }}},
      {"maplet", {2, [](Context& c) { return c.ok(pair(c.arg(0), c.arg(1))); }}},
      {"dom", {1, [](Context& c) { return c.ok(domOf(c.arg(0))); }}},
      {"ran", {1, [](Context& c) { return c.ok(ranOf(c.arg(0))); }}},
      {"id", {0, [](Context& c) {
         const auto* xs = c.side(c.call.resultType, 0);
         if (!xs) return EvalStatus::Error;
         std::vector<Value> e;
         for (const Value& x : *xs) e.push_back(pair(x, x));
         return c.ok(Value::set(std::move(e)));
       }}},
      {"relcomp", {2, [](Context& c) { return c.ok(relComp(c.arg(0), c.arg(1))); }}},
      {"funcomp", {2, [](Context& c) { return c.ok(relComp(c.arg(1), c.arg(0))); }}},
      {"dres", {2, [](Context& c) {
         std::vector<Value> e;
         for (const Value& p : c.arg(1).elems)
           if (member(c.arg(0), p.elems[0])) e.push_back(p);
         return c.ok(Value::set(std::move(e)));
       }}},
      {"rres", {2, [](Context& c) {
         std::vector<Value> e;
         for (const Value& p : c.arg(0).elems)
           if (member(c.arg(1), p.elems[1])) e.push_back(p);
         return c.ok(Value::set(std::move(e)));
       }}},
      {"dsub", {2, [](Context& c) {
         std::vector<Value> e;
         for (const Value& p : c.arg(1).elems)
           if (!member(c.arg(0), p.elems[0])) e.push_back(p);
         return c.ok(Value::set(std::move(e)));
       }}},
      {"rsub", {2, [](Context& c) {
         std::vector<Value> e;
         for (const Value& p : c.arg(0).elems)
           if (!member(c.arg(1), p.elems[1])) e.push_back(p);
         return c.ok(Value::set(std::move(e)));
       }}},
      {"rinv", {1, [](Context& c) {
         std::vector<Value> e;
         for (const Value& p : c.arg(0).elems) e.push_back(pair(p.elems[1], p.elems[0]));
         return c.ok(Value::set(std::move(e)));
       }}},
      {"rimage", {2, [](Context& c) {
         std::vector<Value> e;
         for (const Value& p : c.arg(0).elems)
           if (member(c.arg(1), p.elems[0])) e.push_back(p.elems[1]);
         return c.ok(Value::set(std::move(e)));
       }}},
      {"override", {2, [](Context& c) {
         Value d = domOf(c.arg(1));
         std::vector<Value> e;
         for (const Value& p : c.arg(0).elems)
           if (!member(d, p.elems[0])) e.push_back(p);
         e.insert(e.end(), c.arg(1).elems.begin(), c.arg(1).elems.end());
         return c.ok(Value::set(std::move(e)));
       }}},
      {"tr_closure", {1, [](Context& c) { return c.ok(trClosure(c.arg(0))); }}},
      {"refl_tr_closure", {1, [](Context& c) {
         const auto* xs = c.side(c.argType(0), 0);
         if (!xs) return EvalStatus::Error;
         std::vector<Value> e;
         for (const Value& x : *xs) e.push_back(pair(x, x));
         return c.ok(setUnion(trClosure(c.arg(0)), Value::set(std::move(e))));
       }}},
      // function_toolkit
      {"isTotal", {1, [](Context& c) {
         const auto* xs = c.side(c.argType(0), 0);
         if (!xs) return EvalStatus::Error;
         return c.ok(Value::boolean(isFunctionGraph(c.arg(0)) && subsetEq(Value::set(*xs), domOf(c.arg(0)))));
       }}},
      {"isInjection", {1, [](Context& c) { return c.ok(Value::boolean(isInjective(c.arg(0)))); }}},
      {"isTotalInjection", {1, [](Context& c) {
         const auto* xs = c.side(c.argType(0), 0);
         if (!xs) return EvalStatus::Error;
         return c.ok(Value::boolean(isInjective(c.arg(0)) && subsetEq(Value::set(*xs), domOf(c.arg(0)))));
       }}},
      {"isSurjection", {1, [](Context& c) {
         const auto* ys = c.side(c.argType(0), 1);
         if (!ys) return EvalStatus::Error;
         return c.ok(Value::boolean(isFunctionGraph(c.arg(0)) && subsetEq(Value::set(*ys), ranOf(c.arg(0)))));
       }}},
      {"isTotalSurjection", {1, [](Context& c) {
         const auto* xs = c.side(c.argType(0), 0);
         const auto* ys = xs ? c.side(c.argType(0), 1) : nullptr;
         if (!ys) return EvalStatus::Error;
         return c.ok(Value::boolean(isFunctionGraph(c.arg(0)) && subsetEq(Value::set(*xs), domOf(c.arg(0))) &&
                                    subsetEq(Value::set(*ys), ranOf(c.arg(0)))));
       }}},
      {"isBijection", {1, [](Context& c) {
         const auto* xs = c.side(c.argType(0), 0);
         const auto* ys = xs ? c.side(c.argType(0), 1) : nullptr;
         if (!ys) return EvalStatus::Error;
         return c.ok(Value::boolean(isInjective(c.arg(0)) && subsetEq(Value::set(*xs), domOf(c.arg(0))) &&
                                    subsetEq(Value::set(*ys), ranOf(c.arg(0)))));
       }}},
      {"isFinite", {1, [](Context& c) { return c.ok(Value::boolean(true)); }}},
      {"isFiniteFunction", {1, [](Context& c) { return c.ok(Value::boolean(isFunctionGraph(c.arg(0)))); }}},
      {"isFiniteInjection", {1, [](Context& c) { return c.ok(Value::boolean(isInjective(c.arg(0)))); }}},
      {"disjoint", {1, [](Context& c) {
         const auto& ps = c.arg(0).elems;
         for (size_t i = 0; i < ps.size(); ++i)
           for (size_t j = i + 1; j < ps.size(); ++j)
             if (ps[i].elems[0] != ps[j].elems[0] && !setInter(ps[i].elems[1], ps[j].elems[1]).elems.empty())
               return c.ok(Value::boolean(false));
         return c.ok(Value::boolean(true));
       }}},
      {"partitions", {2, [](Context& c) {
         const auto& ps = c.arg(0).elems;
         Value all = Value::set({});
         for (size_t i = 0; i < ps.size(); ++i) {
           all = setUnion(all, ps[i].elems[1]);
           for (size_t j = i + 1; j < ps.size(); ++j)
             if (ps[i].elems[0] != ps[j].elems[0] && !setInter(ps[i].elems[1], ps[j].elems[1]).elems.empty())
               return c.ok(Value::boolean(false));
         }
         return c.ok(Value::boolean(all == c.arg(1)));
       }}},
      // sequence_toolkit
      {"range", {2, [](Context& c) {
         std::int64_t lo = c.arg(0).i, hi = c.arg(1).i;
         if (hi >= lo && hi - lo > (1 << 16)) return c.error("the range is too long");
         std::vector<Value> e;
         for (std::int64_t n = lo; n <= hi; ++n) e.push_back(Value::integer(n));
         return c.ok(Value::seq(std::move(e)));
       }}},
      {"iter", {2, [](Context& c) {
         std::int64_t n = c.arg(0).i;
         if (n < 0) return c.error("iteration with a negative count");
         if (n == 0) {
           const auto* xs = c.side(c.argType(1), 0);
           if (!xs) return EvalStatus::Error;
           std::vector<Value> e;
           for (const Value& x : *xs) e.push_back(pair(x, x));
           return c.ok(Value::set(std::move(e)));
         }
         Value r = c.arg(1);
         for (std::int64_t k = 1; k < n; ++k) {
           Value next = relComp(r, c.arg(1));
           if (next == r) break;
           r = std::move(next);
         }
         return c.ok(r);
       }}},
      {"size", {1, [](Context& c) { return c.ok(Value::integer(static_cast<std::int64_t>(c.arg(0).elems.size()))); }}},
      {"hasMin", {1, [](Context& c) { return c.ok(Value::boolean(!c.arg(0).elems.empty())); }}},
      {"hasMax", {1, [](Context& c) { return c.ok(Value::boolean(!c.arg(0).elems.empty())); }}},
      {"min", {1, [](Context& c) {
         if (c.arg(0).elems.empty()) return c.blocked("the empty set has no minimum");
         return c.ok(c.arg(0).elems.front());
       }}},
      {"max", {1, [](Context& c) {
         if (c.arg(0).elems.empty()) return c.blocked("the empty set has no maximum");
         return c.ok(c.arg(0).elems.back());
       }}},
      {"isNonEmpty", {1, [](Context& c) { return c.ok(Value::boolean(!c.arg(0).elems.empty())); }}},
      {"isInjectiveSequence", {1, [](Context& c) {
         return c.ok(Value::boolean(Value::set(c.arg(0).elems).elems.size() == c.arg(0).elems.size()));
       }}},
      {"concat", {2, [](Context& c) {
         Value s = c.arg(0);
         s.elems.insert(s.elems.end(), c.arg(1).elems.begin(), c.arg(1).elems.end());
         s.i = c.arg(0).i && c.arg(1).i;
         return c.ok(s);
       }}},
      {"reverse", {1, [](Context& c) {
         Value s = c.arg(0);
         std::reverse(s.elems.begin(), s.elems.end());
         return c.ok(s);
       }}},
      {"head", {1, [](Context& c) {
         if (c.arg(0).elems.empty()) return c.blocked("the empty sequence has no head");
         return c.ok(c.arg(0).elems.front());
       }}},
      {"last", {1, [](Context& c) {
         if (c.arg(0).elems.empty()) return c.blocked("the empty sequence has no last element");
         return c.ok(c.arg(0).elems.back());
       }}},
      {"tail", {1, [](Context& c) {
         if (c.arg(0).elems.empty()) return c.blocked("the empty sequence has no tail");
         Value s = c.arg(0);
         s.elems.erase(s.elems.begin());
         return c.ok(s);
       }}},
      {"front", {1, [](Context& c) {
         if (c.arg(0).elems.empty()) return c.blocked("the empty sequence has no front");
         Value s = c.arg(0);
         s.elems.pop_back();
         return c.ok(s);
       }}},
      {"squash", {1, [](Context& c) {
         // Pairs are sorted by their first component, which is the order squash needs.
         std::vector<Value> e;
         for (const Value& p : c.arg(0).elems) e.push_back(p.elems[1]);
         return c.ok(Value::seq(std::move(e)));
       }}},
      {"extract", {2, [](Context& c) {
         std::vector<Value> e;
         for (size_t k = 0; k < c.arg(1).elems.size(); ++k)
           if (member(c.arg(0), Value::integer(static_cast<std::int64_t>(k + 1)))) e.push_back(c.arg(1).elems[k]);
         return c.ok(Value::seq(std::move(e)));
       }}},
      {"filter", {2, [](Context& c) {
         Value s = c.arg(0);
         s.elems.clear();
         for (const Value& x : c.arg(0).elems)
           if (member(c.arg(1), x)) s.elems.push_back(x);
         return c.ok(s);
       }}},
      {"prefix", {2, [](Context& c) {
         const auto &s = c.arg(0).elems, &t = c.arg(1).elems;
         return c.ok(Value::boolean(s.size() <= t.size() && std::equal(s.begin(), s.end(), t.begin())));
       }}},
      {"suffix", {2, [](Context& c) {
         const auto &s = c.arg(0).elems, &t = c.arg(1).elems;
         return c.ok(Value::boolean(s.size() <= t.size() && std::equal(s.begin(), s.end(), t.end() - static_cast<std::ptrdiff_t>(s.size()))));
       }}},
      {"infix", {2, [](Context& c) {
         const auto &s = c.arg(0).elems, &t = c.arg(1).elems;
         return c.ok(Value::boolean(std::search(t.begin(), t.end(), s.begin(), s.end()) != t.end() || s.empty()));
       }}},
      {"dconcat", {1, [](Context& c) {
         std::vector<Value> e;
         for (const Value& s : c.arg(0).elems) e.insert(e.end(), s.elems.begin(), s.elems.end());
         return c.ok(Value::seq(std::move(e)));
       }}},
  };
  return t;
}

// Which arguments must be sets of pairs (relations), so that a malformed value is an error
// rather than a crash.
bool needsPairs(const std::string& name, size_t k) {
  static const std::map<std::string, std::vector<size_t>> relArgs = {
      {"dom", {0}}, {"ran", {0}}, {"relcomp", {0, 1}}, {"funcomp", {0, 1}}, {"dres", {1}}, {"rres", {0}},
      {"dsub", {1}}, {"rsub", {0}}, {"rinv", {0}}, {"rimage", {0}}, {"override", {0, 1}},
      {"tr_closure", {0}}, {"refl_tr_closure", {0}}, {"isTotal", {0}}, {"isInjection", {0}},
      {"isTotalInjection", {0}}, {"isSurjection", {0}}, {"isTotalSurjection", {0}}, {"isBijection", {0}},
      {"isFiniteFunction", {0}}, {"isFiniteInjection", {0}}, {"disjoint", {0}}, {"partitions", {0}},
      {"iter", {1}}, {"squash", {0}}};
  auto it = relArgs.find(name);
  return it != relArgs.end() && std::find(it->second.begin(), it->second.end(), k) != it->second.end();
}

}  // namespace

bool isToolkitFunction(const std::string& name) { return table().count(name) != 0; }

EvalStatus callToolkit(const ToolkitCall& call, Value& out, std::string& message) {
  auto it = table().find(call.name);
  if (it == table().end()) {
    message = "the toolkit function " + call.name + " is not supported by the semantics engine";
    return EvalStatus::Error;
  }
  if (call.args.size() != it->second.first) {
    message = call.name + " takes " + std::to_string(it->second.first) + " arguments";
    return EvalStatus::Error;
  }
  // Shape checks, so that the implementations can index freely.
  static const std::map<std::string, ValueKind> firstKind = {
      {"first", ValueKind::Tuple}, {"second", ValueKind::Tuple}, {"range", ValueKind::Int}, {"iter", ValueKind::Int}};
  for (size_t k = 0; k < call.args.size(); ++k) {
    const Value& a = call.args[k];
    if (needsPairs(call.name, k) && !isPairSet(a)) {
      message = call.name + ": argument " + std::to_string(k + 1) + " is not a relation";
      return EvalStatus::Error;
    }
  }
  if (auto f = firstKind.find(call.name); f != firstKind.end()) {
    if (call.args[0].kind != f->second || (call.name == "range" && call.args[1].kind != ValueKind::Int) ||
        ((call.name == "first" || call.name == "second") && call.args[0].elems.size() < 2)) {
      message = call.name + ": an argument has the wrong shape";
      return EvalStatus::Error;
    }
  } else if (call.name != "maplet" && call.name != "notin") {
    for (const Value& a : call.args)
      if (a.kind != ValueKind::Set && a.kind != ValueKind::Seq) {
        message = call.name + ": an argument is not a set or sequence";
        return EvalStatus::Error;
      }
  } else if (call.name == "notin" && call.args[1].kind != ValueKind::Set) {
    message = "notin: the second argument is not a set";
    return EvalStatus::Error;
  }
  if ((call.name == "disjoint" || call.name == "partitions"))
    for (const Value& p : call.args[0].elems)
      if (p.elems[1].kind != ValueKind::Set) {
        message = call.name + ": the relation's targets are not sets";
        return EvalStatus::Error;
      }
  if ((call.name == "Union" || call.name == "Inter" || call.name == "dconcat"))
    for (const Value& s : call.args[0].elems)
      if (s.kind != ValueKind::Set && s.kind != ValueKind::Seq) {
        message = call.name + ": an element is not a set or sequence";
        return EvalStatus::Error;
      }
  Context c{call, out, message};
  return it->second.second(c);
}

EvalStatus applyRelation(const Value& relation, const Value& arg, Value& out, std::string& message) {
  if (!isPairSet(relation)) {
    message = "applying a value that is not a function: " + toSourceString(relation);
    return EvalStatus::Error;
  }
  auto lo = std::lower_bound(relation.elems.begin(), relation.elems.end(), arg,
                             [](const Value& p, const Value& x) { return compare(p.elems[0], x) < 0; });
  if (lo == relation.elems.end() || lo->elems[0] != arg) {
    message = "the argument " + toSourceString(arg) + " is outside the function's domain";
    return EvalStatus::Blocked;
  }
  if (lo + 1 != relation.elems.end() && (lo + 1)->elems[0] == arg) {
    message = "the relation has several images for " + toSourceString(arg);
    return EvalStatus::Error;
  }
  out = lo->elems[1];
  return EvalStatus::Ok;
}

}  // namespace rc::semantics
