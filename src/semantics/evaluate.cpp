// The expression evaluator. Values of binders (quantifiers, lambdas, `the`, comprehensions,
// `let`) live on a scope stack keyed by the binder's Name node, which is what sema's
// binderTarget maps a NameRef to, so shadowing needs no extra care. A `let`-bound lambda is
// kept as its expression and applied directly when called (so it works in the concrete domain
// too); used as a value, a lambda becomes its graph — the set of (argument, result) pairs over
// the finite carriers of its binder types. Functions and relations are sets of pairs.
#include "semantics/evaluate.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <unordered_map>

#include "semantics/toolkit.h"
#include "semantics/vector_values.h"

namespace rc::semantics {

struct ExpressionEvaluator::Impl {
  struct Binding {
    const ast::Name* name = nullptr;
    Value value;
    const ast::Expr* lambda = nullptr;  // a let-bound lambda, applied on call
  };
  std::vector<Binding> scope;
  mutable std::unordered_map<const ast::Expr*, bool> clockCache;

  // What the walk looks up about an expression node, resolved on first use: its type and, for
  // a name, its binder or declaration; for an integer literal, its value. A small
  // direct-mapped cache by the node's address (a collision just resolves again), so that
  // evaluating a guard or an assignment on the checker's path hashes nothing and parses no
  // literal (the model does not change while a system is explored).
  struct Resolved {
    const ast::Expr* expr = nullptr;
    const sema::Type* type = nullptr;
    const ast::Name* binder = nullptr;  // ExprKind::NameRef naming a binder
    const ast::Decl* target = nullptr;  // a NameRef, EnumLit, Since or SinceEntry: what it names
    bool literalTooLarge = false;       // ExprKind::IntLit
    std::int64_t literal = 0;
  };
  static constexpr std::size_t kCacheSize = 1024;  // a power of two
  std::vector<Resolved> cache = std::vector<Resolved>(kCacheSize);

  const Resolved& resolve(const ast::Expr& e, const sema::Model& model) {
    const auto key = reinterpret_cast<std::uintptr_t>(&e);
    Resolved& r = cache[((key >> 4) * 0x9E3779B97F4A7C15ull >> 40) & (kCacheSize - 1)];
    if (r.expr == &e) return r;
    r = Resolved{};
    r.expr = &e;
    r.type = model.typeOf(e);
    if (e.kind == ast::ExprKind::NameRef) {
      r.binder = model.binderOf(e.name);
      if (!r.binder) r.target = model.target(e.name);
    } else if (e.kind == ast::ExprKind::EnumLit || e.kind == ast::ExprKind::Since ||
               e.kind == ast::ExprKind::SinceEntry) {
      r.target = model.target(e.name);
    } else if (e.kind == ast::ExprKind::IntLit) {
      errno = 0;
      r.literal = std::strtoll(e.text.c_str(), nullptr, 10);
      r.literalTooLarge = errno == ERANGE;
    }
    return r;
  }
};

ExpressionEvaluator::ExpressionEvaluator(const Instantiation& instantiation)
    : inst_(instantiation), impl_(std::make_shared<Impl>()) {}

namespace {

const ast::Expr* stripParens(const ast::Expr* e) {
  while (e && e->kind == ast::ExprKind::Paren && !e->ops.empty()) e = e->ops[0].get();
  return e;
}

}  // namespace

// The evaluation proper: one recursive walk with access to the evaluator's state.
class EvalWalk {
 public:
  EvalWalk(ExpressionEvaluator& owner, const Instantiation& inst, ExpressionEvaluator::Impl& impl,
           Environment& env, std::string& message, SourceRange& range)
      : inst_(inst), model_(inst.model()), dom_(inst.domain()), impl_(impl), env_(env),
        message_(message), range_(range) {
    (void)owner;
  }

  EvalStatus eval(const ast::Expr& e, Value& out);

 private:
  using Binding = ExpressionEvaluator::Impl::Binding;

  EvalStatus fail(EvalStatus s, const std::string& message, SourceRange range) {
    message_ = message;
    range_ = range;
    return s;
  }
  EvalStatus error(const std::string& message, const ast::Expr& e) { return fail(EvalStatus::Error, message, e.range); }
  EvalStatus blocked(const std::string& message, const ast::Expr& e) { return fail(EvalStatus::Blocked, message, e.range); }

  const sema::Type* binderType(const ast::Binder& b) const {
    auto it = model_.binderType.find(&b.name);
    if (it != model_.binderType.end()) return it->second;
    return b.type ? model_.typeOf(*b.type) : nullptr;
  }

  EvalStatus evalBool(const ast::Expr& e, bool& out) {
    Value v;
    EvalStatus s = eval(e, v);
    if (s != EvalStatus::Ok) return s;
    if (v.kind != ValueKind::Bool) return error("expected a boolean value, got " + toSourceString(v), e);
    out = v.isTrue();
    return EvalStatus::Ok;
  }
  EvalStatus evalInt(const ast::Expr& e, std::int64_t& out) {
    Value v;
    EvalStatus s = eval(e, v);
    if (s != EvalStatus::Ok) return s;
    if (v.kind == ValueKind::Real && v.r == static_cast<double>(static_cast<std::int64_t>(v.r))) {
      out = static_cast<std::int64_t>(v.r);
      return EvalStatus::Ok;
    }
    if (v.kind != ValueKind::Int) return error("expected an integer, got " + toSourceString(v), e);
    out = v.i;
    return EvalStatus::Ok;
  }
  EvalStatus evalAll(const std::vector<ast::ExprPtr>& ops, size_t from, std::vector<Value>& out) {
    for (size_t k = from; k < ops.size(); ++k) {
      if (!ops[k]) continue;
      Value v;
      if (EvalStatus s = eval(*ops[k], v); s != EvalStatus::Ok) return s;
      out.push_back(std::move(v));
    }
    return EvalStatus::Ok;
  }

  EvalStatus name(const ast::Expr& e, Value& out);
  EvalStatus enumLiteral(const ast::Decl* d, const ast::Expr& e, Value& out);
  EvalStatus constructLiteral(const ast::EnumLiteralDecl* lit, std::vector<Value> args, const ast::Expr& e, Value& out);
  EvalStatus unary(const ast::Expr& e, Value& out);
  EvalStatus binary(const ast::Expr& e, Value& out);
  EvalStatus call(const ast::Expr& e, Value& out);
  EvalStatus applyLambda(const ast::Expr& lambda, const std::vector<Value>& args, const ast::Expr& at, Value& out);
  EvalStatus lambdaGraph(const ast::Expr& lambda, Value& out);
  EvalStatus binders(const ast::Expr& e, Value& out);
  EvalStatus functionGraph(const ast::FunctionDecl& f, const ast::Expr& at, Value& out);
  EvalStatus index(const ast::Expr& e, Value& out);
  EvalStatus field(const ast::Expr& e, Value& out);
  EvalStatus recordLit(const ast::Expr& e, Value& out);
  // The outcome of a vector or matrix operation (vector_values.h) as the walk reports it: an
  // error with the operands, or a saturation note as scalar arithmetic makes one.
  EvalStatus linear(const LinearOutcome& r, const ast::Expr& e, const std::string& what) {
    if (r.status != EvalStatus::Ok) return error(r.why + " (" + what + ")", e);
    if (r.saturated && dom_.wantsNote(e.range))
      dom_.noteOutOfBounds(e.range, what + " has an element outside " +
                                        dom_.boundDescription(vectorElementType(model_.typeOf(e))) +
                                        ": that element stays the left operand's (RoboTool's saturation); "
                                        "widen the bound with --set");
    return EvalStatus::Ok;
  }
  static const sema::Type* vectorElementType(const sema::Type* t) {
    return t && (t->kind == sema::TypeKind::Vector || t->kind == sema::TypeKind::Matrix) ? t->args[0] : t;
  }

  // Calls `body(values)` for every assignment of the binders of `e` (odometer over carriers).
  template <class F> EvalStatus forEachBinding(const ast::Expr& e, F body);

  const Instantiation& inst_;
  const sema::Model& model_;
  const ValueDomain& dom_;
  ExpressionEvaluator::Impl& impl_;
  Environment& env_;
  std::string& message_;
  SourceRange& range_;
  size_t depth_ = 0;
  static constexpr std::size_t kMaxBinderSteps = std::size_t{1} << 18;
  std::size_t steps_ = 0;  // binder assignments tried so far in this evaluation
};

EvalStatus ExpressionEvaluator::evaluate(const ast::Expr& e, Environment& env, Value& out) {
  message_.clear();
  range_ = {};
  EvalWalk walk(*this, inst_, *impl_, env, message_, range_);
  size_t mark = impl_->scope.size();
  EvalStatus s = walk.eval(e, out);
  impl_->scope.resize(mark);
  return s;
}

EvalStatus EvalWalk::eval(const ast::Expr& e, Value& out) {
  using K = ast::ExprKind;
  if (++depth_ > 2000) {
    --depth_;
    return error("expression nesting too deep", e);
  }
  struct Depth {
    size_t& d;
    ~Depth() { --d; }
  } guard{depth_};
  switch (e.kind) {
    case K::IntLit: {
      const auto& r = impl_.resolve(e, model_);
      if (r.literalTooLarge) return error("integer literal " + e.text + " is too large", e);
      out = Value::integer(r.literal);
      return EvalStatus::Ok;
    }
    case K::RealLit: {
      double d = std::strtod(e.text.c_str(), nullptr);
      if (dom_.kind() == DomainKind::Concrete) {
        out = Value::real(d);
        return EvalStatus::Ok;
      }
      if (d != static_cast<double>(static_cast<std::int64_t>(d)))
        return error("the real literal " + e.text +
                         " has no value in the finite domain (core_real holds integers, as in RoboTool)",
                     e);
      out = Value::integer(static_cast<std::int64_t>(d));
      return EvalStatus::Ok;
    }
    case K::StringLit: out = Value::string(e.text); return EvalStatus::Ok;
    case K::BoolLit: out = Value::boolean(e.boolValue); return EvalStatus::Ok;
    case K::NameRef: return name(e, out);
    case K::EnumLit: return enumLiteral(impl_.resolve(e, model_).target, e, out);
    case K::Unary: return unary(e, out);
    case K::Binary: return binary(e, out);
    case K::Paren: return eval(*e.ops[0], out);
    case K::IfExpr: {
      bool c = false;
      if (EvalStatus s = evalBool(*e.ops[0], c); s != EvalStatus::Ok) return s;
      return eval(*e.ops[c ? 1 : 2], out);
    }
    case K::Let: {
      size_t mark = impl_.scope.size();
      for (const ast::LetBinding& lb : e.lets) {
        Binding b;
        b.name = &lb.name;
        const ast::Expr* v = stripParens(lb.value.get());
        if (v && v->kind == K::Lambda) {
          b.lambda = v;
        } else if (EvalStatus s = eval(*lb.value, b.value); s != EvalStatus::Ok) {
          impl_.scope.resize(mark);
          return s;
        }
        impl_.scope.push_back(std::move(b));
      }
      EvalStatus s = eval(*e.ops[0], out);
      impl_.scope.resize(mark);
      return s;
    }
    case K::Lambda: return lambdaGraph(e, out);
    case K::Quantifier:
    case K::Definite:
    case K::Comprehension:
      return binders(e, out);
    case K::Cast: {
      Value v;
      if (EvalStatus s = eval(*e.ops[0], v); s != EvalStatus::Ok) return s;
      const sema::Type* t = e.type ? model_.typeOf(*e.type) : nullptr;
      if (t && dom_.kind() == DomainKind::Finite && (t->kind == sema::TypeKind::Nat || t->kind == sema::TypeKind::Int) &&
          v.kind == ValueKind::Real)
        return error("cast of a non-integer real", e);
      if (t && dom_.kind() == DomainKind::Concrete && (t->kind == sema::TypeKind::Nat || t->kind == sema::TypeKind::Int) &&
          v.kind == ValueKind::Real) {
        // A real cast to an integer type truncates towards zero (C semantics of the generated code).
        out = Value::integer(static_cast<std::int64_t>(v.r));
        return EvalStatus::Ok;
      }
      out = dom_.coerce(t, std::move(v));
      return EvalStatus::Ok;
    }
    case K::Field: return field(e, out);
    case K::Index: return index(e, out);
    case K::Call: return call(e, out);
    case K::RecordLit: return recordLit(e, out);
    case K::Tuple: {
      std::vector<Value> elems;
      if (EvalStatus s = evalAll(e.ops, 0, elems); s != EvalStatus::Ok) return s;
      out = Value::tuple(std::move(elems));
      return EvalStatus::Ok;
    }
    case K::SeqLit:
    case K::VectorLit: {
      std::vector<Value> elems;
      if (EvalStatus s = evalAll(e.ops, 0, elems); s != EvalStatus::Ok) return s;
      out = Value::seq(std::move(elems));
      if (e.kind == K::VectorLit) out = dom_.coerce(impl_.resolve(e, model_).type, std::move(out));
      return EvalStatus::Ok;
    }
    case K::SetLit: {
      std::vector<Value> elems;
      if (EvalStatus s = evalAll(e.ops, 0, elems); s != EvalStatus::Ok) return s;
      out = Value::set(std::move(elems));
      return EvalStatus::Ok;
    }
    case K::SetRange:
    case K::Interval: {
      std::int64_t lo = 0, hi = 0;
      if (EvalStatus s = evalInt(*e.ops[0], lo); s != EvalStatus::Ok) return s;
      if (EvalStatus s = evalInt(*e.ops[1], hi); s != EvalStatus::Ok) return s;
      if (e.kind == K::Interval) {
        if (!e.leftClosed) ++lo;
        if (!e.rightClosed) --hi;
      }
      if (hi >= lo && static_cast<std::uint64_t>(hi - lo) > (1u << 16))
        return error("the integer range has more than 65536 values", e);
      std::vector<Value> elems;
      for (std::int64_t n = lo; n <= hi; ++n) elems.push_back(Value::integer(n));
      out = Value::set(std::move(elems));
      return EvalStatus::Ok;
    }
    case K::Since:
    case K::SinceEntry: {
      const ast::Decl* d = impl_.resolve(e, model_).target;
      if (!d) return error("unresolved " + std::string(e.kind == K::Since ? "clock" : "state") + " " + e.name.str(), e);
      out = Value::integer(e.kind == K::Since ? env_.since(d) : env_.sinceEntry(d));
      return EvalStatus::Ok;
    }
    case K::TypeTest: {
      // `e is T`: does the value belong to T? Numbers by kind and sign (nat: a whole number
      // that is not negative, int: a whole number, real: any number), whatever the finite
      // bounds; other values by membership of T's values (an enumeration, a record type, …).
      Value v;
      if (EvalStatus s = eval(*e.ops[0], v); s != EvalStatus::Ok) return s;
      const sema::Type* t = e.type ? model_.typeOf(*e.type) : nullptr;
      if (!t) return error("the type of the `is` test is unknown", e);
      const bool number = v.kind == ValueKind::Int || v.kind == ValueKind::Real;
      const bool whole = v.kind == ValueKind::Int || (v.kind == ValueKind::Real && v.r == std::floor(v.r));
      bool result = false;
      switch (t->kind) {
        case sema::TypeKind::Nat: result = whole && v.asDouble() >= 0; break;
        case sema::TypeKind::Int: result = whole; break;
        case sema::TypeKind::Real: result = number; break;
        default: result = dom_.contains(t, v); break;
      }
      out = Value::boolean(result);
      return EvalStatus::Ok;
    }
    case K::MatrixLit: {
      // Row-major operands, `e.cols` per row: a sequence of rows (vector_values.h).
      std::vector<Value> elems;
      if (EvalStatus s = evalAll(e.ops, 0, elems); s != EvalStatus::Ok) return s;
      std::vector<Value> rows;
      const std::size_t cols = e.cols ? e.cols : elems.size();
      for (std::size_t k = 0; k < elems.size(); k += cols)
        rows.push_back(Value::seq(std::vector<Value>(elems.begin() + static_cast<std::ptrdiff_t>(k),
                                                     elems.begin() + static_cast<std::ptrdiff_t>(std::min(k + cols, elems.size())))));
      out = dom_.coerce(impl_.resolve(e, model_).type, Value::seq(std::move(rows)));
      return EvalStatus::Ok;
    }
    case K::Inverse:
    case K::Transpose: {
      Value m;
      if (EvalStatus s = eval(*e.ops[0], m); s != EvalStatus::Ok) return s;
      if (m.kind != ValueKind::Seq) return error("transpose and inverse need a matrix, got " + toSourceString(m), e);
      if (e.kind == K::Transpose) {
        out = transposeOf(m, impl_.resolve(*e.ops[0], model_).type);
        return EvalStatus::Ok;
      }
      return linear(inverseOf(dom_, m, impl_.resolve(e, model_).type, out), e, "inverse(" + toSourceString(m) + ")");
    }
    case K::Result:
    case K::From:
    case K::To:
      return error("`" + std::string(e.kind == K::Result ? "result" : e.kind == K::From ? "from" : "to") +
                       "` has no value here",
                   e);
  }
  return error("unsupported expression", e);
}

// `Enum::go(1)`: a literal with parameters applied to its arguments (each in its parameter's
// representation, as coerce gives it).
EvalStatus EvalWalk::constructLiteral(const ast::EnumLiteralDecl* lit, std::vector<Value> args, const ast::Expr& e,
                                      Value& out) {
  const auto* en = ast::as<ast::EnumDecl>(model_.parentOf(*lit));
  if (!en) return error("enumeration literal without enumeration", e);
  for (size_t k = 0; k < en->literals.size(); ++k)
    if (en->literals[k].get() == lit) {
      const auto params = literalParameterTypes(model_, en, static_cast<std::int64_t>(k));
      if (params.size() != args.size())
        return error("enumeration literal " + lit->name.text + " takes " + std::to_string(params.size()) + " argument(s)", e);
      for (size_t a = 0; a < args.size(); ++a) args[a] = dom_.coerce(params[a], std::move(args[a]));
      out = Value::enumLiteral(en, static_cast<std::int64_t>(k), std::move(args));
      return EvalStatus::Ok;
    }
  return error("enumeration literal not found in its enumeration", e);
}

EvalStatus EvalWalk::enumLiteral(const ast::Decl* d, const ast::Expr& e, Value& out) {
  const auto* lit = ast::as<ast::EnumLiteralDecl>(d);
  if (!lit) return error("unresolved enumeration literal " + e.name.str(), e);
  const auto* en = ast::as<ast::EnumDecl>(model_.parentOf(*lit));
  if (!en) return error("enumeration literal without enumeration", e);
  for (size_t k = 0; k < en->literals.size(); ++k)
    if (en->literals[k].get() == lit) {
      if (!lit->params.empty())
        return error("enumeration literal " + lit->name.text + " has parameters: give its arguments, " + lit->name.text + "(…)", e);
      out = Value::enumLiteral(en, static_cast<std::int64_t>(k));
      return EvalStatus::Ok;
    }
  return error("enumeration literal not found in its enumeration", e);
}

EvalStatus EvalWalk::name(const ast::Expr& e, Value& out) {
  const auto& resolved = impl_.resolve(e, model_);
  if (const ast::Name* b = resolved.binder) {
    for (size_t k = impl_.scope.size(); k-- > 0;) {
      if (impl_.scope[k].name != b) continue;
      if (impl_.scope[k].lambda) return lambdaGraph(*impl_.scope[k].lambda, out);
      out = impl_.scope[k].value;
      return EvalStatus::Ok;
    }
    return error("internal: the binder " + b->text + " has no value", e);
  }
  const ast::Decl* d = resolved.target;
  if (!d) return error("unresolved name " + e.name.str(), e);
  if (const auto* v = ast::as<ast::VarDecl>(d); v && v->isConst) {
    // An environment may know instance-specific constant values; otherwise the instantiation.
    if (env_.lookup(d, out)) return EvalStatus::Ok;
    out = inst_.constant(d);
    return EvalStatus::Ok;
  }
  if (ast::isa<ast::VarDecl>(*d) || ast::isa<ast::ParamDecl>(*d)) {
    if (env_.lookup(d, out)) return EvalStatus::Ok;
    return error("the variable " + e.name.str() + " is not in scope here", e);
  }
  if (ast::isa<ast::EnumLiteralDecl>(*d)) return enumLiteral(d, e, out);
  if (const auto* f = ast::as<ast::FunctionDecl>(d)) return functionGraph(*f, e, out);
  return error("the name " + e.name.str() + " (" + ast::kindName(d->kind) + ") has no value", e);
}

EvalStatus EvalWalk::unary(const ast::Expr& e, Value& out) {
  if (e.uop == ast::UnaryOp::Not) {
    bool b = false;
    if (EvalStatus s = evalBool(*e.ops[0], b); s != EvalStatus::Ok) return s;
    out = Value::boolean(!b);
    return EvalStatus::Ok;
  }
  Value v;
  if (EvalStatus s = eval(*e.ops[0], v); s != EvalStatus::Ok) return s;
  if (v.kind == ValueKind::Seq)
    return linear(linearNeg(dom_, v, impl_.resolve(e, model_).type, out), e, "-" + toSourceString(v));
  if (dom_.neg(v, impl_.resolve(e, model_).type, out) != EvalStatus::Ok)
    return error("cannot negate " + toSourceString(v) + " in this domain", e);
  return EvalStatus::Ok;
}

EvalStatus EvalWalk::binary(const ast::Expr& e, Value& out) {
  using B = ast::BinaryOp;
  switch (e.bop) {
    case B::And:
    case B::Or:
    case B::Implies: {
      // Short-circuit, so that `x != 0 /\ 10 / x > 1` never evaluates the right side needlessly.
      bool a = false, b = false;
      if (EvalStatus s = evalBool(*e.ops[0], a); s != EvalStatus::Ok) return s;
      if (e.bop == B::And && !a) return out = Value::boolean(false), EvalStatus::Ok;
      if (e.bop == B::Or && a) return out = Value::boolean(true), EvalStatus::Ok;
      if (e.bop == B::Implies && !a) return out = Value::boolean(true), EvalStatus::Ok;
      if (EvalStatus s = evalBool(*e.ops[1], b); s != EvalStatus::Ok) return s;
      out = Value::boolean(b);
      return EvalStatus::Ok;
    }
    default: break;
  }
  Value a, b;
  if (EvalStatus s = eval(*e.ops[0], a); s != EvalStatus::Ok) return s;
  if (EvalStatus s = eval(*e.ops[1], b); s != EvalStatus::Ok) return s;
  auto numeric = [](const Value& v) { return v.kind == ValueKind::Int || v.kind == ValueKind::Real; };
  switch (e.bop) {
    case B::Iff:
      if (a.kind != ValueKind::Bool || b.kind != ValueKind::Bool) return error("iff needs booleans", e);
      out = Value::boolean(a.isTrue() == b.isTrue());
      return EvalStatus::Ok;
    case B::Eq: out = Value::boolean(a == b); return EvalStatus::Ok;
    case B::Neq: out = Value::boolean(a != b); return EvalStatus::Ok;
    case B::Lt:
    case B::Le:
    case B::Gt:
    case B::Ge: {
      if (!numeric(a) || !numeric(b)) return error("comparison of values that are not numbers", e);
      int c = compare(a, b);
      bool r = e.bop == B::Lt ? c < 0 : e.bop == B::Le ? c <= 0 : e.bop == B::Gt ? c > 0 : c >= 0;
      out = Value::boolean(r);
      return EvalStatus::Ok;
    }
    case B::In:
      if (b.kind != ValueKind::Set) return error("`in` needs a set on its right", e);
      out = Value::boolean(std::binary_search(b.elems.begin(), b.elems.end(), a));
      return EvalStatus::Ok;
    case B::Plus:
    case B::Minus:
    case B::Mul:
    case B::Div:
    case B::Mod: {
      int op = e.bop == B::Plus ? 0 : e.bop == B::Minus ? 1 : e.bop == B::Mul ? 2 : e.bop == B::Div ? 3 : 4;
      if (a.kind == ValueKind::Seq || b.kind == ValueKind::Seq) {
        static const char* const kLinearOps[] = {" + ", " - ", " * ", " / ", " % "};
        const std::string what = toSourceString(a) + kLinearOps[op] + toSourceString(b);
        return linear(linearArith(dom_, op, a, impl_.resolve(*e.ops[0], model_).type, b,
                                  impl_.resolve(*e.ops[1], model_).type, impl_.resolve(e, model_).type, out),
                      e, what);
      }
      std::string why;
      bool saturated = false;
      if (dom_.arith(op, a, b, impl_.resolve(e, model_).type, out, &why, &saturated) != EvalStatus::Ok)
        return error(why + " (" + toSourceString(a) + ", " + toSourceString(b) + ")", e);
      if (saturated && dom_.wantsNote(e.range)) {
        static const char* const kOps[] = {"+", "-", "*", "/", "%"};
        dom_.noteOutOfBounds(e.range, toSourceString(a) + " " + kOps[op] + " " + toSourceString(b) +
                                          " is outside " + dom_.boundDescription(model_.typeOf(e)) +
                                          ": the result stays " + toSourceString(out) +
                                          " (RoboTool's saturation); widen the bound with --set");
      }
      return EvalStatus::Ok;
    }
    case B::Cat:
    case B::Caret: {
      if (a.kind != ValueKind::Seq || b.kind != ValueKind::Seq) return error("concatenation needs sequences", e);
      out = std::move(a);
      out.i = out.i && b.i;  // a string stays a string
      for (Value& x : b.elems) out.elems.push_back(std::move(x));
      return EvalStatus::Ok;
    }
    default: return error("unsupported operator", e);
  }
}

template <class F> EvalStatus EvalWalk::forEachBinding(const ast::Expr& e, F body) {
  std::vector<const std::vector<Value>*> carriers;
  for (const ast::Binder& b : e.binders) {
    std::string why;
    const auto* c = dom_.carrier(binderType(b), &why);
    if (!c) return fail(EvalStatus::Error, "cannot range over " + b.name.text + ": " + why, b.range);
    if (c->empty()) return EvalStatus::Ok;
    carriers.push_back(c);
  }
  // Bounded work: the binders' product, and all binder steps of one evaluation together.
  std::size_t combinations = 1;
  for (const auto* c : carriers) {
    combinations = combinations > kMaxBinderSteps / c->size() ? kMaxBinderSteps + 1 : combinations * c->size();
    if (combinations > kMaxBinderSteps) break;
  }
  if (combinations > kMaxBinderSteps || steps_ + combinations > kMaxBinderSteps)
    return error("the binders range over too many values (more than " + std::to_string(kMaxBinderSteps) +
                     " in one evaluation)",
                 e);
  steps_ += combinations;
  size_t mark = impl_.scope.size();
  for (const ast::Binder& b : e.binders) {
    Binding bind;
    bind.name = &b.name;
    impl_.scope.push_back(std::move(bind));
  }
  std::vector<size_t> idx(carriers.size(), 0);
  EvalStatus result = EvalStatus::Ok;
  for (bool more = true; more;) {
    for (size_t k = 0; k < carriers.size(); ++k) impl_.scope[mark + k].value = (*carriers[k])[idx[k]];
    bool stop = false;
    result = body(stop);
    if (result != EvalStatus::Ok || stop) break;
    more = false;
    for (size_t k = carriers.size(); k-- > 0;) {
      if (++idx[k] < carriers[k]->size()) {
        more = true;
        break;
      }
      idx[k] = 0;
    }
  }
  impl_.scope.resize(mark);
  return result;
}

EvalStatus EvalWalk::binders(const ast::Expr& e, Value& out) {
  using K = ast::ExprKind;
  size_t mark = impl_.scope.size();
  auto current = [&]() {
    if (e.binders.size() == 1) return impl_.scope[mark].value;
    std::vector<Value> parts;
    for (size_t k = 0; k < e.binders.size(); ++k) parts.push_back(impl_.scope[mark + k].value);
    return Value::tuple(std::move(parts));
  };
  auto suchThat = [&](bool& holds) -> EvalStatus {
    holds = true;
    if (!e.ops.empty() && e.ops[0]) return evalBool(*e.ops[0], holds);
    return EvalStatus::Ok;
  };
  if (e.kind == K::Quantifier) {
    size_t count = 0;
    bool answer = e.quant == ast::QuantKind::Forall;
    EvalStatus s = forEachBinding(e, [&](bool& stop) {
      bool p = false, q = false;
      if (EvalStatus r = suchThat(p); r != EvalStatus::Ok || !p) return r;
      if (EvalStatus r = evalBool(*e.ops[1], q); r != EvalStatus::Ok) return r;
      if (e.quant == ast::QuantKind::Forall && !q) answer = false, stop = true;
      if (e.quant == ast::QuantKind::Exists && q) answer = true, stop = true;
      if (e.quant == ast::QuantKind::Exists1 && q && ++count > 1) stop = true;
      return EvalStatus::Ok;
    });
    if (s != EvalStatus::Ok) return s;
    if (e.quant == ast::QuantKind::Exists1) answer = count == 1;
    out = Value::boolean(answer);
    return EvalStatus::Ok;
  }
  if (e.kind == K::Definite) {
    size_t count = 0;
    EvalStatus s = forEachBinding(e, [&](bool& stop) {
      bool p = false;
      if (EvalStatus r = suchThat(p); r != EvalStatus::Ok || !p) return r;
      if (++count > 1) {
        stop = true;
        return EvalStatus::Ok;
      }
      return e.ops[1] ? eval(*e.ops[1], out) : (out = current(), EvalStatus::Ok);
    });
    if (s != EvalStatus::Ok) return s;
    if (count != 1)
      return blocked(count == 0 ? "no value satisfies the definite description"
                                : "more than one value satisfies the definite description",
                     e);
    return EvalStatus::Ok;
  }
  // Comprehension { x : T | P @ e }.
  std::vector<Value> elems;
  EvalStatus s = forEachBinding(e, [&](bool&) {
    bool p = false;
    if (EvalStatus r = suchThat(p); r != EvalStatus::Ok || !p) return r;
    if (e.ops.size() > 1 && e.ops[1]) {
      Value v;
      if (EvalStatus r = eval(*e.ops[1], v); r != EvalStatus::Ok) return r;
      elems.push_back(std::move(v));
    } else {
      elems.push_back(current());
    }
    return EvalStatus::Ok;
  });
  if (s != EvalStatus::Ok) return s;
  out = Value::set(std::move(elems));
  return EvalStatus::Ok;
}

EvalStatus EvalWalk::lambdaGraph(const ast::Expr& lambda, Value& out) {
  size_t mark = impl_.scope.size();
  std::vector<Value> pairs;
  EvalStatus s = forEachBinding(lambda, [&](bool&) {
    bool p = true;
    if (!lambda.ops.empty() && lambda.ops[0])
      if (EvalStatus r = evalBool(*lambda.ops[0], p); r != EvalStatus::Ok) return r;
    if (!p) return EvalStatus::Ok;
    Value arg;
    if (lambda.binders.size() == 1) {
      arg = impl_.scope[mark].value;
    } else {
      std::vector<Value> parts;
      for (size_t k = 0; k < lambda.binders.size(); ++k) parts.push_back(impl_.scope[mark + k].value);
      arg = Value::tuple(std::move(parts));
    }
    Value r;
    EvalStatus st = eval(*lambda.ops[1], r);
    if (st == EvalStatus::Blocked) return EvalStatus::Ok;  // outside the function's domain
    if (st != EvalStatus::Ok) return st;
    pairs.push_back(Value::tuple({std::move(arg), std::move(r)}));
    return EvalStatus::Ok;
  });
  if (s != EvalStatus::Ok) return s;
  out = Value::set(std::move(pairs));
  return EvalStatus::Ok;
}

// A user function used as a value (`override(addOne, {(| 0, 2 |)})`): its graph over the
// carriers of its parameter types, one call per argument.
EvalStatus EvalWalk::functionGraph(const ast::FunctionDecl& f, const ast::Expr& at, Value& out) {
  auto file = model_.fileOf.find(&f);
  if (file != model_.fileOf.end() && model_.isBuiltin(file->second))
    return error("the toolkit function " + f.name.text + " cannot be used as a value", at);
  if (f.params.empty()) return error("the function " + f.name.text + " has no parameters to form a graph", at);
  std::vector<const std::vector<Value>*> carriers;
  std::size_t combinations = 1;
  for (const auto& p : f.params) {
    std::string why;
    const auto* c = dom_.carrier(model_.typeOf(*p), &why);
    if (!c) return error("cannot use " + f.name.text + " as a value: " + why, at);
    if (c->empty()) return out = Value::set({}), EvalStatus::Ok;
    carriers.push_back(c);
    combinations = combinations > kMaxBinderSteps / c->size() ? kMaxBinderSteps + 1 : combinations * c->size();
  }
  if (combinations > kMaxBinderSteps || steps_ + combinations > kMaxBinderSteps)
    return error("the graph of " + f.name.text + " is too large", at);
  steps_ += combinations;
  std::vector<size_t> idx(carriers.size(), 0);
  std::vector<Value> pairs;
  for (bool more = true; more;) {
    std::vector<Value> args;
    for (size_t k = 0; k < carriers.size(); ++k) args.push_back((*carriers[k])[idx[k]]);
    Value r;
    std::string why;
    EvalStatus s = inst_.callFunction(&f, args, r, &why);
    if (s == EvalStatus::Error) return fail(s, why, at.range);
    if (s == EvalStatus::Ok)
      pairs.push_back(Value::tuple({args.size() == 1 ? args[0] : Value::tuple(args), std::move(r)}));
    more = false;
    for (size_t k = carriers.size(); k-- > 0;) {
      if (++idx[k] < carriers[k]->size()) {
        more = true;
        break;
      }
      idx[k] = 0;
    }
  }
  out = Value::set(std::move(pairs));
  return EvalStatus::Ok;
}

EvalStatus EvalWalk::applyLambda(const ast::Expr& lambda, const std::vector<Value>& args, const ast::Expr& at,
                                 Value& out) {
  if (args.size() != lambda.binders.size())
    return error("the lambda takes " + std::to_string(lambda.binders.size()) + " arguments", at);
  size_t mark = impl_.scope.size();
  for (size_t k = 0; k < args.size(); ++k) {
    Binding b;
    b.name = &lambda.binders[k].name;
    b.value = args[k];
    impl_.scope.push_back(std::move(b));
  }
  EvalStatus s = EvalStatus::Ok;
  bool p = true;
  if (!lambda.ops.empty() && lambda.ops[0]) s = evalBool(*lambda.ops[0], p);
  if (s == EvalStatus::Ok && !p) s = blocked("the argument is outside the lambda's domain", at);
  if (s == EvalStatus::Ok) s = eval(*lambda.ops[1], out);
  impl_.scope.resize(mark);
  return s;
}

EvalStatus EvalWalk::call(const ast::Expr& e, Value& out) {
  const ast::Expr* callee = stripParens(e.ops[0].get());
  std::vector<Value> args;
  if (EvalStatus s = evalAll(e.ops, 1, args); s != EvalStatus::Ok) return s;
  if (callee->kind == ast::ExprKind::Lambda) return applyLambda(*callee, args, e, out);
  if (callee->kind == ast::ExprKind::EnumLit)  // `Enum::go(1)`
    if (const auto* lit = ast::as<ast::EnumLiteralDecl>(impl_.resolve(*callee, model_).target))
      return constructLiteral(lit, std::move(args), e, out);
  if (callee->kind == ast::ExprKind::NameRef) {
    if (const ast::Name* b = model_.binderOf(callee->name)) {
      for (size_t k = impl_.scope.size(); k-- > 0;)
        if (impl_.scope[k].name == b && impl_.scope[k].lambda) return applyLambda(*impl_.scope[k].lambda, args, e, out);
    } else if (const ast::Decl* d = model_.target(callee->name)) {
      if (const auto* f = ast::as<ast::FunctionDecl>(d)) {
        auto file = model_.fileOf.find(f);
        if (file != model_.fileOf.end() && model_.isBuiltin(file->second)) {
          std::vector<const sema::Type*> argTypes;
          for (size_t k = 1; k < e.ops.size(); ++k) argTypes.push_back(e.ops[k] ? model_.typeOf(*e.ops[k]) : nullptr);
          ToolkitCall tc{f->name.text, args, argTypes, model_.typeOf(e), dom_};
          std::string why;
          EvalStatus s = callToolkit(tc, out, why);
          if (s != EvalStatus::Ok) return fail(s, why, e.range);
          return EvalStatus::Ok;
        }
        std::string why;
        EvalStatus s = inst_.callFunction(f, args, out, &why);
        if (s != EvalStatus::Ok) return fail(s, why, e.range);
        return EvalStatus::Ok;
      }
      if (const auto* lit = ast::as<ast::EnumLiteralDecl>(d)) return constructLiteral(lit, std::move(args), e, out);
    }
  }
  // A function- or relation-valued expression applied to its arguments.
  Value f;
  if (EvalStatus s = eval(*e.ops[0], f); s != EvalStatus::Ok) return s;
  Value arg = args.size() == 1 ? args[0] : Value::tuple(args);
  std::string why;
  EvalStatus s = applyRelation(f, arg, out, why);
  if (s != EvalStatus::Ok) return fail(s, why, e.range);
  return EvalStatus::Ok;
}

EvalStatus EvalWalk::index(const ast::Expr& e, Value& out) {
  Value base;
  if (EvalStatus s = eval(*e.ops[0], base); s != EvalStatus::Ok) return s;
  std::vector<Value> idx;
  if (EvalStatus s = evalAll(e.ops, 1, idx); s != EvalStatus::Ok) return s;
  if (base.kind == ValueKind::Set) {
    std::string why;
    EvalStatus s = applyRelation(base, idx.size() == 1 ? idx[0] : Value::tuple(idx), out, why);
    if (s != EvalStatus::Ok) return fail(s, why, e.range);
    return EvalStatus::Ok;
  }
  if (idx.size() == 2 && base.kind == ValueKind::Seq && idx[0].kind == ValueKind::Int &&
      idx[1].kind == ValueKind::Int) {
    // m[i, j]: row i, column j, both from 1.
    const std::int64_t i = idx[0].i, j = idx[1].i;
    if (i < 1 || static_cast<std::uint64_t>(i) > base.elems.size() ||
        base.elems[static_cast<size_t>(i - 1)].kind != ValueKind::Seq || j < 1 ||
        static_cast<std::uint64_t>(j) > base.elems[static_cast<size_t>(i - 1)].elems.size())
      return blocked("index [" + std::to_string(i) + ", " + std::to_string(j) + "] outside the matrix " +
                         toSourceString(base),
                     e);
    out = base.elems[static_cast<size_t>(i - 1)].elems[static_cast<size_t>(j - 1)];
    return EvalStatus::Ok;
  }
  if (idx.size() != 1 || idx[0].kind != ValueKind::Int) return error("an index must be one integer", e);
  std::int64_t i = idx[0].i;  // 1-based (language.md §3)
  if (base.kind == ValueKind::Seq || base.kind == ValueKind::Tuple) {
    if (i < 1 || static_cast<std::uint64_t>(i) > base.elems.size()) {
      if (base.kind == ValueKind::Tuple) return error("tuple index " + std::to_string(i) + " out of range", e);
      return blocked("index " + std::to_string(i) + " outside the sequence " + toSourceString(base), e);
    }
    out = base.elems[static_cast<size_t>(i - 1)];
    return EvalStatus::Ok;
  }
  return error("indexing a value that is not a sequence, tuple or function", e);
}

EvalStatus EvalWalk::field(const ast::Expr& e, Value& out) {
  Value base;
  if (EvalStatus s = eval(*e.ops[0], base); s != EvalStatus::Ok) return s;
  const auto* r = ast::as<ast::RecordDecl>(base.decl);
  if (base.kind != ValueKind::Record || !r) return error("field selection on a value that is not a record", e);
  for (size_t k = 0; k < r->fields.size() && k < base.elems.size(); ++k)
    if (r->fields[k]->name.text == e.field.text) {
      out = base.elems[k];
      return EvalStatus::Ok;
    }
  return error("the record " + r->name.text + " has no field " + e.field.text, e);
}

EvalStatus EvalWalk::recordLit(const ast::Expr& e, Value& out) {
  const auto* r = ast::as<ast::RecordDecl>(model_.target(e.name));
  if (!r) return error("unresolved record type " + e.name.str(), e);
  std::vector<Value> fields;
  for (const auto& f : r->fields) fields.push_back(dom_.defaultValue(model_.typeOf(*f)));
  for (size_t k = 0; k < e.fields.size() && k < e.ops.size(); ++k) {
    size_t at = r->fields.size();
    for (size_t j = 0; j < r->fields.size(); ++j)
      if (r->fields[j]->name.text == e.fields[k].text) at = j;
    if (at == r->fields.size()) return error("the record " + r->name.text + " has no field " + e.fields[k].text, e);
    Value v;
    if (EvalStatus s = eval(*e.ops[k], v); s != EvalStatus::Ok) return s;
    fields[at] = dom_.coerce(model_.typeOf(*r->fields[at]), std::move(v));
  }
  out = Value::record(r, std::move(fields));
  return EvalStatus::Ok;
}

bool ExpressionEvaluator::mentionsClock(const ast::Expr& e) const {
  auto it = impl_->clockCache.find(&e);
  if (it != impl_->clockCache.end()) return it->second;
  bool found = e.kind == ast::ExprKind::Since || e.kind == ast::ExprKind::SinceEntry;
  for (const auto& op : e.ops)
    if (!found && op) found = mentionsClock(*op);
  for (const auto& lb : e.lets)
    if (!found && lb.value) found = mentionsClock(*lb.value);
  impl_->clockCache[&e] = found;
  return found;
}

}  // namespace rc::semantics
