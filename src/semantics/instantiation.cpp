// Gathering the finite instantiation (decisions.md §4). Levels, later overriding earlier:
//   1. defaults: the Bounds defaults widened by the integer literals of the user's .rct files,
//      constants take their initialiser (evaluated here) or their type's default;
//   2. instantiations.csp under each request root (root, then csp-gen/ or csp-gen/timed/);
//   3. the csp blocks of the assertion file (by timing);
//   4. `with constant c of X set to v` (evaluated as RoboChart expressions);
//   5. `--set NAME=VALUE` (VALUE is CSPM).
// Every CSP source is loaded into one csp::Evaluator, which also holds the function bodies
// that callFunction runs. Before loading, the evaluator is given what CSP text may use
// without defining: core_nat & co. from level 1 and the literals of every enumeration
// (`Pkg_Enum_Lit`, with `Pkg_Enum` the set of them).
#include "semantics/instantiation.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <unordered_map>
#include <tuple>

#include "csp/evaluator.h"
#include "csp/includes.h"
#include "csp/parser.h"
#include "semantics/evaluate.h"
#include "semantics/vector_values.h"

namespace rc::semantics {

namespace {

std::string mangle(const std::string& qualified) { return mangleQualifiedName(qualified); }

// An environment with no variables: constants' initialisers and `with` values.
class NoVariables : public Environment {
 public:
  bool lookup(const ast::Decl*, Value&) override { return false; }
  std::int64_t since(const ast::Decl*) override { return 0; }
  std::int64_t sinceEntry(const ast::Decl*) override { return 0; }
};

// Visits every expression of an item tree (for the literal range) and every constant.
struct ModelWalker {
  std::function<void(const ast::Expr&)> onExpr;
  std::function<void(const ast::VarDecl&)> onConst;

  void expr(const ast::Expr* e) {
    if (!e) return;
    onExpr(*e);
    for (const auto& op : e->ops) expr(op.get());
    for (const auto& lb : e->lets) expr(lb.value.get());
  }
  void stmt(const ast::Stmt* s) {
    if (!s) return;
    expr(s->expr.get());
    expr(s->comm.value.get());
    if (s->comm.filter) expr(s->comm.filter->expr.get());
    for (const auto& a : s->args) expr(a.get());
    for (const auto& sel : s->lhs.selectors)
      for (const auto& i : sel.index) expr(i.get());
    for (const auto& c : s->children) stmt(c.get());
  }
  void item(const ast::Item* i) {
    if (!i) return;
    if (const auto* vl = ast::as<ast::VarList>(i)) {
      for (const auto& v : vl->vars) item(v.get());
    } else if (const auto* v = ast::as<ast::VarDecl>(i)) {
      if (v->isConst) onConst(*v);
      expr(v->init.get());
    } else if (const auto* t = ast::as<ast::TransitionDecl>(i)) {
      if (t->trigger) {
        expr(t->trigger->value.get());
        if (t->trigger->filter) expr(t->trigger->filter->expr.get());
      }
      expr(t->probability.get());
      expr(t->deadline.get());
      expr(t->condition.get());
      stmt(t->action.get());
    } else if (const auto* a = ast::as<ast::StateAction>(i)) {
      stmt(a->body.get());
    } else if (const auto* c = ast::as<ast::ConditionItem>(i)) {
      expr(c->expr.get());
    } else if (const auto* f = ast::as<ast::FunctionDecl>(i)) {
      for (const auto& c : f->conditions) item(c.get());
    }
    if (const auto* c = dynamic_cast<const ast::ContainerDecl*>(i))
      for (const auto& sub : c->items) item(sub.get());
  }
};

// The integer a constant expression computes with ordinary arithmetic (literals, constants
// with initialisers, + - * / % and negation), or none. Level 1 sizes the default bounds from
// these values so that `output!(a * a * a)` with `const a : int = 2` outputs 8 rather than a
// saturated value. Memoised per expression, so a long chain is folded in linear time.
class ConstantFolder {
 public:
  explicit ConstantFolder(const sema::Model& model) : model_(model) {}

  std::optional<std::int64_t> fold(const ast::Expr& e) {
    if (auto it = memo_.find(&e); it != memo_.end()) return it->second;
    std::optional<std::int64_t> v = compute(e);
    memo_[&e] = v;
    return v;
  }

 private:
  std::optional<std::int64_t> compute(const ast::Expr& e) {
    using K = ast::ExprKind;
    switch (e.kind) {
      case K::IntLit: {
        errno = 0;
        long long n = std::strtoll(e.text.c_str(), nullptr, 10);
        if (errno == ERANGE) return std::nullopt;
        return n;
      }
      case K::Paren: return e.ops.empty() || !e.ops[0] ? std::nullopt : fold(*e.ops[0]);
      case K::NameRef: {
        const auto* v = ast::as<ast::VarDecl>(model_.target(e.name));
        if (!v || !v->isConst || !v->init || !active_.insert(v).second) return std::nullopt;
        std::optional<std::int64_t> r = fold(*v->init);
        active_.erase(v);
        return r;
      }
      case K::Unary: {
        if (e.uop != ast::UnaryOp::Neg || e.ops.empty() || !e.ops[0]) return std::nullopt;
        auto a = fold(*e.ops[0]);
        if (!a || *a == std::numeric_limits<std::int64_t>::min()) return std::nullopt;
        return -*a;
      }
      case K::Binary: {
        if (e.ops.size() != 2 || !e.ops[0] || !e.ops[1]) return std::nullopt;
        using B = ast::BinaryOp;
        if (e.bop != B::Plus && e.bop != B::Minus && e.bop != B::Mul && e.bop != B::Div && e.bop != B::Mod)
          return std::nullopt;
        auto a = fold(*e.ops[0]);
        if (!a) return std::nullopt;
        auto b = fold(*e.ops[1]);
        if (!b) return std::nullopt;
        std::int64_t r = 0;
        switch (e.bop) {
          case B::Plus: if (__builtin_add_overflow(*a, *b, &r)) return std::nullopt; return r;
          case B::Minus: if (__builtin_sub_overflow(*a, *b, &r)) return std::nullopt; return r;
          case B::Mul: if (__builtin_mul_overflow(*a, *b, &r)) return std::nullopt; return r;
          default:
            if (*b == 0 || (*a == std::numeric_limits<std::int64_t>::min() && *b == -1)) return std::nullopt;
            if (e.bop == B::Div) return *a / *b;
            r = *a % *b;
            return r != 0 && ((r < 0) != (*b < 0)) ? r + *b : r;
        }
      }
      default: return std::nullopt;
    }
  }

  const sema::Model& model_;
  std::unordered_map<const ast::Expr*, std::optional<std::int64_t>> memo_;
  std::set<const ast::VarDecl*> active_;
};

struct BoundSlot {
  const char* name;
  std::int64_t Bounds::*lo;  // null for core_clock_type (its minimum is 0)
  std::int64_t Bounds::*hi;
  std::vector<std::int64_t> Bounds::*values;  // a set that is not a range; null for the clock
};
const BoundSlot kBoundSlots[] = {
    {"core_nat", &Bounds::natMin, &Bounds::natMax, &Bounds::natValues},
    {"core_int", &Bounds::intMin, &Bounds::intMax, &Bounds::intValues},
    {"core_real", &Bounds::realMin, &Bounds::realMax, &Bounds::realValues},
    {"core_clock_type", nullptr, &Bounds::clockMax, nullptr},
};

csp::Value rangeSet(std::int64_t lo, std::int64_t hi) {
  std::vector<csp::Value> v;
  for (std::int64_t n = lo; n <= hi; ++n) v.push_back(csp::Value::integer(n));
  return csp::Value::set(std::move(v));
}

// The bound of `s` as a CSP set: its values when it is a set with holes, else its range.
csp::Value boundSet(const Bounds& b, const BoundSlot& s) {
  if (s.values && !(b.*(s.values)).empty()) {
    std::vector<csp::Value> v;
    for (std::int64_t n : b.*(s.values)) v.push_back(csp::Value::integer(n));
    return csp::Value::set(std::move(v));
  }
  return rangeSet(s.lo ? b.*(s.lo) : 0, b.*(s.hi));
}

// The number of values of a bound, saturated.
std::uint64_t boundSize(const Bounds& b, const BoundSlot& s) {
  if (s.values && !(b.*(s.values)).empty()) return (b.*(s.values)).size();
  const std::int64_t lo = s.lo ? b.*(s.lo) : 0, hi = b.*(s.hi);
  if (hi < lo) return 0;
  return static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;
}

// `{0..3}` or `{0, 29, 30}`, as a user would write the bound.
std::string boundText(const Bounds& b, const BoundSlot& s) {
  if (s.values && !(b.*(s.values)).empty()) {
    std::string out = "{";
    for (std::int64_t n : b.*(s.values)) out += (out.size() > 1 ? ", " : "") + std::to_string(n);
    return out + "}";
  }
  return "{" + std::to_string(s.lo ? b.*(s.lo) : 0) + ".." + std::to_string(b.*(s.hi)) + "}";
}

}  // namespace

struct Instantiation::Impl {
  const sema::Model* model = nullptr;
  // Scripts must outlive the evaluator that refers to them: declared first, destroyed last.
  std::vector<std::unique_ptr<csp::Script>> scripts;
  DiagnosticEngine cspDiags;  // the evaluator's own engine (also used at run time)
  std::unique_ptr<csp::Evaluator> csp;
  std::set<std::string, std::less<>> scriptNames;  // names some loaded CSP source defines

  std::vector<const ast::VarDecl*> constants;  // in model order
  std::map<const ast::Decl*, Value> overrides;  // levels 2–5
  std::map<const ast::Decl*, Value> parameters;  // `with parameter p of Op set to v`
  // `with constant c of Ctrl::ref set to v`: the constant of one machine instance only.
  std::map<std::pair<const ast::Decl*, const ast::Decl*>, Value> instanceConstants;
  mutable std::map<const ast::Decl*, Value> values;
  mutable std::set<const ast::Decl*> evaluating;
  std::map<const ast::Decl*, std::string> origin;
  std::vector<std::string> description;
  const Instantiation* self = nullptr;
  mutable int functionDepth = 0;  // nested calls of functions defined by postconditions

  std::string where(SourceRange r) const {
    if (!r.valid() || !model->sources) return "";
    LineCol lc = model->sources->lineCol(r.file, r.begin);
    return model->sources->path(r.file) + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column);
  }

  // The names RoboTool may give constant `c` in CSP: const_<container>_<c> for its own
  // container and for every instance path that reaches that container through references
  // (const_Pkg_Ctrl_stm_ref1_c) or through an interface it uses/requires/provides.
  std::vector<std::string> cspNames(const ast::VarDecl& c) const {
    std::vector<std::string> prefixes;
    const ast::Item* container = model->parentOf(c);
    if (container && container->kind == ast::ItemKind::VarList) container = model->parentOf(*container);
    std::vector<const ast::Decl*> containers;
    if (const auto* d = dynamic_cast<const ast::Decl*>(container)) containers.push_back(d);
    // Containers that use the interface declaring `c`.
    if (container && container->kind == ast::ItemKind::Interface) {
      for (const auto& f : model->files)
        for (const auto& it : f->items) forEachContainer(it.get(), [&](const ast::ContainerDecl& cd) {
          for (const auto& sub : cd.items)
            if (const auto* ir = ast::as<ast::InterfaceRef>(sub.get()))
              if (model->target(ir->target) == container) containers.push_back(&cd);
        });
    }
    for (const ast::Decl* d : containers) addPrefixes(d, prefixes, 0);
    std::vector<std::string> names;
    for (const std::string& p : prefixes) names.push_back("const_" + p + "_" + c.name.text);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    // The element's own form (`const_Pkg_Stm_c`) is applied last, so it wins over instance
    // forms (`const_Pkg_Ctrl_ref_c`): AutonomousChemicalDetector defines both, and only the
    // element form gives the verdicts its assertions expect.
    if (const auto* d = dynamic_cast<const ast::Decl*>(container)) {
      auto qn = model->qualifiedName.find(d);
      if (qn != model->qualifiedName.end()) {
        std::string own = "const_" + mangle(qn->second) + "_" + c.name.text;
        auto it = std::find(names.begin(), names.end(), own);
        if (it != names.end()) std::rotate(it, it + 1, names.end());
      }
    }
    return names;
  }

  template <class F> static void forEachContainer(const ast::Item* i, F f) {
    const auto* c = dynamic_cast<const ast::ContainerDecl*>(i);
    if (!c) return;
    f(*c);
    for (const auto& sub : c->items) forEachContainer(sub.get(), f);
  }

  void addPrefixes(const ast::Decl* d, std::vector<std::string>& out, int depth) const {
    auto qn = model->qualifiedName.find(d);
    out.push_back(mangle(qn != model->qualifiedName.end() ? qn->second : d->name.text));
    if (depth > 4) return;
    for (const auto& f : model->files)
      for (const auto& it : f->items) forEachContainer(it.get(), [&](const ast::ContainerDecl& cd) {
        for (const auto& sub : cd.items)
          if (const auto* r = ast::as<ast::ReferenceDecl>(sub.get()); r && model->target(r->target) == d) {
            std::vector<std::string> outer;
            addPrefixes(&cd, outer, depth + 1);
            for (const std::string& p : outer) out.push_back(p + "_" + r->name.text);
          }
      });
  }

  // Passes on the CSP diagnostics since `mark`, each once: a definition that fails is met again
  // by every definition that uses it.
  void forward(size_t mark, DiagnosticEngine& diags) {
    for (size_t k = mark; k < cspDiags.all().size(); ++k) {
      const Diagnostic& d = cspDiags.all()[k];
      if (forwarded.insert({d.code, d.message, d.range.file, d.range.begin}).second) diags.report(d);
    }
  }
  std::set<std::tuple<std::string, std::string, FileId, uint32_t>> forwarded;
  std::string lastCspMessage(size_t mark) const {
    if (cspDiags.all().size() > mark) return cspDiags.all().back().message;
    return "the CSP evaluation failed";
  }

  void load(std::unique_ptr<csp::Script> script) {
    for (const csp::Decl& d : script->decls) {
      scriptNames.insert(d.name);
      for (const std::string& n : d.names) scriptNames.insert(n);
    }
    csp->load(*script);
    scripts.push_back(std::move(script));
  }
};

// ---------------------------------------------------------------------------------------------
// Conversions between RoboChart values and CSPM values.

namespace {

bool fromCsp(const csp::Value& v, const sema::Type* t, const ValueDomain& dom, Value& out, std::string& why);

bool fromCspList(const std::vector<csp::Value>& items, const sema::Type* elem, const ValueDomain& dom,
                 std::vector<Value>& out, std::string& why) {
  for (const csp::Value& x : items) {
    Value y;
    if (!fromCsp(x, elem, dom, y, why)) return false;
    out.push_back(std::move(y));
  }
  return true;
}

bool fromCsp(const csp::Value& v, const sema::Type* t, const ValueDomain& dom, Value& out, std::string& why) {
  using sema::TypeKind;
  auto wrong = [&]() {
    why = "the CSP value " + csp::toString(v) + " is not a value of type " + sema::typeToString(t);
    return false;
  };
  if (!t) return wrong();
  switch (t->kind) {
    case TypeKind::Nat:
    case TypeKind::Int:
    case TypeKind::Real:
      if (!v.isInt()) return wrong();
      out = t->kind == TypeKind::Real && dom.kind() == DomainKind::Concrete ? Value::real(static_cast<double>(v.num))
                                                                          : Value::integer(v.num);
      return true;
    case TypeKind::Boolean:
      if (!v.isBool()) return wrong();
      out = Value::boolean(v.num != 0);
      return true;
    case TypeKind::Enum: {
      const auto* e = ast::as<ast::EnumDecl>(t->decl);
      if (!e || v.kind != csp::Value::Kind::Name) return wrong();
      for (size_t k = 0; k < e->literals.size(); ++k)
        if (enumLiteralEventName(e, static_cast<std::int64_t>(k), dom.model()) == v.text) {
          out = Value::enumLiteral(e, static_cast<std::int64_t>(k));
          return true;
        }
      return wrong();
    }
    case TypeKind::Given: {
      Value g;
      g.kind = ValueKind::Given;
      g.decl = t->decl;
      if (v.isInt()) {
        g.i = v.num;
      } else if (v.kind == csp::Value::Kind::Name) {
        size_t us = v.text.rfind('_');
        if (us == std::string::npos) return wrong();
        g.i = std::atoll(v.text.c_str() + us + 1);
      } else {
        return wrong();
      }
      out = g;
      return true;
    }
    case TypeKind::String:
      if (v.kind == csp::Value::Kind::String) {
        out = Value::string(v.text);
        return true;
      }
      if (v.isSeq()) {
        std::string s;
        for (const csp::Value& c : v.items) {
          if (!c.isInt()) return wrong();
          s.push_back(static_cast<char>(c.num));
        }
        out = Value::string(s);
        return true;
      }
      return wrong();
    case TypeKind::Set: {
      if (!v.isSet()) return wrong();
      std::vector<Value> elems;
      if (!fromCspList(v.items, t->args[0], dom, elems, why)) return false;
      out = Value::set(std::move(elems));
      return true;
    }
    case TypeKind::Seq: {
      if (!v.isSeq()) return wrong();
      std::vector<Value> elems;
      if (!fromCspList(v.items, t->args[0], dom, elems, why)) return false;
      out = Value::seq(std::move(elems));
      return true;
    }
    case TypeKind::Vector:
    case TypeKind::Matrix: {
      // A CSP sequence of the type's shape (a matrix: of rows), as the model's values are
      // (vector_values.h).
      if (!v.isSeq()) return wrong();
      std::vector<Value> elems;
      for (const csp::Value& x : v.items) {
        if (t->kind == TypeKind::Vector) {
          Value y;
          if (!fromCsp(x, t->args[0], dom, y, why)) return false;
          elems.push_back(std::move(y));
          continue;
        }
        if (!x.isSeq()) return wrong();
        std::vector<Value> row;
        if (!fromCspList(x.items, t->args[0], dom, row, why)) return false;
        elems.push_back(Value::seq(std::move(row)));
      }
      out = Value::seq(std::move(elems));
      if (!hasShape(out, t)) return wrong();
      return true;
    }
    case TypeKind::Product: {
      if (v.kind != csp::Value::Kind::Tuple || v.items.size() != t->args.size()) return wrong();
      std::vector<Value> elems;
      for (size_t k = 0; k < v.items.size(); ++k) {
        Value y;
        if (!fromCsp(v.items[k], t->args[k], dom, y, why)) return false;
        elems.push_back(std::move(y));
      }
      out = Value::tuple(std::move(elems));
      return true;
    }
    case TypeKind::Record: {
      const auto* r = ast::as<ast::RecordDecl>(t->decl);
      if (!r) return wrong();
      std::vector<Value> fields;
      if (r->fields.size() == 1) {
        Value y;
        if (!fromCsp(v, dom.model().typeOf(*r->fields[0]), dom, y, why)) return false;
        fields.push_back(std::move(y));
      } else {
        if (v.kind != csp::Value::Kind::Tuple || v.items.size() != r->fields.size()) return wrong();
        for (size_t k = 0; k < v.items.size(); ++k) {
          Value y;
          if (!fromCsp(v.items[k], dom.model().typeOf(*r->fields[k]), dom, y, why)) return false;
          fields.push_back(std::move(y));
        }
      }
      out = Value::record(r, std::move(fields));
      return true;
    }
    case TypeKind::Function:
    case TypeKind::Relation: {
      if (!v.isSet()) return wrong();
      std::vector<Value> pairs;
      for (const csp::Value& p : v.items) {
        if (p.kind != csp::Value::Kind::Tuple || p.items.size() != 2) return wrong();
        Value x, y;
        if (!fromCsp(p.items[0], t->args[0], dom, x, why) || !fromCsp(p.items[1], t->args[1], dom, y, why)) return false;
        pairs.push_back(Value::tuple({std::move(x), std::move(y)}));
      }
      out = Value::set(std::move(pairs));
      return true;
    }
    case TypeKind::Unit:
      out = Value::unit();
      return true;
    default:
      return wrong();
  }
}

bool toCsp(const Value& v, const sema::Model& model, csp::Value& out, std::string& why) {
  auto list = [&](const std::vector<Value>& elems, std::vector<csp::Value>& items) {
    for (const Value& e : elems) {
      csp::Value c;
      if (!toCsp(e, model, c, why)) return false;
      items.push_back(std::move(c));
    }
    return true;
  };
  std::vector<csp::Value> items;
  switch (v.kind) {
    case ValueKind::Int: out = csp::Value::integer(v.i); return true;
    case ValueKind::Real:
      if (v.r != static_cast<double>(static_cast<std::int64_t>(v.r))) {
        why = "the real value " + toSourceString(v) + " has no CSP spelling";
        return false;
      }
      out = csp::Value::integer(static_cast<std::int64_t>(v.r));
      return true;
    case ValueKind::Bool: out = csp::Value::boolean(v.i != 0); return true;
    case ValueKind::Enum:
      out = csp::Value::name(toEventString(v, model));
      return true;
    case ValueKind::Given:
      out = csp::Value::integer(v.i);  // CSP carriers of given types are integer sets
      return true;
    case ValueKind::Record:
      if (v.elems.size() == 1) return toCsp(v.elems[0], model, out, why);
      [[fallthrough]];
    case ValueKind::Tuple:
      if (!list(v.elems, items)) return false;
      out = csp::Value::tuple(std::move(items));
      return true;
    case ValueKind::Set:
      if (!list(v.elems, items)) return false;
      out = csp::Value::set(std::move(items));
      return true;
    case ValueKind::Seq:
      if (v.isString()) {
        out = csp::Value::string(v.stringText());
        return true;
      }
      if (!list(v.elems, items)) return false;
      out = csp::Value::seq(std::move(items));
      return true;
    case ValueKind::Unit:
      why = "no value";
      return false;
  }
  return false;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Instantiation::~Instantiation() = default;

std::optional<Value> Instantiation::parameter(const ast::Decl* paramDecl) const {
  auto it = impl_->parameters.find(paramDecl);
  if (it == impl_->parameters.end()) return std::nullopt;
  return it->second;
}

Value Instantiation::constant(const ast::Decl* constDecl, const ast::Decl* instance) const {
  if (instance)
    if (auto it = impl_->instanceConstants.find({instance, constDecl}); it != impl_->instanceConstants.end())
      return it->second;
  return constant(constDecl);
}

Value Instantiation::constant(const ast::Decl* constDecl) const {
  if (auto it = impl_->values.find(constDecl); it != impl_->values.end()) return it->second;
  if (auto it = impl_->overrides.find(constDecl); it != impl_->overrides.end()) return it->second;
  const auto* v = ast::as<ast::VarDecl>(constDecl);
  const sema::Type* type = v ? model().typeOf(*v) : nullptr;
  Value result = domain_->defaultValue(type);
  // Level 1: the initialiser, evaluated lazily (it may name other constants); a cycle or an
  // evaluation failure leaves the default (instantiate reports it).
  if (v && v->init && !impl_->evaluating.count(constDecl)) {
    impl_->evaluating.insert(constDecl);
    ExpressionEvaluator ev(*this);
    NoVariables env;
    Value init;
    if (ev.evaluate(*v->init, env, init) == EvalStatus::Ok) result = domain_->coerce(type, std::move(init));
    impl_->evaluating.erase(constDecl);
  }
  impl_->values[constDecl] = result;
  return result;
}

namespace {

// The parameters of a function being called, for its postconditions.
class ParameterValues : public Environment {
 public:
  ParameterValues(const ast::FunctionDecl& f, const std::vector<Value>& args) {
    for (std::size_t k = 0; k < f.params.size() && k < args.size(); ++k) values_[f.params[k].get()] = args[k];
  }
  bool lookup(const ast::Decl* d, Value& out) override {
    auto it = values_.find(d);
    if (it == values_.end()) return false;
    out = it->second;
    return true;
  }
  std::int64_t since(const ast::Decl*) override { return 0; }
  std::int64_t sinceEntry(const ast::Decl*) override { return 0; }

 private:
  std::map<const ast::Decl*, Value> values_;
};

const ast::Expr* stripParen(const ast::Expr* e) {
  while (e && e->kind == ast::ExprKind::Paren && !e->ops.empty()) e = e->ops[0].get();
  return e;
}

// `result == E` or `E == result`: E; otherwise null.
const ast::Expr* resultEquation(const ast::Expr* e) {
  e = stripParen(e);
  if (!e || e->kind != ast::ExprKind::Binary || e->bop != ast::BinaryOp::Eq || e->ops.size() != 2) return nullptr;
  const ast::Expr* l = stripParen(e->ops[0].get());
  const ast::Expr* r = stripParen(e->ops[1].get());
  if (l && l->kind == ast::ExprKind::Result) return r;
  if (r && r->kind == ast::ExprKind::Result) return l;
  return nullptr;
}

}  // namespace

// A function's value from its postconditions, as RoboTool derives a body from them: the first
// `result == E` (unguarded) or `G => result == E` whose guard holds gives E. Nullopt when no
// postcondition has this form or no guard holds.
std::optional<EvalStatus> Instantiation::valueFromPostconditions(const ast::FunctionDecl* function,
                                                                 const std::vector<Value>& args, Value& out,
                                                                 std::string* message) const {
  constexpr int kMaxDepth = 64;
  bool anyEquation = false;
  for (const auto& c : function->conditions) {
    if (!c->isPost || !c->expr) continue;
    const ast::Expr* body = stripParen(c->expr.get());
    const ast::Expr* guard = nullptr;
    const ast::Expr* value = resultEquation(body);
    if (!value && body->kind == ast::ExprKind::Binary && body->bop == ast::BinaryOp::Implies && body->ops.size() == 2) {
      guard = body->ops[0].get();
      value = resultEquation(body->ops[1].get());
    }
    if (!value) continue;
    anyEquation = true;
    if (impl_->functionDepth >= kMaxDepth) {
      if (message)
        *message = "calling " + function->name.text + ": its postconditions recurse more than " +
                   std::to_string(kMaxDepth) + " calls deep";
      return EvalStatus::Error;
    }
    ++impl_->functionDepth;
    ParameterValues env(*function, args);
    ExpressionEvaluator ev(*this);
    EvalStatus s = EvalStatus::Ok;
    bool applies = true;
    if (guard) {
      Value g;
      s = ev.evaluate(*guard, env, g);
      applies = s == EvalStatus::Ok && g.isTrue();
    }
    if (s == EvalStatus::Ok && applies) s = ev.evaluate(*value, env, out);
    --impl_->functionDepth;
    if (s != EvalStatus::Ok) {
      // A function that recurses says so once, not once per level (64 levels made a 2 KB message).
      const std::string calling = "calling " + function->name.text;
      if (message)
        *message = ev.message().rfind(calling + " ", 0) == 0 || ev.message().rfind(calling + ":", 0) == 0
                       ? ev.message()
                       : calling + " (its postcondition): " + ev.message();
      return s;
    }
    if (applies) {
      out = domain_->coerce(model().typeOf(*function), std::move(out));
      return EvalStatus::Ok;
    }
  }
  (void)anyEquation;
  return std::nullopt;
}

EvalStatus Instantiation::callFunction(const ast::FunctionDecl* function, const std::vector<Value>& args,
                                       Value& out, std::string* message) const {
  const sema::Type* resultType = model().typeOf(*function);
  auto qn = model().qualifiedName.find(function);
  std::vector<std::string> names;
  if (qn != model().qualifiedName.end()) names.push_back(mangle(qn->second));
  names.push_back(function->name.text);
  for (const std::string& name : names) {
    if (!impl_->scriptNames.count(name)) continue;
    std::vector<csp::Value> cargs;
    std::string why;
    for (const Value& a : args) {
      csp::Value c;
      if (!toCsp(a, model(), c, why)) {
        if (message) *message = "calling " + function->name.text + ": " + why;
        return EvalStatus::Error;
      }
      cargs.push_back(std::move(c));
    }
    size_t mark = impl_->cspDiags.all().size();
    std::optional<csp::Value> r = impl_->csp->call(name, std::move(cargs), function->name.range);
    if (!r) {
      if (message) *message = "the CSP body of " + function->name.text + " failed: " + impl_->lastCspMessage(mark);
      return EvalStatus::Error;
    }
    if (!fromCsp(*r, resultType, *domain_, out, why)) {
      if (message) *message = "the CSP body of " + function->name.text + ": " + why;
      return EvalStatus::Error;
    }
    return EvalStatus::Ok;
  }
  // No CSP body: a postcondition `result == E` defines the value.
  if (auto s = valueFromPostconditions(function, args, out, message)) return *s;
  // Nothing defines it: RoboTool's stub returns the result type's default ("0 in every case").
  // Not silently: the verdict says which function it was.
  out = domain_->defaultValue(resultType);
  if (domain_->wantsNote(function->name.range))
    domain_->noteOutOfBounds(function->name.range,
                           function->name.text + " has no body (no CSP definition and no postcondition `result == E` "
                           "that applies to " + std::to_string(args.size()) + " argument value(s)): its value is taken as " +
                           toSourceString(out) + ", RoboTool's default; define it in a csp block or instantiations.csp");
  return EvalStatus::Ok;
}

std::vector<std::string> Instantiation::describe() const { return impl_->description; }

void defineCspBounds(csp::Evaluator& evaluator, const Bounds& bounds, const sema::Model& model,
                     std::vector<std::unique_ptr<csp::Script>>& scripts, DiagnosticEngine& diags,
                     const std::set<std::string, std::less<>>& skip) {
  constexpr std::uint64_t kEager = 1u << 16;
  for (const BoundSlot& s : kBoundSlots) {
    if (skip.count(s.name)) continue;
    if (boundSize(bounds, s) <= kEager || !model.sources) {
      if (boundSize(bounds, s) <= kEager) evaluator.define(s.name, boundSet(bounds, s));
      continue;
    }
    // A large range (`count < 50000000` widens core_nat that far) as an expression, evaluated
    // only when a csp block reads it: the set is never built for nothing.
    const std::string text = std::string("nametype ") + s.name + " = " + boundText(bounds, s) + "\n";
    FileId id = model.sources->addBuffer(std::string("<bound ") + s.name + ">", text);
    scripts.push_back(std::make_unique<csp::Script>(csp::parseScript(id, model.sources->text(id), 0, diags)));
    evaluator.load(*scripts.back());
  }
}

namespace {

// Files that csp blocks and instantiations.csp include are read from the project's folders
// and the folder of the file that includes them.
csp::IncludeOptions includeOptions(const sema::Model& model, const InstantiationRequest& request, FileId from) {
  csp::IncludeOptions o;
  o.sources = model.sources;
  o.folders.assign(request.roots.begin(), request.roots.end());
  if (model.sources && from != kNoFile)
    o.folders.push_back(std::filesystem::path(model.sources->path(from)).parent_path());
  return o;
}

}  // namespace

std::unique_ptr<Instantiation> instantiate(const sema::Model& model, const InstantiationRequest& request,
                                           DiagnosticEngine& diags) {
  std::unique_ptr<Instantiation> inst(new Instantiation());
  inst->impl_ = std::make_unique<Instantiation::Impl>();
  Instantiation::Impl& impl = *inst->impl_;
  impl.model = &model;
  impl.self = inst.get();
  impl.csp = std::make_unique<csp::Evaluator>(impl.cspDiags);

  // Level 1: defaults, widened by the literals of the user's own files and by the values their
  // constant expressions compute; their string literals join the string carrier.
  Bounds bounds;
  std::int64_t maxLiteral = -1, minComputed = 0, maxComputed = -1;
  ConstantFolder folder(model);
  std::set<std::string> strings;
  ModelWalker walker;
  walker.onExpr = [&](const ast::Expr& e) {
    if (e.kind == ast::ExprKind::StringLit) {
      strings.insert(e.text);
      return;
    }
    const std::optional<std::int64_t> v = folder.fold(e);
    if (!v) return;
    if (e.kind == ast::ExprKind::IntLit) maxLiteral = std::max<std::int64_t>(maxLiteral, *v);
    minComputed = std::min(minComputed, *v);
    maxComputed = std::max(maxComputed, *v);
  };
  walker.onConst = [&](const ast::VarDecl& v) { impl.constants.push_back(&v); };
  for (const auto& f : model.files) {
    if (model.isBuiltin(f.get()) || f->isAssertions) continue;
    for (const auto& it : f->items) walker.item(it.get());
  }
  std::map<std::string, std::string> boundOrigin;
  for (const BoundSlot& s : kBoundSlots) boundOrigin[s.name] = "default";
  if (maxLiteral >= 0) {
    // Integer literals are never negative (language.md §1), so the union is a range.
    bounds.natMax = std::max(bounds.natMax, maxLiteral);
    bounds.intMax = std::max(bounds.intMax, maxLiteral);
    bounds.realMax = std::max(bounds.realMax, maxLiteral);
    for (const char* n : {"core_nat", "core_int", "core_real"})
      boundOrigin[n] = "default widened to the largest literal " + std::to_string(maxLiteral);
  }
  if (maxComputed > std::max<std::int64_t>(maxLiteral, bounds.intMax) || minComputed < bounds.intMin) {
    bounds.natMax = std::max(bounds.natMax, maxComputed);
    bounds.intMax = std::max(bounds.intMax, maxComputed);
    bounds.realMax = std::max(bounds.realMax, maxComputed);
    bounds.intMin = std::min(bounds.intMin, minComputed);
    bounds.realMin = std::min(bounds.realMin, minComputed);
    for (const char* n : {"core_nat", "core_int", "core_real"})
      boundOrigin[n] = "default widened to the values the model's constant expressions compute (" +
                       std::to_string(minComputed) + " to " + std::to_string(maxComputed) + ")";
  }
  bounds.stringLiterals.assign(strings.begin(), strings.end());

  // What CSP text may use without defining it.
  defineCspBounds(*impl.csp, bounds, model, impl.scripts, impl.cspDiags);
  impl.csp->define("core_boolean", csp::Value::set({csp::Value::boolean(false), csp::Value::boolean(true)}));
  for (const auto& f : model.files)
    for (const auto& it : f->items)
      if (const auto* e = ast::as<ast::EnumDecl>(it.get())) {
        std::vector<csp::Value> lits;
        for (size_t k = 0; k < e->literals.size(); ++k) {
          std::string n = enumLiteralEventName(e, static_cast<std::int64_t>(k), model);
          impl.csp->define(n, csp::Value::name(n));
          lits.push_back(csp::Value::name(n));
        }
        auto qn = model.qualifiedName.find(e);
        if (qn != model.qualifiedName.end()) impl.csp->define(mangle(qn->second), csp::Value::set(std::move(lits)));
      }

  // RoboTool's field selectors of records (`Pkg_Rec_field(r)`), which CSP bodies of functions
  // use (AutonomousChemicalDetector). Records are tuples in CSP (a one-field record its value).
  if (model.sources) {
    std::string selectors;
    for (const auto& f : model.files) {
      if (model.isBuiltin(f.get())) continue;
      for (const auto& it : f->items) {
        const auto* r = ast::as<ast::RecordDecl>(it.get());
        auto qn = r ? model.qualifiedName.find(r) : model.qualifiedName.end();
        if (!r || qn == model.qualifiedName.end() || r->fields.empty()) continue;
        std::string pattern;
        for (size_t k = 0; k < r->fields.size(); ++k) pattern += (k ? ", x" : "x") + std::to_string(k);
        if (r->fields.size() > 1) pattern = "(" + pattern + ")";
        for (size_t k = 0; k < r->fields.size(); ++k)
          selectors += mangle(qn->second) + "_" + r->fields[k]->name.text + "(" + pattern + ") = x" +
                       std::to_string(k) + "\n";
      }
    }
    if (!selectors.empty()) {
      FileId id = model.sources->addBuffer("<record field selectors>", selectors);
      impl.load(std::make_unique<csp::Script>(csp::parseScript(id, model.sources->text(id), 0, impl.cspDiags)));
    }
  }

  // Level 2: instantiations.csp under each root.
  size_t mark = impl.cspDiags.all().size();
  for (const std::string& root : request.roots) {
    std::vector<std::filesystem::path> candidates = {std::filesystem::path(root) / "instantiations.csp"};
    candidates.push_back(request.timed ? std::filesystem::path(root) / "csp-gen" / "timed" / "instantiations.csp"
                                       : std::filesystem::path(root) / "csp-gen" / "instantiations.csp");
    for (const auto& path : candidates) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec) || !model.sources) continue;
      std::string err;
      FileId id = model.sources->addFile(path.string(), &err);
      if (id == kNoFile) {
        diags.warning("INST1", {}, "cannot read " + path.string() + ": " + err);
        continue;
      }
      auto script = std::make_unique<csp::Script>(csp::parseScript(id, model.sources->text(id), 0, impl.cspDiags));
      csp::expandIncludes(*script, id, includeOptions(model, request, id), impl.cspDiags);
      impl.load(std::move(script));
      impl.description.push_back("loaded " + path.string());
    }
  }
  // Level 3: the csp blocks of the assertion file that apply to this semantics.
  if (request.assertionsFile) {
    for (const auto& it : request.assertionsFile->items) {
      const auto* b = ast::as<ast::CspBlock>(it.get());
      if (!b) continue;
      if ((b->timing == ast::Timing::Timed && !request.timed) || (b->timing == ast::Timing::Untimed && request.timed))
        continue;
      auto script = std::make_unique<csp::Script>(
          csp::parseScript(b->textRange.file, b->text, b->textRange.begin, impl.cspDiags));
      csp::expandIncludes(*script, b->textRange.file, includeOptions(model, request, b->textRange.file), impl.cspDiags);
      impl.load(std::move(script));
    }
  }
  impl.forward(mark, diags);

  // The location of the (last) definition of a CSP name, for describe().
  auto cspOrigin = [&](const std::string& name) -> std::string {
    std::string at;
    for (const auto& s : impl.scripts)
      for (const csp::Decl& d : s->decls)
        if (d.name == name) at = impl.where(d.nameRange);
    return at.empty() ? "csp" : at;
  };
  auto cspValue = [&](const std::string& name) -> std::optional<csp::Value> {
    size_t m = impl.cspDiags.all().size();
    auto v = impl.csp->value(name);
    impl.forward(m, diags);
    return v;
  };
  auto setBound = [&](const BoundSlot& s, const csp::Value& v, const std::string& from, SourceRange at) {
    if (!v.isSet() || v.items.empty() || !std::all_of(v.items.begin(), v.items.end(), [](const csp::Value& x) { return x.isInt(); })) {
      diags.error("INST2", at, std::string(s.name) + " must be a non-empty set of integers, but it is " + csp::toString(v));
      return;
    }
    std::int64_t lo = v.items.front().num, hi = v.items.back().num;
    const bool isRange = static_cast<std::uint64_t>(hi - lo) + 1 == v.items.size();
    if (!isRange && !s.values) {
      diags.warning("INST3", at, std::string(s.name) + " = " + csp::toString(v) + " is not a range; using {" +
                                     std::to_string(lo) + ".." + std::to_string(hi) + "}");
    }
    if (s.values) {
      // Kept exactly as declared: a set with holes is not its hull (FDR reads it as written).
      (bounds.*(s.values)).clear();
      if (!isRange)
        for (const csp::Value& x : v.items) (bounds.*(s.values)).push_back(x.num);
    }
    if (s.lo) bounds.*(s.lo) = lo;
    bounds.*(s.hi) = hi;
    boundOrigin[s.name] = from;
  };
  // A bound given on the command line (level 5) replaces the CSP definition, which is then not
  // evaluated at all: so `--set core_nat=…` is the way past an instantiations.csp that does not
  // evaluate (RoboTool writes some that use its own library and the model's given types).
  std::set<std::string> boundsSet;
  for (const auto& [name, text] : request.sets)
    for (const BoundSlot& s : kBoundSlots)
      if (name == s.name) boundsSet.insert(name);
  for (const BoundSlot& s : kBoundSlots)
    if (impl.scriptNames.count(s.name) && !boundsSet.count(s.name)) {
      if (auto v = cspValue(s.name)) setBound(s, *v, cspOrigin(s.name), {});
      else {  // suggest the default (level 1) bound
        const std::int64_t lo = s.lo ? bounds.*(s.lo) : 0, hi = bounds.*(s.hi);
        const std::string range = "{" + std::string(lo < 0 ? " " : "") + std::to_string(lo) + ".." + std::to_string(hi) + "}";
        diags.error("INST10", {}, std::string(s.name) + " (" + cspOrigin(s.name) +
                                      ") does not evaluate; give the bound on the command line instead, e.g. --set '" +
                                      s.name + "=" + range + "'");
      }
    }

  // Level 5 for bounds (the domain must exist before any constant is evaluated).
  struct SetItem {
    std::string name;
    std::optional<csp::Value> value;
  };
  std::vector<SetItem> sets;
  for (const auto& [name, text] : request.sets) {
    SetItem item{name, std::nullopt};
    if (model.sources) {
      FileId id = model.sources->addBuffer("<--set " + name + ">", text);
      size_t m = impl.cspDiags.all().size();
      csp::ExprPtr e = csp::parseExpression(id, model.sources->text(id), 0, impl.cspDiags);
      if (e) item.value = impl.csp->evaluate(*e);
      impl.forward(m, diags);
    }
    if (!item.value) {
      // CSPM reads `{-` as the start of a block comment, an easy slip in a negative range.
      std::string spaced = text;
      for (size_t at = spaced.find("{-"); at != std::string::npos; at = spaced.find("{-", at + 3)) spaced.insert(at + 1, " ");
      diags.error("INST4", {}, "--set " + name + "=" + text + ": the value is not a CSPM expression that evaluates" +
                                   (spaced != text ? " (CSPM reads '{-' as the start of a comment: write '" + spaced + "')"
                                                   : std::string()));
      continue;
    }
    bool isBound = false;
    for (const BoundSlot& s : kBoundSlots)
      if (name == s.name) {
        setBound(s, *item.value, "--set", {});
        isBound = true;
      }
    if (name == "seqMaxLength" || name == "givenTypeSize") {
      isBound = true;
      if (!item.value->isInt() || item.value->num < 0 || item.value->num > 64) {
        diags.error("INST4", {}, "--set " + name + " needs a small non-negative integer");
      } else if (name == "seqMaxLength") {
        bounds.seqMaxLength = static_cast<size_t>(item.value->num);
      } else {
        bounds.givenTypeSize = static_cast<size_t>(item.value->num);
      }
    }
    if (!isBound) sets.push_back(std::move(item));
  }
  // The bounds are final: give CSP the final ranges where no CSP source defined them.
  {
    std::set<std::string, std::less<>> keep;  // defined by a CSP source and not by --set
    for (const BoundSlot& s : kBoundSlots)
      if (impl.scriptNames.count(s.name) && !boundsSet.count(s.name)) keep.insert(s.name);
    defineCspBounds(*impl.csp, bounds, model, impl.scripts, impl.cspDiags, keep);
  }
  // A given type `type T` whose carrier CSP defines (`nametype Pkg_T = {0,1}`, as the
  // AutonomousChemicalDetector tests do) has that many values; CSP sees them as 0, 1, ….
  for (const auto& f : model.files)
    for (const auto& it : f->items)
      if (const auto* g = ast::as<ast::GivenType>(it.get()); g && !model.isBuiltin(f.get())) {
        auto qn = model.qualifiedName.find(g);
        if (qn == model.qualifiedName.end() || !impl.scriptNames.count(mangle(qn->second))) continue;
        auto v = cspValue(mangle(qn->second));
        if (v && v->isSet() && !v->items.empty()) bounds.givenSizes[g] = v->items.size();
      }
  // `core_string` (RoboTool's instantiations.csp: `nametype core_string = LSeq(Char, 2)`, or a
  // finite `LSeq({'a'}, 1)`): a set of strings (a string is a sequence of characters in CSP;
  // `<>` is the empty string) is the carrier of `string`, exactly.
  {
    std::optional<csp::Value> v;
    std::string from;
    for (auto& item : sets)
      if (item.name == "core_string") {
        v = item.value;
        from = "--set";
      }
    std::erase_if(sets, [](const SetItem& item) { return item.name == "core_string"; });
    if (!v && impl.scriptNames.count("core_string")) {
      v = impl.csp->value("core_string");  // its problems are the warning below, not errors
      from = cspOrigin("core_string");
      // RoboTool's default, LSeq(Char, 2), names every character: too many to enumerate. The
      // default carrier stands in for it, with a warning (it is not an error: FDR reads it).
      if (!v)
        diags.warning("INST12", {}, "core_string (" + from +
                                        ") does not evaluate; strings take the default carrier (sequences of at most "
                                        "seqMaxLength of 'a' and 'b', and the model's literals); give the strings with "
                                        "--set 'core_string={\"a\", \"b\"}'");
    }
    if (v) {
      std::vector<std::string> texts;
      bool ok = v->isSet();
      for (const csp::Value& x : ok ? v->items : std::vector<csp::Value>{}) {
        if (x.kind == csp::Value::Kind::String) texts.push_back(x.text);
        else if (x.isSeq() && x.items.empty()) texts.emplace_back();
        else ok = false;
      }
      if (!ok) {
        diags.error("INST2", {}, "core_string must be a set of strings (sequences of characters), but it is " +
                                     csp::toString(*v));
      } else {
        std::sort(texts.begin(), texts.end());
        texts.erase(std::unique(texts.begin(), texts.end()), texts.end());
        bounds.stringValues = std::move(texts);
        impl.description.push_back("core_string = " + csp::toString(*v) + " from " + from);
      }
    }
  }
  inst->domain_ = std::make_unique<ValueDomain>(request.domain, bounds, model);

  for (const BoundSlot& s : kBoundSlots)
    impl.description.push_back(std::string(s.name) + " = " + boundText(bounds, s) + " from " + boundOrigin[s.name]);

  // Constants: RoboTool's names for each, and the constants each --set item names.
  std::map<const ast::Decl*, std::vector<std::string>> names;
  for (const ast::VarDecl* c : impl.constants) names[c] = impl.cspNames(*c);
  auto qualified = [&](const ast::Decl* d) {
    auto it = model.qualifiedName.find(d);
    return it != model.qualifiedName.end() ? it->second : d->name.text;
  };
  auto constantsNamed = [&](const std::string& name) {
    std::vector<const ast::VarDecl*> matches;
    for (const ast::VarDecl* c : impl.constants) {
      const auto& ns = names[c];
      if (std::find(ns.begin(), ns.end(), name) != ns.end()) matches.push_back(c);
    }
    if (matches.empty())
      for (const ast::VarDecl* c : impl.constants)
        if (qualified(c) == name) matches.push_back(c);
    if (matches.empty())
      for (const ast::VarDecl* c : impl.constants) {
        std::string q = qualified(c);
        if (q.size() > name.size() && q.compare(q.size() - name.size(), name.size(), name) == 0 &&
            q.compare(q.size() - name.size() - 2, 2, "::") == 0)
          matches.push_back(c);
      }
    return matches;
  };
  // As for bounds, a constant the command line sets is not evaluated from CSP.
  std::set<const ast::Decl*> namedBySet;
  for (const SetItem& item : sets)
    if (auto m = constantsNamed(item.name); m.size() == 1) namedBySet.insert(m[0]);

  // Constants, levels 2–3: a CSP definition under one of RoboTool's names.
  for (const ast::VarDecl* c : impl.constants) {
    if (namedBySet.count(c)) continue;
    for (const std::string& n : names[c]) {
      if (!impl.scriptNames.count(n)) continue;
      auto v = cspValue(n);
      if (!v) continue;
      Value val;
      std::string why;
      if (!fromCsp(*v, model.typeOf(*c), inst->domain(), val, why)) {
        diags.error("INST5", c->name.range, "constant " + c->name.text + " (" + n + "): " + why);
        continue;
      }
      impl.overrides[c] = val;
      impl.origin[c] = n + " from " + cspOrigin(n);
    }
  }
  // Level 5 before level 4: a --set value must survive the with clauses.
  std::set<const ast::Decl*> setByCommandLine;
  for (const SetItem& item : sets) {
    const std::vector<const ast::VarDecl*> matches = constantsNamed(item.name);
    if (matches.size() != 1) {
      diags.error("INST6", {}, "--set " + item.name + ": " +
                                   (matches.empty() ? std::string("no bound or constant has this name")
                                                    : "ambiguous, it names " + qualified(matches[0]) + " and " +
                                                          qualified(matches[1])));
      continue;
    }
    Value val;
    std::string why;
    if (!fromCsp(*item.value, model.typeOf(*matches[0]), inst->domain(), val, why)) {
      diags.error("INST5", {}, "--set " + item.name + ": " + why);
      continue;
    }
    impl.overrides[matches[0]] = val;
    impl.origin[matches[0]] = "--set " + item.name;
    setByCommandLine.insert(matches[0]);
  }
  // Level 4: the assertion's with clauses.
  if (request.with) {
    for (const ast::WithParam& wp : *request.with) {
      if (wp.isParameter) {
        // The parameter of the operation being checked: its value for the whole check.
        const ast::Decl* param = model.target(wp.name);
        if (!param || !wp.value) continue;  // resolution already reported it
        ExpressionEvaluator ev(*inst);
        NoVariables env;
        Value val;
        if (ev.evaluate(*wp.value, env, val) != EvalStatus::Ok) {
          diags.error("INST9", ev.range().valid() ? ev.range() : wp.range,
                      "with parameter " + wp.name.text + ": " + ev.message());
          continue;
        }
        impl.parameters[param] = inst->domain().coerce(model.typeOf(*param), std::move(val));
        continue;
      }
      const ast::Decl* target = model.target(wp.name);
      std::vector<const ast::VarDecl*> matches;
      for (const ast::VarDecl* c : impl.constants) {
        if (target ? c != target : c->name.text != wp.name.text) continue;
        if (!target && !wp.owner.empty()) {
          // Keep the constants whose RoboTool name mentions the owner (container or instance).
          std::string owner = "_" + mangle(wp.owner.str()) + "_" + c->name.text;
          const auto& ns = names[c];
          if (!std::any_of(ns.begin(), ns.end(), [&](const std::string& n) {
                return n.size() >= owner.size() && n.compare(n.size() - owner.size(), owner.size(), owner) == 0;
              }))
            continue;
        }
        matches.push_back(c);
      }
      if (target && matches.empty())
        if (const auto* v = ast::as<ast::VarDecl>(target); v && v->isConst) matches.push_back(v);
      if (matches.empty()) {
        diags.error("INST8", wp.range, "with constant " + wp.name.text + ": no such constant");
        continue;
      }
      if (matches.size() > 1) {
        diags.error("INST8", wp.range, "with constant " + wp.name.text + ": ambiguous");
        continue;
      }
      if (setByCommandLine.count(matches[0]) || !wp.value) continue;
      ExpressionEvaluator ev(*inst);
      NoVariables env;
      Value val;
      if (ev.evaluate(*wp.value, env, val) != EvalStatus::Ok) {
        diags.error("INST9", ev.range().valid() ? ev.range() : wp.range, "with constant " + wp.name.text + ": " + ev.message());
        continue;
      }
      const sema::Type* t = model.typeOf(*matches[0]);
      val = inst->domain().coerce(t, std::move(val));
      if (!inst->domain().contains(t, val))
        diags.warning("INST10", wp.range, "with constant " + wp.name.text + ": the value " + toSourceString(val) +
                                              " lies outside the finite type " + sema::typeToString(t));
      // A clause naming the constant through a machine reference (`c of C::stm_ref0`) sets it
      // for that instance only (test12 references one machine twice with different values).
      const auto* owner = ast::as<ast::ReferenceDecl>(model.target(wp.owner));
      if (owner && owner->refKind == ast::RefKind::Sref) {
        impl.instanceConstants[{owner, matches[0]}] = val;
        continue;
      }
      impl.overrides[matches[0]] = val;
      impl.origin[matches[0]] = "with clause at " + impl.where(wp.range);
    }
  }
  // Initialisers evaluated while reading with clauses may have seen earlier overrides only.
  impl.values.clear();
  // Level 1 for the rest (initialisers), and CSP gets the final values of every constant that
  // no CSP source defines, so that function bodies see them.
  for (const ast::VarDecl* c : impl.constants) {
    if (!impl.overrides.count(c) && c->init) {
      ExpressionEvaluator ev(*inst);
      NoVariables env;
      Value v;
      if (ev.evaluate(*c->init, env, v) != EvalStatus::Ok)
        diags.error("INST11", ev.range().valid() ? ev.range() : c->init->range,
                    "the initial value of constant " + c->name.text + " does not evaluate: " + ev.message());
      impl.origin[c] = "its initialiser";
    }
    Value v = inst->constant(c);
    for (const std::string& n : names[c])
      if (!impl.scriptNames.count(n)) {
        csp::Value cv;
        std::string why;
        if (toCsp(v, model, cv, why)) impl.csp->define(n, cv);
      }
    impl.description.push_back(qualified(c) + " = " + toSourceString(v) + " from " +
                               (impl.origin.count(c) ? impl.origin[c] : std::string("default")));
  }
  return inst;
}

}  // namespace rc::semantics
