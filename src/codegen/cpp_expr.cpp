#include "codegen/cpp_expr.h"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "codegen/cpp_function_toolkit.h"
#include "codegen/cpp_linear.h"
#include "codegen/cpp_names.h"
#include "codegen/cpp_types.h"

namespace rc::codegen {

using namespace ast;
using sema::TypeKind;

std::string unsupported(DefScope& scope, SourceRange range, const std::string& what) {
  scope.diags.error("GEN1", range, "code generation does not support " + what + " yet");
  scope.ok = false;
  return "0";
}

namespace {

std::string castTo(const std::string& cppTarget, const std::string& expr) {
  return "static_cast<" + cppTarget + ">(" + expr + ")";
}

// In exact mode every number is already a std::int64_t: no conversions.
std::string numericAs(DefScope& s, const std::string& cppTarget, const std::string& expr) {
  return s.exact ? expr : castTo(cppTarget, expr);
}

std::string constantValue(DefScope& s, const Decl* decl, SourceRange range) {
  auto alias = s.structure.constantAliases.find(decl);
  const Decl* source = alias == s.structure.constantAliases.end() ? decl : alias->second;
  semantics::Value v = s.values.constant(source, s.instanceReference);
  if (s.constantsRead) {
    auto qualified = s.model.qualifiedName.find(source);
    if (qualified != s.model.qualifiedName.end())
      (*s.constantsRead)[qualified->second] = semantics::toEventString(v, s.model);
  }
  std::string text = valueLiteral(s.model, v, s.model.typeOf(*decl), s.exact);
  if (text.empty()) return unsupported(s, range, "the value of constant '" + decl->name.text + "'");
  return text;
}

std::string enumLiteral(DefScope& s, const Decl* lit, SourceRange range) {
  const auto* e = as<EnumDecl>(s.model.parentOf(*lit));
  if (!e) return unsupported(s, range, "this enumeration literal");
  if (isConstructorEnum(e)) return enumTypeName(s.model, e) + "::make_" + identifier(lit->name.text) + "()";
  return enumTypeName(s.model, e) + "::" + identifier(lit->name.text);
}

// `Cmd::go(1)`: the literal with its arguments, each converted to its parameter's type (as the
// semantics coerces them).
std::string constructLiteral(DefScope& s, const EnumLiteralDecl& lit, const Expr& e) {
  const auto* en = as<EnumDecl>(s.model.parentOf(lit));
  if (!en) return unsupported(s, e.range, "this enumeration literal");
  std::int64_t index = 0;
  while (static_cast<std::size_t>(index) < en->literals.size() && en->literals[static_cast<std::size_t>(index)].get() != &lit) ++index;
  const auto params = semantics::literalParameterTypes(s.model, en, index);
  if (params.size() + 1 != e.ops.size()) return unsupported(s, e.range, "this literal's arguments");
  std::string out = enumTypeName(s.model, en) + "::make_" + identifier(lit.name.text) + "(";
  for (std::size_t k = 0; k < params.size(); ++k) out += (k ? ", " : "") + emitExprAs(s, *e.ops[k + 1], params[k]);
  return out + ")";
}

std::string cppOf(DefScope& s, const sema::Type* t) { return cppType(s.model, t, s.exact); }

bool isStructured(const sema::Type* t) {
  return t && (t->kind == TypeKind::Product || t->kind == TypeKind::Record || t->kind == TypeKind::Seq ||
               t->kind == TypeKind::Set || t->kind == TypeKind::Function || t->kind == TypeKind::Relation || isLinear(t));
}

const Expr* stripParens(const Expr* e) {
  while (e && e->kind == ExprKind::Paren && !e->ops.empty()) e = e->ops[0].get();
  return e;
}

std::string captured(DefScope& s, std::size_t level, std::size_t owner, const void* key, const std::string& text);

// A binder's C++ name; inside a lambda, one bound outside it is copied in (captured).
std::string binderRef(DefScope& s, const Name* b) {
  for (std::size_t i = s.binders.size(); i-- > 0;) {
    if (s.binders[i].first != b) continue;
    std::size_t owner = 0;  // the frame that binds it
    while (owner < s.lambdaFrames.size() && s.lambdaFrames[owner].binderMark <= i) ++owner;
    return captured(s, s.lambdaFrames.size(), owner, b, s.binders[i].second);
  }
  return {};
}

std::string freshBinder(DefScope& s, const Name& name) {
  return "b" + std::to_string(s.freshNames++) + "_" + identifier(name.text);
}

// A user function as a value (`override(addOne, {(| 0, 2 |)})`): a robochart::Fn calling it.
std::string functionValue(DefScope& s, const FunctionDecl& fn, const sema::Type* type, SourceRange range) {
  std::vector<std::string> vars;
  typeVariables(s.model.typeOf(fn), vars);
  for (const auto& p : fn.params) typeVariables(s.model.typeOf(*p), vars);
  if (!vars.empty())
    return unsupported(s, range, "the generic function '" + fn.name.text +
                                     "' as a value (a C++ template has no single value); pass a lambda that calls it instead");
  if (!type || type->kind != TypeKind::Function || type->args.size() != 2 || cppOf(s, type).empty())
    return unsupported(s, range, "the function '" + fn.name.text + "' as a value of this type");
  s.functions.insert(&fn);
  const std::string a = cppOf(s, type->args[0]), r = cppOf(s, type->args[1]);
  std::string args;
  for (std::size_t k = 0; k < fn.params.size(); ++k)
    args += (k ? ", " : "") + (fn.params.size() == 1 ? std::string("arg") : "std::get<" + std::to_string(k) + ">(arg)");
  return cppOf(s, type) + "(+[](const " + a + "& arg, " + r + "& out) -> bool {\n        out = fn::" + identifier(fn.name.text) +
         "(" + args + ");\n        return true;\n      })";
}

// What the body of the innermost lambda frame reads from outside it: `text` is its C++ form in
// frame `owner` (0: outside every lambda); each frame in between copies it into a static slot
// when its value is formed, and its plain function reads the slot.
std::string captured(DefScope& s, std::size_t level, std::size_t owner, const void* key, const std::string& text) {
  if (level <= owner) return text;
  auto slot = [&](std::size_t k) { return "c" + std::to_string(s.lambdaFrames[level - 1].id) + "_" + std::to_string(k); };
  for (std::size_t k = 0; k < s.lambdaFrames[level - 1].captures.size(); ++k)
    if (s.lambdaFrames[level - 1].captures[k].first == key) return slot(k);
  std::string outer = captured(s, level - 1, owner, key, text);
  s.lambdaFrames[level - 1].captures.emplace_back(key, outer);
  return slot(s.lambdaFrames[level - 1].captures.size() - 1);
}

void openFrame(DefScope& s, const sema::Type* result) {
  DefScope::LambdaFrame f;
  f.binderMark = s.binders.size();
  f.id = s.freshNames++;
  f.result = result;
  s.lambdaFrames.push_back(std::move(f));
  ++s.lambdaDepth;
}

// The value `value` (a robochart::Fn or SetWhere of a plain function) of the frame just written,
// with its captures copied first. A lambda that copies something is one value per place in the
// model (its slots are static), so it may only be used within the expression that forms it: not
// where a function value is stored, sent or returned (decided by types).
std::string closeFrame(DefScope& s, const Expr& e, const std::string& value, bool isLambda) {
  DefScope::LambdaFrame f = std::move(s.lambdaFrames.back());
  s.lambdaFrames.pop_back();
  --s.lambdaDepth;
  if (f.captures.empty()) return value;
  if (isLambda) {
    bool escapes = containsFunction(s.model, s.topType);
    for (const auto& outer : s.lambdaFrames) escapes = escapes || containsFunction(s.model, outer.result);
    if (escapes)
      return unsupported(s, e.range,
                         "a lambda that reads variables or names bound outside it ('" +
                             std::string(f.captures[0].second) +
                             "' here) where its value can outlive the expression (the expression's value, or an enclosing "
                             "lambda's result, holds a function); bind what it reads with a parameter instead");
  }
  std::string out = "[&]() {\n";
  for (std::size_t k = 0; k < f.captures.size(); ++k) {
    const std::string slot = "c" + std::to_string(f.id) + "_" + std::to_string(k);
    out += "        static std::decay_t<decltype(" + f.captures[k].second + ")> " + slot + ";\n        " + slot + " = " +
           f.captures[k].second + ";\n";
  }
  return out + "        return " + value + ";\n      }()";
}

// The binders of a lambda or comprehension as constants of its plain function's argument `arg`
// (a tuple when there are several), pushed on s.binders (the caller pops them).
std::string bindArguments(DefScope& s, const Expr& e) {
  std::string out;
  for (std::size_t k = 0; k < e.binders.size(); ++k) {
    const std::string name = freshBinder(s, e.binders[k].name);
    out += "        const auto& " + name + " = " +
           (e.binders.size() == 1 ? std::string("arg") : "std::get<" + std::to_string(k) + ">(arg)") + ";\n        (void)" + name + ";\n";
    s.binders.emplace_back(&e.binders[k].name, name);
  }
  return out;
}

// `lambda x : A, y : B | P @ e` as a robochart::Fn whose base is a plain function of the
// arguments (a tuple when there are several). Its value is the semantics' graph formed when the
// lambda is evaluated: what it reads from outside is copied then (captured).
std::string lambdaValue(DefScope& s, const Expr& e, const sema::Type* hint) {
  const sema::Type* type = s.model.typeOf(e);
  // Where a function of another numeric type is wanted (a generic function's parameter), the
  // lambda is written at that type (its arguments and result converted).
  if (hint && hint->kind == TypeKind::Function && hint->args.size() == 2 && !cppOf(s, hint).empty() && type &&
      type->kind == TypeKind::Function && cppOf(s, hint) != cppOf(s, type))
    type = hint;
  if (!type || type->kind != TypeKind::Function || type->args.size() != 2 || cppOf(s, type).empty())
    return unsupported(s, e.range, "a lambda of type " + sema::typeToString(type));
  const std::string a = cppOf(s, type->args[0]), r = cppOf(s, type->args[1]);
  std::string body = cppOf(s, type) + "(+[](const " + a + "& arg, " + r + "& out) -> bool {\n";
  openFrame(s, type->args[1]);
  const std::size_t mark = s.binders.size();
  body += bindArguments(s, e);
  if (!e.ops.empty() && e.ops[0]) body += "        if (!(" + emitExpr(s, *e.ops[0]) + ")) return false;\n";
  body += "        out = " + emitExprAs(s, *e.ops[1], type->args[1]) + ";\n        return true;\n      })";
  s.binders.resize(mark);
  return closeFrame(s, e, body, true);
}

bool isPredicateSet(DefScope& s, const Expr* e) {
  e = stripParens(e);
  if (!e) return false;
  if (e->kind == ExprKind::Comprehension) return true;
  if (e->kind == ExprKind::NameRef)
    if (const Name* b = s.model.binderOf(e->name)) return s.predicateBinders.count(b) > 0;
  return false;
}

// The bindings of a quantifier or comprehension over the carriers of its binders' types, as
// nested loops over static arrays. The carriers are those of the run's domain (exact: the finite
// types; native: the concrete values, where only types such as boolean and enumerations are
// finite). The binders are pushed on s.binders (the caller pops them); false after a diagnostic.
struct BindingLoops {
  std::string arrays, open, close;
  bool none = false;  // some carrier is empty: there is no binding
};
// `what` and `instead` say what is refused and what is supported instead.
bool bindingLoops(DefScope& s, const Expr& e, const std::string& what, const std::string& instead, BindingLoops& out) {
  for (const Binder& b : e.binders) {
    auto bt = s.model.binderType.find(&b.name);
    const sema::Type* t = bt != s.model.binderType.end() ? bt->second : (b.type ? s.model.typeOf(*b.type) : nullptr);
    std::string why;
    const auto* carrier = s.values.domain().carrier(t, &why, 4096);
    const std::string cpp = cppOf(s, t);
    if (!carrier || cpp.empty()) {
      unsupported(s, b.range, what + " over " + sema::typeToString(t) + (why.empty() ? "" : " (" + why + ")") + instead);
      return false;
    }
    const std::string name = freshBinder(s, b.name), array = "all_" + name;
    s.binders.emplace_back(&b.name, name);
    if (carrier->empty()) {
      out.none = true;
      continue;
    }
    out.arrays += "        static const " + cpp + " " + array + "[] = {";
    for (std::size_t k = 0; k < carrier->size(); ++k) {
      const std::string v = valueLiteral(s.model, (*carrier)[k], t, s.exact);
      if (v.empty()) {
        unsupported(s, b.range, what + " over " + sema::typeToString(t) + instead);
        return false;
      }
      out.arrays += (k ? ", " : "") + v;
    }
    out.arrays += "};\n";
    out.open += "        for (const " + cpp + "& " + name + " : " + array + ") {\n";
    out.close += "        }\n";
  }
  return true;
}

// `{x : T, y : U | P}` tested for membership only: a robochart::SetWhere, the predicate (any
// type). As a set value, or with a term (`{x : T | P @ e}`): the set itself, formed over the
// carriers of the binders' types (bindingLoops).
std::string comprehension(DefScope& s, const Expr& e, bool allowed) {
  const sema::Type* type = s.model.typeOf(e);
  const sema::Type* elem = type && type->kind == TypeKind::Set && !type->args.empty() ? type->args[0] : nullptr;
  const std::string t = cppOf(s, elem);
  if (t.empty()) return unsupported(s, e.range, "a set comprehension of type " + sema::typeToString(type));
  const bool term = e.ops.size() > 1 && e.ops[1];
  const std::size_t mark = s.binders.size();
  if (term || !allowed) {
    BindingLoops loops;
    if (!bindingLoops(s, e, term ? "a set comprehension with a term" : "a set comprehension used as a set value",
                      "; over such a type only {x : T | P} tested for membership (`in`, `member`, `notin`, filter's "
                      "second argument, or a let name used so) is supported",
                      loops)) {
      s.binders.resize(mark);
      return "0";
    }
    std::string value;
    if (term) {
      value = emitExprAs(s, *e.ops[1], elem);
    } else if (e.binders.size() == 1) {
      value = s.binders[mark].second;
    } else {  // the tuple of the binders
      value = t + "(";
      for (std::size_t k = 0; k < e.binders.size(); ++k) value += (k ? ", " : "") + s.binders[mark + k].second;
      value += ")";
    }
    const std::string p = e.ops.empty() || !e.ops[0] ? std::string("true") : emitExpr(s, *e.ops[0]);
    s.binders.resize(mark);
    const std::string set = cppOf(s, type);
    if (loops.none) return set + "{}";
    return "[&]() {\n" + loops.arrays + "        " + set + " out;\n" + loops.open + "          if (" + p +
           ") out.insert(" + value + ");\n" + loops.close + "        return out;\n      }()";
  }
  std::string body = "robochart::SetWhere<" + t + ">(+[](const " + t + "& arg) -> bool {\n";
  openFrame(s, nullptr);
  body += bindArguments(s, e);
  body += "        return " + (e.ops.empty() || !e.ops[0] ? std::string("true") : emitExpr(s, *e.ops[0])) + ";\n      })";
  s.binders.resize(mark);
  return closeFrame(s, e, body, false);
}

// `forall x : T, y : U | P @ Q` (also `exists`, `exists1`), as the semantics evaluates it: the
// bindings in carrier order, stopping as soon as the answer is known.
std::string quantifier(DefScope& s, const Expr& e) {
  if (e.ops.size() < 2 || !e.ops[1]) return unsupported(s, e.range, "this quantifier");
  const bool forall = e.quant == QuantKind::Forall, exists = e.quant == QuantKind::Exists;
  const std::size_t mark = s.binders.size();
  BindingLoops loops;
  if (!bindingLoops(s, e, "a quantifier", "", loops)) {
    s.binders.resize(mark);
    return "0";
  }
  std::string body = "          if (!(" + (e.ops[0] ? emitExpr(s, *e.ops[0]) : std::string("true")) + ")) continue;\n";
  const std::string q = emitExpr(s, *e.ops[1]);
  s.binders.resize(mark);
  if (loops.none) return forall ? "true" : "false";  // no binding at all
  if (forall) body += "          if (!(" + q + ")) return false;\n";
  else if (exists) body += "          if (" + q + ") return true;\n";
  else body += "          if ((" + q + ") && ++count > 1) return false;\n";
  return "[&]() {\n" + loops.arrays + "        std::size_t count = 0;\n        (void)count;\n" + loops.open + body +
         loops.close + "        return " + (forall ? "true" : exists ? "false" : "count == 1") + ";\n      }()";
}

// `let x == v @ body`: an immediately invoked C++ lambda with one constant per binding.
std::string letValue(DefScope& s, const Expr& e) {
  const std::size_t mark = s.binders.size();
  std::string out = "[&]() {\n";
  for (const LetBinding& lb : e.lets) {
    auto bt = s.model.binderType.find(&lb.name);
    const sema::Type* t = bt != s.model.binderType.end() ? bt->second : s.model.typeOf(*lb.value);
    std::string cpp = cppOf(s, t);
    const std::string name = freshBinder(s, lb.name);
    const bool predicate = isPredicateSet(s, lb.value.get());
    if (predicate) {
      s.allowPredicateSet = true;
      out += "        const auto " + name + " = " + emitExpr(s, *lb.value) + ";\n        (void)" + name + ";\n";
      s.predicateBinders.insert(&lb.name);
    } else {
      out += "        const " + (cpp.empty() ? std::string("auto") : cpp) + " " + name + " = " + emitExprAs(s, *lb.value, t) +
             ";\n        (void)" + name + ";\n";
    }
    s.binders.emplace_back(&lb.name, name);
  }
  out += "        return " + emitExprAs(s, *e.ops[0], s.model.typeOf(e)) + ";\n      }()";
  s.binders.resize(mark);
  return out;
}

// `<a, b>`, `{a, b}`: the container type from the literal's type, else from where it goes.
std::string collectionLiteral(DefScope& s, const Expr& e, const sema::Type* hint) {
  const sema::Type* type = relationAsSet(s.model.typeOf(e));
  std::string cpp = cppOf(s, type);
  if (cpp.empty() && hint) {
    type = relationAsSet(hint);
    cpp = cppOf(s, type);
  }
  if (cpp.empty() || !type || type->args.empty()) return unsupported(s, e.range, "a literal of type " + sema::typeToString(type));
  std::string out = cpp + "{";
  for (std::size_t k = 0; k < e.ops.size(); ++k) out += (k ? ", " : "") + emitExprAs(s, *e.ops[k], type->args[0]);
  return out + "}";
}

std::string tupleLiteral(DefScope& s, const Expr& e, const sema::Type* hint) {
  const sema::Type* type = s.model.typeOf(e);
  if (cppOf(s, type).empty() && hint) type = hint;
  const std::string cpp = cppOf(s, type);
  if (cpp.empty() || !type || type->kind != TypeKind::Product || type->args.size() != e.ops.size())
    return unsupported(s, e.range, "a tuple of type " + sema::typeToString(type));
  std::string out = cpp + "(";
  for (std::size_t k = 0; k < e.ops.size(); ++k) out += (k ? ", " : "") + emitExprAs(s, *e.ops[k], type->args[k]);
  return out + ")";
}

std::string recordLiteral(DefScope& s, const Expr& e) {
  const auto* r = as<RecordDecl>(s.model.target(e.name));
  if (!r) return unsupported(s, e.range, "this record literal");
  const std::string t = recordTypeName(s.model, r);
  std::string out = "[&]() {\n        " + t + " r{};\n";
  for (std::size_t k = 0; k < e.fields.size() && k < e.ops.size(); ++k) {
    const Decl* field = nullptr;
    for (const auto& f : r->fields)
      if (f->name.text == e.fields[k].text) field = f.get();
    if (!field) return unsupported(s, e.range, "the field '" + e.fields[k].text + "'");
    out += "        r." + identifier(field->name.text) + " = " + emitExprAs(s, *e.ops[k], s.model.typeOf(*field)) + ";\n";
  }
  return out + "        return r;\n      }()";
}

// The 1-based index `k` of a tuple, a constant.
bool constantIndex(const Expr& e, std::size_t& k) {
  const Expr* x = stripParens(&e);
  if (!x || x->kind != ExprKind::IntLit) return false;
  k = static_cast<std::size_t>(std::strtoull(x->text.c_str(), nullptr, 10));
  return k >= 1;
}

std::string indexExpr(DefScope& s, const Expr& e) {
  const sema::Type* base = s.model.typeOf(*e.ops[0]);
  if (isLinear(base) && (e.ops.size() == 2 || (e.ops.size() == 3 && base->kind == TypeKind::Matrix))) {
    // v[i], m[i] (a row) and m[i, j], 1-based (robochart/linear.h)
    std::string out = emitExpr(s, *e.ops[0]);
    for (std::size_t k = 1; k < e.ops.size(); ++k)
      out = "robochart::linear::at(" + out + ", static_cast<std::int64_t>(" + emitExpr(s, *e.ops[k]) + "))";
    return out;
  }
  if (e.ops.size() != 2 || !base) return unsupported(s, e.range, "this index");
  if (base->kind == TypeKind::Product) {
    std::size_t k = 0;
    if (!constantIndex(*e.ops[1], k) || k > base->args.size())
      return unsupported(s, e.range, "a tuple index that is not a constant in range");
    return "std::get<" + std::to_string(k - 1) + ">(" + emitExpr(s, *e.ops[0]) + ")";
  }
  if (base->kind == TypeKind::Seq)
    return "(" + emitExpr(s, *e.ops[0]) + ").at(static_cast<std::int64_t>(" + emitExpr(s, *e.ops[1]) + "))";
  if (base->kind == TypeKind::Function && base->args.size() == 2)
    return "(" + emitExpr(s, *e.ops[0]) + ")(" + emitExprAs(s, *e.ops[1], base->args[0]) + ")";
  return unsupported(s, e.range, "indexing a value of type " + sema::typeToString(base));
}

std::string fieldExpr(DefScope& s, const Expr& e) {
  const sema::Type* base = s.model.typeOf(*e.ops[0]);
  const auto* r = base && base->kind == TypeKind::Record ? as<RecordDecl>(base->decl) : nullptr;
  if (!r) return unsupported(s, e.range, "this field selection");
  return "(" + emitExpr(s, *e.ops[0]) + ")." + identifier(e.field.text);
}

std::string sinceEntryRead(DefScope& s, const Expr& e, const sema::Type* type) {
  const Decl* st = s.model.target(e.name);
  auto it = st ? s.def.nodeIndex.find(st) : s.def.nodeIndex.end();
  if (it == s.def.nodeIndex.end()) return unsupported(s, e.range, "sinceEntry of this state");
  return numericAs(s, isNumeric(type) ? cppType(s.model, type) : "std::int64_t",
                   "sinceEntry(" + std::to_string(s.def.nodes[it->second].depth) + ")");
}

std::string nameRef(DefScope& s, const Expr& e, bool allowPredicate) {
  if (const Name* b = s.model.binderOf(e.name)) {
    if (s.predicateBinders.count(b) && !allowPredicate)
      return unsupported(s, e.range,
                         "the set comprehension named '" + e.name.str() +
                             "' used as a set value; {x : T | P} is supported where it is only tested for membership (`in`, "
                             "`member`, `notin`, filter's second argument)");
    std::string ref = binderRef(s, b);
    return ref.empty() ? unsupported(s, e.range, "the name '" + e.name.str() + "' here") : ref;
  }
  const Decl* d = s.model.target(e.name);
  if (!d) return unsupported(s, e.range, "the name '" + e.name.str() + "'");
  if (const auto* fn = as<FunctionDecl>(d)) return functionValue(s, *fn, s.model.typeOf(e), e.range);
  if (d->kind == ItemKind::EnumLiteral) return enumLiteral(s, d, e.range);
  if (const auto* v = as<VarDecl>(d); v && v->isConst) return constantValue(s, d, e.range);
  const sema::Type* type = nullptr;
  return emitVariable(s, e.name, &type);
}

std::string numericBinary(DefScope& s, const Expr& e, const char* op) {
  if (isLinear(s.model.typeOf(*e.ops[0])) || isLinear(s.model.typeOf(*e.ops[1]))) return linearBinary(s, e, op);
  const std::string t = cppType(s.model, s.model.typeOf(e));
  if (!isNumeric(s.model.typeOf(e))) return unsupported(s, e.range, "this operator on non-numbers");
  const std::string o = op;
  // The runtime's name of the operation (robochart/exact.h and robochart/native.h).
  const char* fn = o == "+" ? "plus" : o == "-" ? "minus" : o == "*" ? "mult" : o == "/" ? "div" : "mod";
  if (s.exact)
    return concat({"robochart::exact::", fn, "(", emitExpr(s, *e.ops[0]), ", ", emitExpr(s, *e.ops[1]), ", ",
                   exactRange(s, s.model.typeOf(e)), ")"});
  const std::string a = castTo(t, emitExpr(s, *e.ops[0]));
  const std::string b = castTo(t, emitExpr(s, *e.ops[1]));
  // Real + - *: plain IEEE. Integers, and a real / or %: checked (robochart/native.h), where the
  // semantics has no value (a zero divisor, an overflow) the run stops with a data fault.
  if (t == "double" && o != "/" && o != "%") return "(" + a + " " + op + " " + b + ")";
  return concat({"robochart::native::", fn, "(", a, ", ", b, ")"});
}

std::string comparison(DefScope& s, const Expr& e, const char* op) {
  const sema::Type* ta = relationAsSet(s.model.typeOf(*e.ops[0]));
  const sema::Type* tb = s.model.typeOf(*e.ops[1]);
  std::string a = emitExpr(s, *e.ops[0]);
  std::string b = isStructured(ta) ? emitExprAs(s, *e.ops[1], ta) : emitExpr(s, *e.ops[1]);
  if (isNumeric(ta) && isNumeric(tb)) {
    if (!s.exact) {  // exact: both are std::int64_t already
      const char* t = commonNumericType(ta, tb);
      a = castTo(t, a);
      b = castTo(t, b);
    }
  } else if (std::string(op) != "==" && std::string(op) != "!=") {
    return unsupported(s, e.range, "ordering of non-numbers");
  }
  return "(" + a + " " + op + " " + b + ")";
}

std::string binary(DefScope& s, const Expr& e) {
  switch (e.bop) {
    case BinaryOp::And: return concat({"(", emitExpr(s, *e.ops[0]), " && ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Or: return concat({"(", emitExpr(s, *e.ops[0]), " || ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Implies: return concat({"(!", emitExpr(s, *e.ops[0]), " || ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Iff: return concat({"(", emitExpr(s, *e.ops[0]), " == ", emitExpr(s, *e.ops[1]), ")"});
    case BinaryOp::Eq: return comparison(s, e, "==");
    case BinaryOp::Neq: return comparison(s, e, "!=");
    case BinaryOp::Lt: return comparison(s, e, "<");
    case BinaryOp::Le: return comparison(s, e, "<=");
    case BinaryOp::Gt: return comparison(s, e, ">");
    case BinaryOp::Ge: return comparison(s, e, ">=");
    case BinaryOp::Plus: return numericBinary(s, e, "+");
    case BinaryOp::Minus: return numericBinary(s, e, "-");
    case BinaryOp::Mul: return numericBinary(s, e, "*");
    case BinaryOp::Div: return numericBinary(s, e, "/");
    case BinaryOp::Mod: return numericBinary(s, e, "%");
    case BinaryOp::Cat:
    case BinaryOp::Caret: {
      const sema::Type* t = s.model.typeOf(e);
      return concat({"robochart::concat(", emitExprAs(s, *e.ops[0], t), ", ", emitExprAs(s, *e.ops[1], t), ")"});
    }
    case BinaryOp::In: {
      const sema::Type* set = relationAsSet(s.model.typeOf(*e.ops[1]));
      if (!set || (set->kind != TypeKind::Set && set->kind != TypeKind::Seq) || set->args.empty())
        return unsupported(s, e.range, "`in` on this value");
      s.allowPredicateSet = true;
      const std::string container = emitExpr(s, *e.ops[1]);
      return concat({"robochart::contains(", container, ", ", emitExprAs(s, *e.ops[0], set->args[0]), ")"});
    }
    default: return unsupported(s, e.range, "this operator");
  }
}

// The toolkit's functions the generated code implements (robochart/data.h).
std::string toolkitCall(DefScope& s, const FunctionDecl& fn, const Expr& e) {
  const std::string& name = fn.name.text;
  const sema::Type* result = s.model.typeOf(e);
  const std::size_t n = e.ops.size() - 1;
  auto arg = [&](std::size_t k, const sema::Type* hint) {
    return hint ? emitExprAs(s, *e.ops[k + 1], hint) : emitExpr(s, *e.ops[k + 1]);
  };
  auto argType = [&](std::size_t k) { return s.model.typeOf(*e.ops[k + 1]); };
  // The function_toolkit's predicates, funcomp and squash (cpp_function_toolkit.cpp).
  if (std::string out; functionToolkitCall(s, fn, e, out)) return out;
  if ((name == "size" || name == "card") && n == 1) {
    const std::string t = cppOf(s, result);
    if (!isNumeric(result)) return unsupported(s, e.range, "this call of " + name);
    return "static_cast<" + t + ">((" + arg(0, nullptr) + ").size())";
  }
  if ((name == "head" || name == "last" || name == "tail" || name == "front" || name == "reverse" || name == "elems") && n == 1)
    return "robochart::" + name + "(" + arg(0, nullptr) + ")";
  if (name == "concat" && n == 2) return "robochart::concat(" + arg(0, result) + ", " + arg(1, result) + ")";
  if ((name == "union" || name == "inter" || name == "diff") && n == 2) {
    const char* f = name == "union" ? "setUnion" : name == "inter" ? "setInter" : "setDiff";
    return concat({"robochart::", f, "(", arg(0, result), ", ", arg(1, result), ")"});
  }
  if ((name == "member" || name == "notin") && n == 2) {
    const sema::Type* set = argType(1);
    const sema::Type* elem = set && !set->args.empty() ? set->args[0] : nullptr;
    s.allowPredicateSet = true;
    const std::string container = arg(1, nullptr);
    return std::string(name == "notin" ? "!" : "") + "robochart::contains(" + container + ", " + arg(0, elem) + ")";
  }
  if (name == "range" && n == 2) {
    const std::string seq = cppOf(s, result);
    if (seq.empty()) return unsupported(s, e.range, "this call of range");
    return "robochart::range<" + seq + ">(" + arg(0, s.model.typeOf(*fn.params[0])) + ", " + arg(1, s.model.typeOf(*fn.params[1])) + ")";
  }
  if (name == "filter" && n == 2) {
    const std::string seq = arg(0, result);
    s.allowPredicateSet = true;
    return "robochart::filter(" + seq + ", " + arg(1, nullptr) + ")";
  }
  if (name == "subseteq" && n == 2) return "robochart::subsetEq(" + arg(0, nullptr) + ", " + arg(1, argType(0)) + ")";
  // robochart/toolkit_more.h
  if (name == "subset" && n == 2) return "robochart::subset(" + arg(0, nullptr) + ", " + arg(1, argType(0)) + ")";
  if (name == "symetric_diff" && n == 2)
    return "robochart::symmetricDiff(" + arg(0, result) + ", " + arg(1, result) + ")";
  if ((name == "min" || name == "max") && n == 1 && argType(0) && argType(0)->kind == TypeKind::Set)
    return std::string("robochart::") + (name == "min" ? "setMin(" : "setMax(") + arg(0, nullptr) + ")";
  if ((name == "hasMin" || name == "hasMax") && n == 1) return "!(" + arg(0, nullptr) + ").empty()";
  if (name == "isNonEmpty" && n == 1) return "((" + arg(0, nullptr) + ").size() > 0)";
  if (name == "isInjectiveSequence" && n == 1) return "robochart::isInjectiveSequence(" + arg(0, nullptr) + ")";
  if (name == "extract" && n == 2) return "robochart::extract(" + arg(0, nullptr) + ", " + arg(1, result) + ")";
  if ((name == "Union" || name == "Inter") && n == 1)
    return std::string("robochart::") + (name == "Union" ? "bigUnion(" : "bigInter(") + arg(0, nullptr) + ")";
  if (name == "dconcat" && n == 1) {
    const std::string out = cppOf(s, result);
    if (out.empty()) return unsupported(s, e.range, "this call of dconcat");
    return "robochart::dconcat<" + out + ">(" + arg(0, nullptr) + ")";
  }
  if ((name == "prefix" || name == "suffix" || name == "infix") && n == 2) {
    const char* f = name == "prefix" ? "isPrefix" : name == "suffix" ? "isSuffix" : "isInfix";
    return concat({"robochart::", f, "(", arg(0, nullptr), ", ", arg(1, argType(0)), ")"});
  }
  // relation_toolkit (robochart/relations.h); a result of another element type is named first.
  // A relation, or a set of pairs written as one (`dom({(| 1, 2 |)})`).
  auto pairs = [](const sema::Type* t) -> const sema::Type* {
    t = relationAsSet(t);
    const sema::Type* p = t && t->kind == TypeKind::Set && !t->args.empty() ? t->args[0] : nullptr;
    return p && p->kind == TypeKind::Product && p->args.size() == 2 ? p : nullptr;
  };
  const std::size_t relationArg = name == "dres" || name == "dsub" ? 1 : 0;
  const bool relation = n > relationArg && pairs(argType(relationArg));
  const bool unary = name == "dom" || name == "ran" || name == "rinv", binary = name == "relcomp" || name == "rimage";
  if (relation && ((unary && n == 1) || (binary && n == 2))) {
    const std::string out = cppOf(s, result);
    if (out.empty()) return unsupported(s, e.range, "this call of " + name);
    return "robochart::" + name + "<" + out + ">(" + arg(0, nullptr) + (n == 2 ? ", " + arg(1, nullptr) : std::string()) + ")";
  }
  if (relation && (name == "dres" || name == "dsub" || name == "rres" || name == "rsub") && n == 2)
    return "robochart::" + name + "(" + arg(0, nullptr) + ", " + arg(1, nullptr) + ")";
  if (relation && name == "override" && n == 2) return "robochart::relOverride(" + arg(0, result) + ", " + arg(1, result) + ")";
  if (relation && name == "tr_closure" && n == 1) return "robochart::trClosure(" + arg(0, result) + ")";
  // id and refl_tr_closure: the pairs (x, x) over the carrier of x's type, written out.
  auto identity = [&](const sema::Type* rel) {
    const sema::Type* x = pairs(rel) ? pairs(rel)->args[0] : nullptr;
    std::string why;
    const auto* carrier = x ? s.values.domain().carrier(x, &why, 4096) : nullptr;
    std::vector<semantics::Value> pairs;
    for (std::size_t k = 0; carrier && k < carrier->size(); ++k) pairs.push_back(semantics::Value::tuple({(*carrier)[k], (*carrier)[k]}));
    const std::string text = carrier ? valueLiteral(s.model, semantics::Value::set(std::move(pairs)), rel, s.exact) : std::string();
    if (text.empty())
      return unsupported(s, e.range, "'" + name + "' over " + sema::typeToString(x) + (why.empty() ? "" : " (" + why + ")"));
    return text;
  };
  if (name == "id" && n == 0) return identity(result);
  if (name == "iter" && n == 2 && pairs(argType(1)))
    return "robochart::relIter(" + arg(0, s.model.typeOf(*fn.params[0])) + ", " + arg(1, result) + ", " +
           identity(result) + ")";
  // (the semantics takes the carrier from the argument's static type: a relation, not a literal)
  if (relation && name == "refl_tr_closure" && n == 1 && argType(0)->kind == TypeKind::Relation)
    return "robochart::setUnion(robochart::trClosure(" + arg(0, result) + "), " + identity(result) + ")";
  if ((name == "first" || name == "second") && n == 1)
    return "std::get<" + std::string(name == "first" ? "0" : "1") + ">(" + arg(0, nullptr) + ")";
  if (name == "maplet" && n == 2 && result && result->kind == TypeKind::Product && result->args.size() == 2)
    return cppOf(s, result) + "(" + arg(0, result->args[0]) + ", " + arg(1, result->args[1]) + ")";
  if (name == "override" && n == 2) {
    const sema::Type* f = argType(0);
    if (!f || f->kind != TypeKind::Function || f->args.size() != 2)
      return unsupported(s, e.range, "override of a value that is not a function");
    return "robochart::override(" + arg(0, nullptr) + ", " + arg(1, nullptr) + ")";
  }
  return unsupported(s, e.range, "the toolkit function '" + name + "'");
}

// A function value applied: f(x), (override(f, g) as A -> B)(x, y).
std::string applyValue(DefScope& s, const Expr& e) {
  const sema::Type* f = s.model.typeOf(*e.ops[0]);
  if (f && f->kind == TypeKind::Relation && f->args.size() == 2 && e.ops.size() == 2)  // its one image
    return "robochart::apply(" + emitExpr(s, *e.ops[0]) + ", " + emitExprAs(s, *e.ops[1], f->args[0]) + ")";
  if (!f || f->kind != TypeKind::Function || f->args.size() != 2 || e.ops.size() < 2)
    return unsupported(s, e.range, "this call");
  std::string arg;
  if (e.ops.size() == 2) {
    arg = emitExprAs(s, *e.ops[1], f->args[0]);
  } else {
    const sema::Type* a = f->args[0];
    if (!a || a->kind != TypeKind::Product || a->args.size() + 1 != e.ops.size()) return unsupported(s, e.range, "this call's arguments");
    arg = cppOf(s, a) + "(";
    for (std::size_t k = 1; k < e.ops.size(); ++k) arg += (k > 1 ? ", " : "") + emitExprAs(s, *e.ops[k], a->args[k - 1]);
    arg += ")";
  }
  return "(" + emitExpr(s, *e.ops[0]) + ")(" + arg + ")";
}

std::string call(DefScope& s, const Expr& e) {
  const Expr* callee = e.ops.empty() ? nullptr : stripParens(e.ops[0].get());
  if (callee && callee->kind == ExprKind::EnumLit)
    if (const auto* lit = as<EnumLiteralDecl>(s.model.target(callee->name))) return constructLiteral(s, *lit, e);
  const Decl* d = !callee || callee->kind != ExprKind::NameRef || s.model.binderOf(callee->name) ? nullptr : s.model.target(callee->name);
  if (const auto* lit = as<EnumLiteralDecl>(d)) return constructLiteral(s, *lit, e);
  const auto* fn = as<FunctionDecl>(d);
  if (!fn) return applyValue(s, e);
  if (auto file = s.model.fileOf.find(fn); file != s.model.fileOf.end() && s.model.isBuiltin(file->second))
    return toolkitCall(s, *fn, e);
  if (fn->params.size() + 1 != e.ops.size()) return unsupported(s, e.range, "this call's arguments");
  // A function whose types have no C++ form is reported once, where it is first called (its
  // other calls would only repeat it: the navigation study calls mapSeq two dozen times).
  auto unsupportedFunction = [&](const std::string& why) {
    const std::string what = "the function '" + fn->name.text + "' (" + why + ")";
    const std::string message = "code generation does not support " + what + " yet";
    for (const Diagnostic& d : s.diags.all())
      if (d.code == "GEN1" && d.message == message) {
        s.ok = false;
        return std::string("0");
      }
    return unsupported(s, e.range, what);
  };
  // Said only of a type that has a type variable: `?` alone may be an unknown vector size.
  auto typeText = [&](const sema::Type* t) {
    std::vector<std::string> own;
    typeVariables(t, own);
    std::string text = sema::typeToString(t);
    return own.empty() ? text : text.append(", with a type parameter");
  };
  std::vector<std::string> vars;
  typeVariables(s.model.typeOf(*fn), vars);
  for (const auto& p : fn->params) typeVariables(s.model.typeOf(*p), vars);
  if (!vars.empty()) {
    // A generic function: a C++ template (functions.h), instantiated here with the types its
    // arguments and result have, and the capacities of those types' sets and function tables.
    std::vector<const sema::Type*> capacities;
    for (const auto& p : fn->params)
      if (cppGenericType(s.model, s.model.typeOf(*p), s.exact, capacities).empty())
        return unsupportedFunction("its parameter " + p->name.text + " : " + typeText(s.model.typeOf(*p)));
    if (cppGenericType(s.model, s.model.typeOf(*fn), s.exact, capacities).empty())
      return unsupportedFunction("its result type " + typeText(s.model.typeOf(*fn)));
    std::map<std::string, const sema::Type*> bindings;
    for (std::size_t i = 0; i < fn->params.size(); ++i)
      bindTypeVariables(s.model.typeOf(*fn->params[i]), s.model.typeOf(*e.ops[i + 1]), bindings);
    bindTypeVariables(s.model.typeOf(*fn), s.model.typeOf(e), bindings);
    std::string targs;
    for (const std::string& v : vars) {
      auto it = bindings.find(v);
      const std::string t = it == bindings.end() ? std::string() : cppOf(s, it->second);
      if (t.empty() || t == "robochart::Signal")
        return unsupported(s, e.range, "this call of '" + fn->name.text + "': its type parameter ?" + v + " is " +
                                           (it == bindings.end() ? std::string("not determined by its arguments")
                                                                 : "bound to " + sema::typeToString(it->second) + ", which has no C++ form"));
      targs += (targs.empty() ? "" : ", ") + t;
    }
    for (const sema::Type* c : capacities) targs += ", " + std::to_string(elementCapacity(substitute(c, bindings)));
    s.functions.insert(fn);
    std::string out = "fn::" + identifier(fn->name.text) + "<" + targs + ">(";
    for (std::size_t i = 0; i < fn->params.size(); ++i)
      out += (i ? ", " : "") + emitExprAs(s, *e.ops[i + 1], substitute(s.model.typeOf(*fn->params[i]), bindings));
    return out + ")";
  }
  if (cppType(s.model, s.model.typeOf(*fn), s.exact).empty())
    return unsupportedFunction("its result type " + typeText(s.model.typeOf(*fn)));
  for (const auto& p : fn->params)
    if (cppType(s.model, s.model.typeOf(*p), s.exact).empty())
      return unsupportedFunction("its parameter " + p->name.text + " : " + typeText(s.model.typeOf(*p)));
  s.functions.insert(fn);
  std::string out = "fn::" + identifier(fn->name.text) + "(";
  for (std::size_t i = 0; i < fn->params.size(); ++i) {
    if (i) out += ", ";
    out += emitExprAs(s, *e.ops[i + 1], s.model.typeOf(*fn->params[i]));
  }
  return out + ")";
}

}  // namespace

std::string emitVariable(DefScope& s, const QualifiedName& name, const sema::Type** type) {
  const Decl* d = s.model.target(name);
  if (!d) return unsupported(s, name.range, "the name '" + name.str() + "'");
  if (!s.lambdaFrames.empty()) {  // read in a lambda: copied in when the lambda is formed
    std::vector<DefScope::LambdaFrame> frames = std::move(s.lambdaFrames);
    s.lambdaFrames.clear();
    const int depth = s.lambdaDepth;
    s.lambdaDepth = 0;
    std::string outside = emitVariable(s, name, type);
    s.lambdaFrames = std::move(frames);
    s.lambdaDepth = depth;
    return captured(s, s.lambdaFrames.size(), 0, d, outside);
  }
  *type = s.model.typeOf(*d);
  if (cppType(s.model, *type, s.exact).empty() || !*type)
    return unsupported(s, name.range, "variables of type " + sema::typeToString(*type));
  if (s.def.variableIndex.count(d)) return "v_" + identifier(d->name.text);
  if (s.def.paramIndex.count(d)) return "p_" + identifier(d->name.text);
  // An operation reads and writes its caller's variables: the same declaration, or for one it
  // requires, the caller's variable of that name (semantics engine: callerVariable).
  const semantics::MachineDef* callee = &s.def;
  for (const auto& [caller, path] : s.callers) {
    if (auto it = caller->variableIndex.find(d); it != caller->variableIndex.end())
      return path + "v_" + identifier(caller->variables[it->second]->name.text);
    const auto& required = callee->sharedVariables;
    if (std::find(required.begin(), required.end(), d) != required.end())
      for (const auto* v : caller->variables)
        if (v->name.text == d->name.text) return path + "v_" + identifier(v->name.text);
    callee = caller;
  }
  if (auto it = s.structure.sharedSlots.find(d); it != s.structure.sharedSlots.end())
    return "ch_.shared" + std::to_string(it->second);
  return unsupported(s, name.range, concat({"'", name.str(), "', a variable shared with other machines or the caller"}));
}

std::string emitExpr(DefScope& s, const Expr& e) {
  const sema::Type* type = s.model.typeOf(e);
  const sema::Type* hint = s.expected;  // for this expression only, not its operands
  s.expected = nullptr;
  const bool allowPredicate = s.allowPredicateSet;
  s.allowPredicateSet = false;
  struct Depth {
    DefScope& s;
    Depth(DefScope& scope, const sema::Type* t) : s(scope) {
      if (s.exprDepth++ == 0) s.topType = t;
    }
    ~Depth() { --s.exprDepth; }
  } depth(s, type);
  switch (e.kind) {
    case ExprKind::IntLit:
      if (s.exact) return "INT64_C(" + e.text + ")";
      if (type && type->kind == TypeKind::Real) return e.text + ".0";
      if (type && type->kind == TypeKind::Nat) return "UINT64_C(" + e.text + ")";
      return "INT64_C(" + e.text + ")";
    case ExprKind::RealLit: {
      std::string t = e.text;
      if (s.exact) {
        const double d = std::strtod(t.c_str(), nullptr);
        if (d != static_cast<double>(static_cast<std::int64_t>(d)))
          return unsupported(s, e.range, "a real literal that is not an integer with --types exact (core_real holds integers)");
        return "INT64_C(" + std::to_string(static_cast<std::int64_t>(d)) + ")";
      }
      if (t.find_first_of(".eE") == std::string::npos) t += ".0";
      return t;
    }
    case ExprKind::BoolLit: return e.boolValue ? "true" : "false";
    case ExprKind::StringLit: return stringValue(e.text);
    case ExprKind::NameRef: return nameRef(s, e, allowPredicate);
    case ExprKind::EnumLit: {
      const Decl* d = s.model.target(e.name);
      if (!d || d->kind != ItemKind::EnumLiteral) return unsupported(s, e.range, "this enumeration literal");
      return enumLiteral(s, d, e.range);
    }
    case ExprKind::Paren:
      s.expected = hint;
      s.allowPredicateSet = allowPredicate;
      return concat({"(", emitExpr(s, *e.ops[0]), ")"});
    case ExprKind::Tuple: return tupleLiteral(s, e, hint);
    case ExprKind::SeqLit:
    case ExprKind::SetLit: return collectionLiteral(s, e, hint);
    case ExprKind::RecordLit: return recordLiteral(s, e);
    case ExprKind::Index: return indexExpr(s, e);
    case ExprKind::Field: return fieldExpr(s, e);
    case ExprKind::Lambda: return lambdaValue(s, e, hint);
    case ExprKind::Comprehension: return comprehension(s, e, allowPredicate);
    case ExprKind::Quantifier: return quantifier(s, e);
    case ExprKind::Let: return letValue(s, e);
    case ExprKind::Cast: {
      const sema::Type* target = e.type ? s.model.typeOf(*e.type) : type;
      if (isNumeric(target) && isNumeric(s.model.typeOf(*e.ops[0]))) return emitExprAs(s, *e.ops[0], target);
      s.expected = target;
      return emitExpr(s, *e.ops[0]);
    }
    case ExprKind::TypeTest: {
      // `e is T` as the semantics decides it: numbers by kind and sign, a value of T's own type
      // trivially.
      const sema::Type* target = e.type ? s.model.typeOf(*e.type) : nullptr;
      const sema::Type* from = s.model.typeOf(*e.ops[0]);
      if (target && from && isNumeric(target) && isNumeric(from)) {
        const std::string v = emitExpr(s, *e.ops[0]);
        const bool isDouble = !s.exact && cppType(s.model, from) == "double";
        const bool isUnsigned = !s.exact && from->kind == TypeKind::Nat;
        const std::string whole = isDouble ? "(std::floor(" + v + ") == " + v + ")" : "((void)" + v + ", true)";
        if (target->kind == TypeKind::Real) return "((void)" + v + ", true)";
        if (target->kind == TypeKind::Int) return whole;
        if (isUnsigned) return "((void)" + v + ", true)";
        return "(" + whole + " && " + v + " >= 0)";
      }
      if (target && from && sema::typeToString(target) == sema::typeToString(from)) return "((void)" + emitExpr(s, *e.ops[0]) + ", true)";
      return unsupported(s, e.range, "this type test");
    }
    case ExprKind::VectorLit:
    case ExprKind::MatrixLit: return linearLiteral(s, e, hint);
    case ExprKind::Transpose:
    case ExprKind::Inverse: return linearUnary(s, e);
    case ExprKind::Unary:
      if (e.uop == UnaryOp::Not) return "(!" + emitExpr(s, *e.ops[0]) + ")";
      if (isLinear(type)) return linearUnary(s, e);
      if (!isNumeric(type)) return unsupported(s, e.range, "negation of a non-number");
      if (s.exact) return concat({"robochart::exact::neg(", emitExpr(s, *e.ops[0]), ", ", exactRange(s, type), ")"});
      if (cppType(s.model, type) == "double") return "(-" + castTo("double", emitExpr(s, *e.ops[0])) + ")";
      return "robochart::native::neg(robochart::native::toInt(" + emitExpr(s, *e.ops[0]) + "))";
    case ExprKind::Binary: return binary(s, e);
    case ExprKind::IfExpr:
      return concat({"(", emitExpr(s, *e.ops[0]), " ? ", emitExprAs(s, *e.ops[1], type), " : ",
                     emitExprAs(s, *e.ops[2], type), ")"});
    case ExprKind::Since:
    case ExprKind::SinceEntry: {
      if (s.lambdaDepth > 0) return unsupported(s, e.range, "a clock inside a lambda");
      if (e.kind == ExprKind::SinceEntry) return sinceEntryRead(s, e, type);
      const Decl* c = s.model.target(e.name);
      auto it = c ? s.def.clockIndex.find(c) : s.def.clockIndex.end();
      if (it == s.def.clockIndex.end()) return unsupported(s, e.range, "this clock");
      return numericAs(s, isNumeric(type) ? cppType(s.model, type) : "std::int64_t", "since(" + std::to_string(it->second) + ")");
    }
    case ExprKind::Call: return call(s, e);
    default: return unsupported(s, e.range, "this kind of expression");
  }
}

std::string emitExprAs(DefScope& s, const Expr& e, const sema::Type* target) {
  target = relationAsSet(target);
  if (isStructured(target)) s.expected = target;
  std::string text = emitExpr(s, e);
  s.expected = nullptr;
  if (isNumeric(target) && !s.exact) {
    // A negative value where the model has a nat, or one beyond 64 bits, is a data fault.
    const std::string t = cppType(s.model, target);
    if (t == "std::uint64_t") return "robochart::native::toNat(" + text + ")";
    if (t == "std::int64_t") return "robochart::native::toInt(" + text + ")";
    return castTo(t, text);
  }
  // Native mode: a sequence, set or tuple of narrower numbers where wider ones are wanted.
  const sema::Type* from = relationAsSet(s.model.typeOf(e));
  if (!s.exact && target && from && from->kind == target->kind &&
      (target->kind == TypeKind::Seq || target->kind == TypeKind::Set || target->kind == TypeKind::Product ||
       isLinear(target))) {
    const std::string a = cppOf(s, from), b = cppOf(s, target);
    if (!a.empty() && !b.empty() && a != b) return "robochart::convert<" + b + ">(" + text + ")";
  }
  return text;
}

std::string exactRange(DefScope& s, const sema::Type* type) {
  std::int64_t lo = 0, hi = 0;
  if (!s.exact || !s.bounds.range(type, lo, hi)) return {};
  return concat({"INT64_C(", std::to_string(lo), "), INT64_C(", std::to_string(hi), ")"});
}

}  // namespace rc::codegen
