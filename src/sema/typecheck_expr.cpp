// Type checking, part 2: expressions (language.md §8), generic functions and the numeric
// tower nat ⊑ int ⊑ real. An ill-typed expression gets the Error type, compatible with
// everything, so one mistake gives one diagnostic.
#include <algorithm>

#include "sema/typecheck_internal.h"

namespace rc::sema::detail {

using namespace ast;

namespace {

int rank(const Type* t) {
  switch (t->kind) {
    case TypeKind::Nat: return 1;
    case TypeKind::Int: return 2;
    case TypeKind::Real: return 3;
    default: return 0;
  }
}

const Expr* stripParens(const Expr* e) {
  while (e && e->kind == ExprKind::Paren && !e->ops.empty()) e = e->ops[0].get();
  return e;
}

// Error, or a type variable inside a generic function's body: nothing is known about it.
bool unknown(const Type* t) { return isError(t) || t->kind == TypeKind::TypeVar; }

bool containsTypeVar(const Type* t) {
  if (!t) return false;
  if (t->kind == TypeKind::TypeVar) return true;
  return std::any_of(t->args.begin(), t->args.end(), containsTypeVar);
}

bool containsError(const Type* t) {
  if (!t) return false;
  if (t->kind == TypeKind::Error) return true;
  return std::any_of(t->args.begin(), t->args.end(), containsError);
}

// May values of these types be compared with `==`? Either fits the other, numbers always, and
// sets and sequences when their elements may be compared (RoboTool compares a Seq(int) with a
// set of ints in its own library).
bool comparable(const Type* a, const Type* b) {
  if (containsTypeVar(a) || containsTypeVar(b) || compatible(a, b) || compatible(b, a)) return true;
  if (isNumeric(a) && isNumeric(b)) return true;
  auto collection = [](const Type* t) { return t->kind == TypeKind::Set || t->kind == TypeKind::Seq; };
  if (collection(a) && collection(b)) return comparable(a->args[0], b->args[0]);
  if (a->kind == b->kind && a->args.size() == b->args.size() && a->decl == b->decl && !a->args.empty()) {
    for (size_t i = 0; i < a->args.size(); ++i)
      if (!comparable(a->args[i], b->args[i])) return false;
    return true;
  }
  return false;
}

}  // namespace

// The least type both fit in, or null when there is none.
const Type* TypeChecker::lub(const Type* a, const Type* b) {
  if (!a || isError(a)) return b;
  if (!b || isError(b)) return a;
  if (a == b) return a;
  // Inside a generic function's body nothing more is known about values of type ?X.
  if (containsTypeVar(a) || containsTypeVar(b)) return a;
  if (isNumeric(a) && isNumeric(b)) return rank(a) >= rank(b) ? a : b;
  if (a->kind == b->kind && a->args.size() == b->args.size() && a->dims == b->dims && a->decl == b->decl &&
      !a->args.empty()) {
    std::vector<const Type*> args;
    for (size_t i = 0; i < a->args.size(); ++i) {
      const Type* l = lub(a->args[i], b->args[i]);
      if (!l) return nullptr;
      args.push_back(l);
    }
    return tt_.make(a->kind, std::move(args), a->dims, a->decl, a->name);
  }
  if (compatible(a, b)) return a;
  if (compatible(b, a)) return b;
  return nullptr;
}

bool TypeChecker::unify(const Type* p, const Type* a, std::map<std::string, const Type*>& b) {
  if (!p || !a || isError(a) || isError(p)) return true;
  if (p->kind == TypeKind::TypeVar) {
    auto it = b.find(p->name);
    if (it == b.end()) {
      b[p->name] = a;
      return true;
    }
    const Type* l = lub(it->second, a);
    if (!l) return false;
    it->second = l;
    return true;
  }
  if (!containsTypeVar(p)) return compatible(p, a);
  auto pairOf = [&](const Type* x, const Type* y) { return tt_.product({x, y}); };
  switch (p->kind) {
    case TypeKind::Set:
      if (a->kind == TypeKind::Set) return unify(p->args[0], a->args[0], b);
      if (a->kind == TypeKind::Relation || a->kind == TypeKind::Function)
        return unify(p->args[0], pairOf(a->args[0], a->args[1]), b);
      // A sequence is a set of (index, element) pairs.
      if (a->kind == TypeKind::Seq) return unify(p->args[0], pairOf(tt_.nat(), a->args[0]), b);
      return false;
    case TypeKind::Seq:
      return a->kind == TypeKind::Seq && unify(p->args[0], a->args[0], b);
    case TypeKind::Product:
      if (a->kind != TypeKind::Product || a->args.size() != p->args.size()) return false;
      for (size_t i = 0; i < p->args.size(); ++i)
        if (!unify(p->args[i], a->args[i], b)) return false;
      return true;
    case TypeKind::Relation:
    case TypeKind::Function:
      if (a->kind == TypeKind::Relation || a->kind == TypeKind::Function) {
        // RoboTool does not tell relations from functions when it matches arguments
        // (sequence_toolkit passes a relation to squash).
        return unify(p->args[0], a->args[0], b) && unify(p->args[1], a->args[1], b);
      }
      if (a->kind == TypeKind::Set && a->args[0]->kind == TypeKind::Product && a->args[0]->args.size() == 2)
        return unify(p->args[0], a->args[0]->args[0], b) && unify(p->args[1], a->args[0]->args[1], b);
      if (a->kind == TypeKind::Set && isError(a->args[0])) return true;
      if (a->kind == TypeKind::Seq) return unify(p->args[0], tt_.nat(), b) && unify(p->args[1], a->args[0], b);
      return false;
    case TypeKind::Vector:
    case TypeKind::Matrix:
      return a->kind == p->kind && unify(p->args[0], a->args[0], b);
    default:
      return compatible(p, a);
  }
}

const Type* TypeChecker::substitute(const Type* t, const std::map<std::string, const Type*>& b, bool keepUnbound) {
  if (!t) return t;
  if (t->kind == TypeKind::TypeVar) {
    auto it = b.find(t->name);
    return it != b.end() ? it->second : keepUnbound ? t : error();
  }
  if (t->args.empty()) return t;
  std::vector<const Type*> args;
  for (const Type* a : t->args) args.push_back(substitute(a, b, keepUnbound));
  return tt_.make(t->kind, std::move(args), t->dims, t->decl, t->name);
}

const Type* TypeChecker::expr(const Expr* e, const Type* hint) {
  if (!e) return error();
  const Type* t = exprUncached(*e, hint);
  if (!t) t = error();
  // An empty literal (`{}`, `<>`) takes the element type the context expects.
  if (hint && containsError(t) && !isError(t) && !containsTypeVar(hint) && compatible(hint, t) &&
      hint->kind == t->kind)
    t = hint;
  model_.exprType[e] = t;
  return t;
}

const Type* TypeChecker::enumTypeOf(const EnumLiteralDecl& l) {
  const Item* p = model_.parentOf(l);
  if (const auto* en = as<EnumDecl>(p)) return tt_.named(TypeKind::Enum, en);
  return error();
}

const Type* TypeChecker::functionValueType(const FunctionDecl& f) {
  std::vector<const Type*> ps;
  for (const auto& p : f.params) ps.push_back(model_.typeOf(*p) ? model_.typeOf(*p) : error());
  const Type* res = model_.typeOf(f) ? model_.typeOf(f) : error();
  const Type* arg = ps.empty() ? tt_.unit() : ps.size() == 1 ? ps[0] : tt_.product(ps);
  return tt_.function(arg, res);
}

const Type* TypeChecker::nameType(const Expr& e) {
  if (const Name* b = model_.binderOf(e.name)) {
    auto it = model_.binderType.find(b);
    return it == model_.binderType.end() ? error() : it->second;
  }
  const Decl* d = model_.target(e.name);
  if (!d) return error();
  switch (d->kind) {
    case ItemKind::Var:
    case ItemKind::Param: {
      const Type* t = model_.typeOf(*d);
      return t ? t : error();
    }
    case ItemKind::Function: return functionValueType(static_cast<const FunctionDecl&>(*d));
    case ItemKind::EnumLiteral: {
      const auto& l = static_cast<const EnumLiteralDecl&>(*d);
      if (!l.params.empty())
        return fail("Constructor", e.range,
                    "Constant " + l.name.text + " expects " + std::to_string(l.params.size()) +
                        " arguments, but call provides none");
      return enumTypeOf(l);
    }
    default: return error();
  }
}

const Type* TypeChecker::exprUncached(const Expr& e, const Type* hint) {
  auto sub = [&](size_t i, const Type* h = nullptr) {
    return i < e.ops.size() ? expr(e.ops[i].get(), h) : error();
  };
  switch (e.kind) {
    case ExprKind::IntLit: return tt_.nat();
    case ExprKind::RealLit: return tt_.real();
    case ExprKind::StringLit: return tt_.string();
    case ExprKind::BoolLit: return tt_.boolean();
    case ExprKind::NameRef:
    case ExprKind::EnumLit: return nameType(e);
    case ExprKind::Unary: return unary(e);
    case ExprKind::Binary: return binary(e);
    case ExprKind::Quantifier: {
      if (e.ops.size() > 0 && e.ops[0]) sub(0, tt_.boolean());
      const Type* body = sub(1, tt_.boolean());
      if (!compatible(tt_.boolean(), body))
        return fail("Operand", e.ops[1]->range, "the body of a quantifier must be boolean, but it has type " +
                                                   typeToString(body));
      return tt_.boolean();
    }
    case ExprKind::Lambda:
    case ExprKind::Definite: {
      if (e.ops.size() > 0 && e.ops[0]) sub(0, tt_.boolean());
      const Type* body = sub(1);
      if (e.kind == ExprKind::Definite) return body;
      std::vector<const Type*> ps;
      for (const auto& b : e.binders) {
        auto it = model_.binderType.find(&b.name);
        ps.push_back(it == model_.binderType.end() ? error() : it->second);
      }
      const Type* arg = ps.empty() ? tt_.unit() : ps.size() == 1 ? ps[0] : tt_.product(ps);
      return tt_.function(arg, body);
    }
    case ExprKind::Let:
      for (const auto& l : e.lets) model_.binderType[&l.name] = expr(l.value.get());
      return sub(0, hint);
    case ExprKind::IfExpr: {
      const Type* c = sub(0, tt_.boolean());
      if (!compatible(tt_.boolean(), c))
        diags_.error("Operand", e.ops[0]->range,
                     "the condition of an if expression must be boolean, but it has type " + typeToString(c));
      const Type* a = sub(1, hint);
      const Type* b = sub(2, hint);
      const Type* l = lub(a, b);
      if (!l)
        return fail("Operand", e.range, "the branches of an if expression have incompatible types " +
                                            typeToString(a) + " and " + typeToString(b));
      return l;
    }
    case ExprKind::Cast: {
      const Type* target = e.type ? model_.typeOf(*e.type) : nullptr;
      const Type* t = sub(0, target);
      if (!target) return error();
      // A cast may narrow (a relation to a function, an int to a nat) or widen.
      if (!compatible(target, t) && !compatible(t, target))
        return fail("Cast", e.range,
                    "Cannot cast an expression of type " + typeToString(t) + " to " + typeToString(target));
      return target;
    }
    case ExprKind::TypeTest: sub(0); return tt_.boolean();
    case ExprKind::Field: return field(e);
    case ExprKind::Index: return index(e);
    case ExprKind::Call: return call(e);
    case ExprKind::RecordLit: return recordLit(e);
    case ExprKind::Tuple: {
      std::vector<const Type*> ts;
      const Type* h = hint && hint->kind == TypeKind::Product ? hint : nullptr;
      for (size_t i = 0; i < e.ops.size(); ++i)
        ts.push_back(sub(i, h && i < h->args.size() ? h->args[i] : nullptr));
      if (ts.size() < 2) return ts.empty() ? error() : ts[0];
      return tt_.product(ts);
    }
    case ExprKind::Interval:
    case ExprKind::SetRange: {
      const Type* a = sub(0);
      const Type* b = sub(1);
      for (const Type* t : {a, b})
        if (!unknown(t) && !isNumeric(t))
          return fail("Operand", e.range, std::string(e.kind == ExprKind::Interval ? "an interval" : "a range") +
                                              " needs numbers, but found " + typeToString(t));
      const Type* l = lub(a, b);
      return tt_.setOf(l ? l : error());
    }
    case ExprKind::Paren: return sub(0, hint);
    case ExprKind::SeqLit:
    case ExprKind::SetLit:
    case ExprKind::VectorLit:
    case ExprKind::MatrixLit: {
      const Type* h = hint && !hint->args.empty() ? hint->args[0] : nullptr;
      const Type* elem = nullptr;
      for (size_t i = 0; i < e.ops.size(); ++i) {
        const Type* t = sub(i, h);
        const Type* l = lub(elem, t);
        if (!l) {
          diags_.error("Operand", e.ops[i]->range,
                       "the elements of a literal must have one type, but this one has type " + typeToString(t) +
                           " and the ones before have type " + typeToString(elem));
          l = elem;
        }
        elem = l;
      }
      if (!elem) elem = error();
      if (e.kind == ExprKind::SeqLit) return tt_.seqOf(elem);
      if (e.kind == ExprKind::SetLit) return tt_.setOf(elem);
      if (e.kind == ExprKind::VectorLit) return tt_.vector(elem, static_cast<int64_t>(e.ops.size()));
      return tt_.matrix(elem, e.rows, e.cols);
    }
    case ExprKind::Comprehension: {
      if (e.ops.size() > 0 && e.ops[0]) sub(0, tt_.boolean());
      if (e.ops.size() > 1 && e.ops[1]) return tt_.setOf(sub(1));
      std::vector<const Type*> ps;
      for (const auto& b : e.binders) {
        auto it = model_.binderType.find(&b.name);
        ps.push_back(it == model_.binderType.end() ? error() : it->second);
      }
      return tt_.setOf(ps.empty() ? error() : ps.size() == 1 ? ps[0] : tt_.product(ps));
    }
    case ExprKind::Inverse:
    case ExprKind::Transpose: {
      const Type* m = sub(0);
      if (isError(m)) return m;
      if (m->kind == TypeKind::Matrix) {
        if (e.kind == ExprKind::Inverse) {
          if (m->dims[0] >= 0 && m->dims[1] >= 0 && m->dims[0] != m->dims[1])
            return fail("Operand", e.range, "inverse needs a square matrix, but found " + typeToString(m));
          // an inverse has fractions even when its operand has none: a matrix of reals
          return tt_.matrix(tt_.real(), m->dims[0], m->dims[1]);
        }
        return tt_.matrix(m->args[0], m->dims[1], m->dims[0]);
      }
      if (m->kind == TypeKind::Vector && e.kind == ExprKind::Transpose) return tt_.matrix(m->args[0], 1, m->dims[0]);
      return fail("Operand", e.range, std::string(e.kind == ExprKind::Inverse ? "inverse" : "transpose") +
                                          " needs a matrix, but found " + typeToString(m));
    }
    case ExprKind::Since:
    case ExprKind::SinceEntry: return tt_.nat();
    case ExprKind::Result: return result_ ? result_ : error();
    case ExprKind::From:
    case ExprKind::To: return error();
  }
  return error();
}

const Type* TypeChecker::unary(const Expr& e) {
  const Type* t = e.ops.empty() ? error() : expr(e.ops[0].get());
  if (unknown(t)) return t;
  if (e.uop == UnaryOp::Not) {
    if (t->kind == TypeKind::Boolean) return t;
    return fail("Operand", e.range, "'not' needs a boolean, but found " + typeToString(t));
  }
  if (t->kind == TypeKind::Nat) return tt_.integer();
  if (isNumeric(t) || t->kind == TypeKind::Vector || t->kind == TypeKind::Matrix) return t;
  return fail("Operand", e.range, "unary '-' needs a number, but found " + typeToString(t));
}

namespace {
const char* opText(BinaryOp op) {
  switch (op) {
    case BinaryOp::Iff: return "iff";
    case BinaryOp::Implies: return "=>";
    case BinaryOp::Or: return "\\/";
    case BinaryOp::And: return "/\\";
    case BinaryOp::Eq: return "==";
    case BinaryOp::Neq: return "!=";
    case BinaryOp::Lt: return "<";
    case BinaryOp::Le: return "<=";
    case BinaryOp::Gt: return ">";
    case BinaryOp::Ge: return ">=";
    case BinaryOp::In: return "in";
    case BinaryOp::Plus: return "+";
    case BinaryOp::Minus: return "-";
    case BinaryOp::Mul: return "*";
    case BinaryOp::Div: return "/";
    case BinaryOp::Mod: return "%";
    case BinaryOp::Cat: return "cat";
    case BinaryOp::Caret: return "^";
  }
  return "?";
}
}  // namespace

const Type* TypeChecker::binary(const Expr& e) {
  if (e.ops.size() < 2) return error();
  const Type* a = expr(e.ops[0].get());
  const Type* b = expr(e.ops[1].get(), e.bop == BinaryOp::Eq || e.bop == BinaryOp::Neq ? a : nullptr);
  const std::string op = opText(e.bop);
  auto mismatch = [&](const std::string& need) {
    return fail("Operand", e.range,
                "'" + op + "' needs " + need + ", but found " + typeToString(a) + " and " + typeToString(b));
  };
  bool anyError = unknown(a) || unknown(b);
  switch (e.bop) {
    case BinaryOp::Iff:
    case BinaryOp::Implies:
    case BinaryOp::Or:
    case BinaryOp::And:
      if (compatible(tt_.boolean(), a) && compatible(tt_.boolean(), b)) return tt_.boolean();
      mismatch("two booleans");
      return tt_.boolean();
    case BinaryOp::Eq:
    case BinaryOp::Neq:
      if (!comparable(a, b)) mismatch("operands of compatible types");
      return tt_.boolean();
    case BinaryOp::Lt:
    case BinaryOp::Le:
    case BinaryOp::Gt:
    case BinaryOp::Ge:
      if (!((unknown(a) || isNumeric(a)) && (unknown(b) || isNumeric(b)))) mismatch("two numbers");
      return tt_.boolean();
    case BinaryOp::In: {
      if (unknown(b)) return tt_.boolean();
      const Type* elem = nullptr;
      if (b->kind == TypeKind::Set || b->kind == TypeKind::Seq)
        elem = b->args[0];
      else if (b->kind == TypeKind::Relation || b->kind == TypeKind::Function)
        elem = tt_.product({b->args[0], b->args[1]});
      if (!elem) return mismatch("a set on its right");
      if (!containsTypeVar(elem) && !containsTypeVar(a) && !compatible(elem, a) && !compatible(a, elem))
        fail("Operand", e.ops[0]->range,
             "'in' tests membership in a set of " + typeToString(elem) + ", but the element has type " +
                 typeToString(a));
      return tt_.boolean();
    }
    case BinaryOp::Plus:
    case BinaryOp::Minus:
    case BinaryOp::Mul:
    case BinaryOp::Mod:
    case BinaryOp::Div: {
      if (anyError) {
        if (e.bop == BinaryOp::Div) return tt_.real();
        const Type* known = unknown(a) ? b : a;
        if (unknown(known) || !isNumeric(known)) return error();
        if (e.bop == BinaryOp::Minus && known->kind == TypeKind::Nat) return tt_.integer();
        return error();
      }
      if (isNumeric(a) && isNumeric(b)) {
        if (e.bop == BinaryOp::Div) return tt_.real();
        const Type* l = lub(a, b);
        if (e.bop == BinaryOp::Minus && l->kind == TypeKind::Nat) return tt_.integer();
        return l;
      }
      bool vecA = a->kind == TypeKind::Vector || a->kind == TypeKind::Matrix;
      bool vecB = b->kind == TypeKind::Vector || b->kind == TypeKind::Matrix;
      if ((vecA || vecB) && (e.bop == BinaryOp::Plus || e.bop == BinaryOp::Minus)) {
        if (a->kind == b->kind && a->dims == b->dims) {
          const Type* el = lub(a->args[0], b->args[0]);
          // as for two numbers: nat - nat is an int (the elements may be negative)
          if (el && e.bop == BinaryOp::Minus && el->kind == TypeKind::Nat) el = tt_.integer();
          if (el) return tt_.make(a->kind, {el}, a->dims);
        }
        return mismatch("vectors or matrices of the same size");
      }
      if ((vecA || vecB) && e.bop == BinaryOp::Mul) {
        const Type* ea = vecA ? a->args[0] : a;
        const Type* eb = vecB ? b->args[0] : b;
        const Type* el = lub(ea, eb);
        if (!el || !isNumeric(el)) return mismatch("numeric vectors or matrices");
        if (!vecA) return tt_.make(b->kind, {el}, b->dims);  // scalar × vector/matrix
        if (!vecB) return tt_.make(a->kind, {el}, a->dims);
        // The inner dimensions must agree (an unknown one, -1, was reported as VectorDim).
        auto agree = [](int64_t x, int64_t y) { return x < 0 || y < 0 || x == y; };
        if (a->kind == TypeKind::Vector && b->kind == TypeKind::Vector) {  // dot product
          if (!agree(a->dims[0], b->dims[0])) return mismatch("two vectors of the same size");
          return el;
        }
        if (a->kind == TypeKind::Matrix && b->kind == TypeKind::Matrix) {
          if (!agree(a->dims[1], b->dims[0])) return mismatch("a matrix with as many columns as the other has rows");
          return tt_.matrix(el, a->dims[0], b->dims[1]);
        }
        if (a->kind == TypeKind::Matrix) {
          if (!agree(a->dims[1], b->dims[0])) return mismatch("a matrix with as many columns as the vector has elements");
          return tt_.vector(el, a->dims[0]);
        }
        return mismatch("a matrix on the left of a vector");
      }
      return mismatch("two numbers");
    }
    case BinaryOp::Cat:
    case BinaryOp::Caret: {
      if (anyError) return unknown(a) ? b : a;
      if (a->kind == TypeKind::String && b->kind == TypeKind::String) return a;
      if (a->kind == TypeKind::Seq && b->kind == TypeKind::Seq) {
        const Type* l = lub(a, b);
        if (l) return l;
      }
      return mismatch("two sequences of compatible types");
    }
  }
  return error();
}

const Type* TypeChecker::fieldOf(const Type* base, const Name& f, SourceRange range) {
  if (unknown(base)) return error();
  if (base->kind != TypeKind::Record)
    return fail("Operand", range, "'." + f.text + "' selects a field, but the value has type " + typeToString(base) +
                                      ", which is not a record");
  const auto* rec = as<RecordDecl>(base->decl);
  std::vector<std::string> names;
  for (const auto& fd : rec->fields) {
    names.push_back(fd->name.text);
    if (fd->name.text == f.text) {
      model_.nameTarget[&f] = fd.get();
      const Type* t = model_.typeOf(*fd);
      return t ? t : error();
    }
  }
  Diagnostic& d = diags_.error("L8", f.range, "Couldn't resolve reference to Field '" + f.text + "'");
  std::string list;
  for (const auto& n : names) { if (!list.empty()) list += ", "; list += n; }
  d.notes.push_back({rec->name.range, "record " + rec->name.text + " has the fields " + list});
  return error();
}

const Type* TypeChecker::field(const Expr& e) {
  const Type* base = e.ops.empty() ? error() : expr(e.ops[0].get());
  return fieldOf(base, e.field, e.field.range);
}

const Type* TypeChecker::indexInto(const Type* base, const std::vector<const Expr*>& idx, SourceRange range) {
  std::vector<const Type*> its;
  for (const Expr* i : idx) its.push_back(expr(i));
  if (unknown(base)) return error();
  auto intIndex = [&](size_t i) {
    if (!isIntegral(its[i]))
      diags_.error("Operand", idx[i]->range, "an index must be an integer, but it has type " + typeToString(its[i]));
  };
  auto literalIndex = [&](size_t n) -> int64_t {
    const Expr* x = idx.size() == 1 ? stripParens(idx[0]) : nullptr;
    if (!x || x->kind != ExprKind::IntLit) {
      diags_.error("Tuple", idx.empty() ? range : idx[0]->range,
                   "a tuple is indexed by a single integer literal between 1 and " + std::to_string(n));
      return -1;
    }
    int64_t v = -1;
    try {
      v = std::stoll(x->text);
    } catch (...) {
    }
    if (v < 1 || (n > 0 && v > static_cast<int64_t>(n))) {
      diags_.error("Tuple", x->range,
                   "index " + x->text + " is out of range: the tuple has " + std::to_string(n) + " components");
      return -1;
    }
    return v;
  };
  switch (base->kind) {
    case TypeKind::Seq:
    case TypeKind::Vector:
      if (idx.size() != 1) return fail("Operand", range, "a " + typeToString(base) + " takes exactly one index");
      intIndex(0);
      return base->args[0];
    case TypeKind::Matrix:
      for (size_t i = 0; i < idx.size(); ++i) intIndex(i);
      if (idx.size() == 2) return base->args[0];
      if (idx.size() == 1) return tt_.vector(base->args[0], base->dims[1]);
      return fail("Operand", range, "a matrix takes one or two indices");
    case TypeKind::Product: {
      int64_t v = literalIndex(base->args.size());
      return v < 1 ? error() : base->args[static_cast<size_t>(v - 1)];
    }
    case TypeKind::Enum:
      literalIndex(0);
      return error();
    case TypeKind::Function:
    case TypeKind::Relation:
      if (idx.size() != 1) return fail("Operand", range, "a function is applied to exactly one argument");
      if (!compatible(base->args[0], its[0]))
        diags_.error("Operand", idx[0]->range,
                     "the function expects an argument of type " + typeToString(base->args[0]) + ", but found " +
                         typeToString(its[0]));
      return base->args[1];
    default:
      return fail("Operand", range, "a value of type " + typeToString(base) + " cannot be indexed");
  }
}

const Type* TypeChecker::index(const Expr& e) {
  const Type* base = e.ops.empty() ? error() : expr(e.ops[0].get());
  std::vector<const Expr*> idx;
  for (size_t i = 1; i < e.ops.size(); ++i) idx.push_back(e.ops[i].get());
  return indexInto(base, idx, e.range);
}

const Type* TypeChecker::call(const Expr& e) {
  if (e.ops.empty()) return error();
  const Expr* callee = e.ops[0].get();
  const Decl* d = nullptr;
  if (callee->kind == ExprKind::NameRef || callee->kind == ExprKind::EnumLit)
    if (!model_.binderOf(callee->name)) d = model_.target(callee->name);
  if (const auto* f = as<FunctionDecl>(d)) {
    model_.exprType[callee] = functionValueType(*f);
    return callFunction(e, *f);
  }
  if (const auto* l = as<EnumLiteralDecl>(d)) {
    model_.exprType[callee] = enumTypeOf(*l);
    return callConstructor(e, *l);
  }
  const Type* ft = expr(callee);
  std::vector<const Type*> args;
  for (size_t i = 1; i < e.ops.size(); ++i) args.push_back(expr(e.ops[i].get()));
  if (unknown(ft)) return error();
  if (ft->kind == TypeKind::Function || ft->kind == TypeKind::Relation) {
    const Type* arg = args.size() == 1 ? args[0] : args.empty() ? tt_.unit() : tt_.product(args);
    if (!compatible(ft->args[0], arg))
      diags_.error("FunctionCall", e.range,
                   "the function expects an argument of type " + typeToString(ft->args[0]) + ", but found " +
                       typeToString(arg));
    return ft->args[1];
  }
  return fail("FunctionCall", callee->range, "a value of type " + typeToString(ft) + " cannot be called");
}

const Type* TypeChecker::callFunction(const Expr& e, const FunctionDecl& f) {
  size_t n = e.ops.size() - 1;
  const Type* res = model_.typeOf(f) ? model_.typeOf(f) : error();
  if (n != f.params.size()) {
    for (size_t i = 1; i < e.ops.size(); ++i) expr(e.ops[i].get());
    diags_.error("FunctionCall", e.range,
                 "function " + f.name.text + " expects " + std::to_string(f.params.size()) + " arguments, but the call gives " +
                     std::to_string(n))
        .notes.push_back({f.name.range, "function " + f.name.text + " is declared here"});
    return containsTypeVar(res) ? error() : res;
  }
  std::map<std::string, const Type*> bindings;
  for (size_t i = 0; i < n; ++i) {
    const Type* p = model_.typeOf(*f.params[i]);
    const Type* hint = p && !containsTypeVar(p) ? p : nullptr;
    const Type* a = expr(e.ops[i + 1].get(), hint);
    if (!p) continue;
    if (!unify(p, a, bindings))
      diags_.error("FunctionCall", e.ops[i + 1]->range,
                   "Parameter " + std::to_string(i + 1) + " of the function " + f.name.text + " expects type " +
                       typeToString(substitute(p, bindings, true)) + ", but argument has type " + typeToString(a));
  }
  return substitute(res, bindings);
}

const Type* TypeChecker::callConstructor(const Expr& e, const EnumLiteralDecl& l) {
  size_t n = e.ops.size() - 1;
  const Type* t = enumTypeOf(l);
  if (l.params.empty()) {
    for (size_t i = 1; i < e.ops.size(); ++i) expr(e.ops[i].get());
    if (n == 0) {
      diags_.warning("Constructor", e.range,
                     "Constant " + l.name.text + " has no parameters: write '" + l.name.text + "' without '()'");
      return t;
    }
    return fail("Constructor", e.range,
                "Constant " + l.name.text + " expects no arguments, but call provides " + std::to_string(n));
  }
  if (n != l.params.size()) {
    for (size_t i = 1; i < e.ops.size(); ++i) expr(e.ops[i].get());
    return fail("Constructor", e.range,
                "Constant " + l.name.text + " expects " + std::to_string(l.params.size()) + " arguments, but call provides " +
                    std::to_string(n));
  }
  for (size_t i = 0; i < n; ++i) {
    const Type* p = model_.typeOf(*l.params[i]);
    const Type* a = expr(e.ops[i + 1].get(), p);
    if (p && !compatible(p, a))
      diags_.error("Constructor", e.ops[i + 1]->range,
                   "Parameter " + std::to_string(i + 1) + " of " + l.name.text + " expects type " + typeToString(p) +
                       ", but argument has type " + typeToString(a));
  }
  return t;
}

const Type* TypeChecker::recordLit(const Expr& e) {
  const auto* rec = as<RecordDecl>(model_.target(e.name));
  for (size_t i = 0; i < e.ops.size(); ++i) {
    const Decl* fd = i < e.fields.size() ? model_.target(e.fields[i]) : nullptr;
    const Type* ft = fd ? model_.typeOf(*fd) : nullptr;
    const Type* a = expr(e.ops[i].get(), ft);
    if (ft && !compatible(ft, a))
      diags_.error("Record", e.ops[i]->range,
                   "Field " + fd->name.text + " of " + (rec ? rec->name.text : std::string("the record")) +
                       " expects type " + typeToString(ft) + ", but expression has type " + typeToString(a));
  }
  if (!rec) return error();
  return tt_.named(TypeKind::Record, rec);
}

}  // namespace rc::sema::detail
