#include "codegen/cpp_types.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "codegen/cpp_names.h"

namespace rc::codegen {

using sema::TypeKind;

namespace {
struct DataCapacities {
  std::size_t seq = 16;
  const semantics::ValueDomain* bounds = nullptr;
  bool exact = false;
};
DataCapacities& capacities() {
  static DataCapacities c;
  return c;
}
// Exact mode: the size of the finite carrier of `type` (sets and function tables hold that
// many); native mode, or a carrier too large: the sequence capacity.
std::size_t carrierCapacity(const sema::Type* type) {
  const DataCapacities& c = capacities();
  if (!c.exact || !c.bounds) return c.seq;
  const auto* carrier = c.bounds->carrier(type, nullptr, 4096);
  return carrier && !carrier->empty() ? carrier->size() : c.seq;
}
// The types the code generator makes (relations as sets, substitutions of type variables).
sema::TypeTable& madeTypes() {
  static sema::TypeTable table;
  return table;
}
std::size_t seqCapacity() {
  const DataCapacities& c = capacities();
  if (!c.exact || !c.bounds) return c.seq;
  return std::max<std::size_t>(1, 2 * c.bounds->bounds().seqMaxLength);
}
// The characters a string holds. Exact mode: twice the longest string of the finite carrier
// (so that `s ^ t` of two of them can be formed before the assignment checks it); native mode:
// the sequence capacity, at least 64 and twice the model's longest literal.
std::size_t stringCapacity() {
  const DataCapacities& c = capacities();
  std::size_t longest = 0;
  if (c.bounds) {
    const semantics::Bounds& b = c.bounds->bounds();
    for (const std::string& s : b.stringValues ? *b.stringValues : b.stringLiterals) longest = std::max(longest, s.size());
    if (c.exact && !b.stringValues) longest = std::max(longest, b.seqMaxLength);
  }
  if (c.exact) return std::max<std::size_t>(1, 2 * longest);
  return std::max({c.seq, std::size_t{64}, 2 * longest});
}
}  // namespace

void setDataCapacities(std::size_t seqCapacity, const semantics::ValueDomain* bounds, bool exact) {
  capacities() = DataCapacities{seqCapacity == 0 ? 1 : seqCapacity, bounds, exact};
}

std::string recordTypeName(const sema::Model& model, const ast::Decl* recordDecl) { return enumTypeName(model, recordDecl); }

bool isConstructorEnum(const ast::Decl* enumDecl) {
  const auto* e = ast::as<ast::EnumDecl>(enumDecl);
  if (!e) return false;
  for (const auto& lit : e->literals)
    if (!lit->params.empty()) return true;
  return false;
}

std::string stringType() { return "robochart::String<" + std::to_string(stringCapacity()) + ">"; }

std::string stringValue(const std::string& text) { return stringType() + "(" + stringLiteral(text) + ")"; }

namespace {

// The C++ form of a tuple, sequence, set or function type from the forms of its parts
// (`element(k)`) and the capacity of a set or a function's table (`capacity(key type)`); empty
// when a part has none. Shared by cppType and cppGenericType, which differ only in those two.
template <typename Element, typename Capacity>
std::string composedType(const sema::Type* type, Element element, Capacity capacity) {
  auto usable = [](const std::string& t) { return !t.empty() && t != "robochart::Signal"; };
  switch (type->kind) {
    case TypeKind::Product: {
      std::string out = "std::tuple<";
      for (std::size_t k = 0; k < type->args.size(); ++k) {
        std::string t = element(k);
        if (!usable(t)) return {};
        out += (k ? ", " : "") + t;
      }
      return out + ">";
    }
    case TypeKind::Seq:
    case TypeKind::Set: {
      std::string t = element(0);
      if (!usable(t)) return {};
      const std::string n = type->kind == TypeKind::Seq ? std::to_string(seqCapacity()) : capacity(type->args[0]);
      return std::string(type->kind == TypeKind::Seq ? "robochart::Seq<" : "robochart::Set<") + t + ", " + n + ">";
    }
    case TypeKind::Function: {
      std::string a = element(0), r = element(1);
      if (!usable(a) || !usable(r)) return {};
      return "robochart::Fn<" + a + ", " + r + ", " + capacity(type->args[0]) + ">";
    }
    case TypeKind::Vector:
    case TypeKind::Matrix: {
      // std::array<T, n>; a matrix the array of its rows (robochart/linear.h).
      std::string t = element(0);
      const bool matrix = type->kind == TypeKind::Matrix;
      if (!usable(t) || type->dims.size() != (matrix ? 2u : 1u)) return {};
      for (std::int64_t d : type->dims)
        if (d < 0) return {};
      std::string row = "std::array<" + t + ", " + std::to_string(type->dims.back()) + ">";
      return matrix ? "std::array<" + row + ", " + std::to_string(type->dims[0]) + ">" : row;
    }
    default: return {};
  }
}

}  // namespace

const sema::Type* relationAsSet(const sema::Type* type) {
  if (!type || type->kind != TypeKind::Relation || type->args.size() != 2) return type;
  return madeTypes().setOf(madeTypes().product({type->args[0], type->args[1]}));
}

std::string cppType(const sema::Model& model, const sema::Type* type, bool exact) {
  if (!type || type->kind == TypeKind::Unit) return "robochart::Signal";
  if (type->kind == TypeKind::Relation) return cppType(model, relationAsSet(type), exact);
  if (exact && isNumeric(type)) return "std::int64_t";
  auto element = [&](std::size_t k) { return k < type->args.size() ? cppType(model, type->args[k], exact) : std::string(); };
  switch (type->kind) {
    case TypeKind::Product:
    case TypeKind::Seq:
    case TypeKind::Set:
    case TypeKind::Function:
    case TypeKind::Vector:
    case TypeKind::Matrix:
      return composedType(type, element, [](const sema::Type* key) { return std::to_string(carrierCapacity(key)); });
    case TypeKind::Record: return type->decl ? recordTypeName(model, type->decl) : std::string();
    case TypeKind::String: return stringType();
    default: break;
  }
  switch (type->kind) {
    case TypeKind::Nat: return "std::uint64_t";
    case TypeKind::Int: return "std::int64_t";
    case TypeKind::Real: return "double";
    case TypeKind::Boolean: return "bool";
    case TypeKind::Enum: return enumTypeName(model, type->decl);
    case TypeKind::Given: return "std::int64_t";  // the k-th value of a given type is k, as in traces
    default: return {};
  }
}

bool isNumeric(const sema::Type* type) {
  return type && (type->kind == TypeKind::Nat || type->kind == TypeKind::Int || type->kind == TypeKind::Real);
}

std::string enumTypeName(const sema::Model& model, const ast::Decl* enumDecl) {
  auto it = model.qualifiedName.find(enumDecl);
  return identifier(semantics::mangleQualifiedName(it != model.qualifiedName.end() ? it->second : enumDecl->name.text));
}

namespace {
std::string realLiteral(double d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
std::string integerLiteral(std::int64_t n, const sema::Type* type) {
  if (type && type->kind == TypeKind::Nat) return "UINT64_C(" + std::to_string(n < 0 ? 0 : n) + ")";
  return "INT64_C(" + std::to_string(n) + ")";
}
}  // namespace

std::string valueLiteral(const sema::Model& model, const semantics::Value& v, const sema::Type* type, bool exact) {
  using semantics::ValueKind;
  if (!type) return {};
  type = relationAsSet(type);
  if (exact && isNumeric(type)) {
    if (v.kind == ValueKind::Int) return integerLiteral(v.i, nullptr);
    if (v.kind == ValueKind::Real && v.r == static_cast<double>(static_cast<std::int64_t>(v.r)))
      return integerLiteral(static_cast<std::int64_t>(v.r), nullptr);
    return {};
  }
  switch (type->kind) {
    case TypeKind::Real:
      if (v.kind == ValueKind::Int || v.kind == ValueKind::Real) return realLiteral(v.asDouble());
      return {};
    case TypeKind::Nat:
    case TypeKind::Int:
      if (v.kind == ValueKind::Int) return integerLiteral(v.i, type);
      if (v.kind == ValueKind::Real) return integerLiteral(static_cast<std::int64_t>(v.r), type);
      return {};
    case TypeKind::Boolean:
      if (v.kind == ValueKind::Bool) return v.i ? "true" : "false";
      return {};
    case TypeKind::String:
      if (v.kind != ValueKind::Seq || v.elems.size() > stringCapacity()) return {};
      return stringValue(v.stringText());
    case TypeKind::Given:
      if (v.kind == ValueKind::Given || v.kind == ValueKind::Int) return integerLiteral(v.i, nullptr);
      return {};
    case TypeKind::Enum: {
      const auto* e = ast::as<ast::EnumDecl>(type->decl);
      if (v.kind != ValueKind::Enum || !e || v.i < 0 || static_cast<std::size_t>(v.i) >= e->literals.size()) return {};
      const std::string lit = identifier(e->literals[static_cast<std::size_t>(v.i)]->name.text);
      if (!isConstructorEnum(e)) return enumTypeName(model, type->decl) + "::" + lit;
      // `Pkg_Cmd::make_go(UINT64_C(1))`
      const auto params = semantics::literalParameterTypes(model, e, v.i);
      if (params.size() != v.elems.size()) return {};
      std::string out = enumTypeName(model, e) + "::make_" + lit + "(";
      for (std::size_t k = 0; k < params.size(); ++k) {
        std::string c = valueLiteral(model, v.elems[k], params[k], exact);
        if (c.empty()) return {};
        out += (k ? ", " : "") + c;
      }
      return out + ")";
    }
    case TypeKind::Product: {  // `std::tuple<A, B>(a, b)`
      if (v.kind != ValueKind::Tuple || v.elems.size() != type->args.size()) return {};
      std::string out = cppType(model, type, exact);
      if (out.empty()) return {};
      out += "(";
      for (std::size_t k = 0; k < v.elems.size(); ++k) {
        std::string c = valueLiteral(model, v.elems[k], type->args[k], exact);
        if (c.empty()) return {};
        out += (k ? ", " : "") + c;
      }
      return out + ")";
    }
    case TypeKind::Record: {
      const auto* r = ast::as<ast::RecordDecl>(type->decl);
      if (!r || v.kind != ValueKind::Record || v.elems.size() != r->fields.size()) return {};
      const std::string t = recordTypeName(model, r);
      std::string out = "[]() {\n        " + t + " r{};\n";
      for (std::size_t k = 0; k < r->fields.size(); ++k) {
        std::string c = valueLiteral(model, v.elems[k], model.typeOf(*r->fields[k]), exact);
        if (c.empty()) return {};
        out += "        r." + identifier(r->fields[k]->name.text) + " = " + c + ";\n";
      }
      return out + "        return r;\n      }()";
    }
    case TypeKind::Seq:
    case TypeKind::Set: {  // `robochart::Seq<T, N>{a, b}`
      if ((v.kind != ValueKind::Seq && v.kind != ValueKind::Set) || type->args.empty()) return {};
      const std::size_t capacity = type->kind == TypeKind::Seq ? seqCapacity() : carrierCapacity(type->args[0]);
      if (v.elems.size() > capacity) return {};
      std::string out = cppType(model, type, exact);
      if (out.empty()) return {};
      out += "{";
      for (std::size_t k = 0; k < v.elems.size(); ++k) {
        std::string c = valueLiteral(model, v.elems[k], type->args[0], exact);
        if (c.empty()) return {};
        out += (k ? ", " : "") + c;
      }
      return out + "}";
    }
    case TypeKind::Vector:
    case TypeKind::Matrix: {  // `std::array<T, n>{{a, b}}`, a matrix's rows likewise
      const std::string out = cppType(model, type, exact);
      if (out.empty() || v.kind != ValueKind::Seq || type->dims.empty() ||
          v.elems.size() != static_cast<std::size_t>(type->dims[0]))
        return {};
      std::string text = out + "{{";
      for (std::size_t k = 0; k < v.elems.size(); ++k) {
        std::string c;
        if (type->kind == TypeKind::Vector) {
          c = valueLiteral(model, v.elems[k], type->args[0], exact);
        } else {
          const semantics::Value& row = v.elems[k];
          if (row.kind != ValueKind::Seq || row.elems.size() != static_cast<std::size_t>(type->dims[1])) return {};
          c = "{{";
          for (std::size_t j = 0; j < row.elems.size(); ++j) {
            std::string x = valueLiteral(model, row.elems[j], type->args[0], exact);
            if (x.empty()) return {};
            c += (j ? ", " : "") + x;
          }
          c += "}}";
        }
        if (c.empty()) return {};
        text += (k ? ", " : "") + c;
      }
      return text + "}}";
    }
    case TypeKind::Function: {  // its graph, a set of pairs: `robochart::Fn<A, R, K>::graph({...})`
      if (v.kind != ValueKind::Set || type->args.size() != 2 || v.elems.size() > carrierCapacity(type->args[0])) return {};
      std::string out = cppType(model, type, exact);
      if (out.empty()) return {};
      out += "::graph({";
      for (std::size_t k = 0; k < v.elems.size(); ++k) {
        const semantics::Value& p = v.elems[k];
        if (p.kind != ValueKind::Tuple || p.elems.size() != 2) return {};
        std::string a = valueLiteral(model, p.elems[0], type->args[0], exact), r = valueLiteral(model, p.elems[1], type->args[1], exact);
        if (a.empty() || r.empty()) return {};
        out += (k ? ", " : "") + ("std::tuple<" + cppType(model, type->args[0], exact) + ", " + cppType(model, type->args[1], exact) +
                                  ">(" + a + ", " + r + ")");
      }
      return out + "})";
    }
    default:
      return {};
  }
}

std::string defaultLiteral(const sema::Model& model, const sema::Type* type, bool exact) {
  if (!type) return {};
  type = relationAsSet(type);
  if (exact && isNumeric(type)) return "INT64_C(0)";
  switch (type->kind) {
    case TypeKind::Product: {  // component-wise (a boolean component starts true)
      std::string out = cppType(model, type, exact);
      if (out.empty()) return {};
      out += "(";
      for (std::size_t k = 0; k < type->args.size(); ++k) {
        std::string d = defaultLiteral(model, type->args[k], exact);
        if (d.empty()) return {};
        out += (k ? ", " : "") + d;
      }
      return out + ")";
    }
    case TypeKind::Vector:
    case TypeKind::Matrix: {  // element by element (a boolean element starts true)
      std::string t = cppType(model, type, exact);
      return t.empty() ? t : "robochart::defaultValue<" + t + ">()";
    }
    case TypeKind::Record:  // the struct's members start at their defaults
    case TypeKind::Seq:
    case TypeKind::Set:
    case TypeKind::Function: {
      std::string t = cppType(model, type, exact);
      return t.empty() ? t : t + "{}";
    }
    case TypeKind::String: return stringType() + "{}";
    case TypeKind::Real: return "0.0";
    case TypeKind::Nat: return "UINT64_C(0)";
    case TypeKind::Int: return "INT64_C(0)";
    case TypeKind::Boolean: return "true";
    case TypeKind::Given: return "INT64_C(0)";
    case TypeKind::Enum: {
      const auto* e = ast::as<ast::EnumDecl>(type->decl);
      if (!e || e->literals.empty()) return {};
      // A constructor's struct starts at its first literal with its parameters' defaults.
      if (isConstructorEnum(e)) return enumTypeName(model, e) + "{}";
      return enumTypeName(model, type->decl) + "::" + identifier(e->literals[0]->name.text);
    }
    default: return {};
  }
}

std::string exactFits(const sema::Model& model, const semantics::ValueDomain& bounds, const sema::Type* type,
                      const std::string& expr) {
  if (!type) return {};
  type = relationAsSet(type);
  std::int64_t lo = 0, hi = 0;
  if (isNumeric(type)) {
    if (!bounds.range(type, lo, hi)) return {};
    return "robochart::exact::fits(" + expr + ", INT64_C(" + std::to_string(lo) + "), INT64_C(" + std::to_string(hi) + "))";
  }
  std::vector<std::string> parts;
  switch (type->kind) {
    case TypeKind::String: {  // the finite carrier of string (semantics' ValueDomain::finiteMember)
      const semantics::Bounds& b = bounds.bounds();
      std::string list;
      for (const std::string& v : b.stringValues ? *b.stringValues : b.stringLiterals)
        list += (list.empty() ? "" : ", ") + stringLiteral(v);
      if (b.stringValues) return "robochart::exact::stringOneOf(" + expr + ", {" + list + "})";
      return "robochart::exact::stringFits(" + expr + ", " + std::to_string(b.seqMaxLength) + "u, " +
             stringLiteral(b.stringChars) + ", {" + list + "})";
    }
    case TypeKind::Enum:  // each argument of the literal it holds in its parameter's type
      if (const auto* e = ast::as<ast::EnumDecl>(type->decl); e && isConstructorEnum(e))
        for (std::size_t k = 0; k < e->literals.size(); ++k) {
          const auto params = semantics::literalParameterTypes(model, e, static_cast<std::int64_t>(k));
          const std::string lit = identifier(e->literals[k]->name.text);
          std::string args;
          for (std::size_t a = 0; a < params.size(); ++a) {
            std::string c = exactFits(model, bounds, params[a],
                                      "std::get<" + std::to_string(a) + ">((" + expr + ").args_" + lit + ")");
            if (!c.empty()) args += (args.empty() ? "" : " && ") + c;
          }
          if (!args.empty())
            parts.push_back("((" + expr + ").tag != " + enumTypeName(model, e) + "::Tag::" + lit + " || (" + args + "))");
        }
      break;
    case TypeKind::Product:
      for (std::size_t k = 0; k < type->args.size(); ++k) {
        std::string c = exactFits(model, bounds, type->args[k], "std::get<" + std::to_string(k) + ">(" + expr + ")");
        if (!c.empty()) parts.push_back(c);
      }
      break;
    case TypeKind::Record:
      if (const auto* r = ast::as<ast::RecordDecl>(type->decl))
        for (const auto& f : r->fields) {
          std::string c = exactFits(model, bounds, model.typeOf(*f), expr + "." + identifier(f->name.text));
          if (!c.empty()) parts.push_back(c);
        }
      break;
    case TypeKind::Vector:
    case TypeKind::Matrix: {
      std::string c = type->args.empty() ? std::string() : exactFits(model, bounds, type->args[0], "x");
      if (c.empty()) break;
      if (type->kind == TypeKind::Matrix)
        c = "robochart::allOf(row, [&](const auto& x) { return " + c + "; })";
      parts.push_back("robochart::allOf(" + expr + ", [&](const auto& " + (type->kind == TypeKind::Matrix ? "row" : "x") +
                      ") { return " + c + "; })");
      break;
    }
    case TypeKind::Seq:
    case TypeKind::Set: {
      if (type->kind == TypeKind::Seq)
        parts.push_back("(" + expr + ").size() <= " + std::to_string(bounds.bounds().seqMaxLength) + "u");
      std::string c = type->args.empty() ? std::string() : exactFits(model, bounds, type->args[0], "x");
      if (!c.empty()) parts.push_back("robochart::allOf(" + expr + ", [&](const auto& x) { return " + c + "; })");
      break;
    }
    default: break;
  }
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : " && ") + p;
  return out;
}

void typeVariables(const sema::Type* type, std::vector<std::string>& out) {
  if (!type) return;
  if (type->kind == TypeKind::TypeVar) {
    if (std::find(out.begin(), out.end(), type->name) == out.end()) out.push_back(type->name);
    return;
  }
  for (const sema::Type* a : type->args) typeVariables(a, out);
}

namespace {
int numericRank(const sema::Type* t) {
  if (!t) return -1;
  switch (t->kind) {
    case TypeKind::Nat: return 0;
    case TypeKind::Int: return 1;
    case TypeKind::Real: return 2;
    default: return -1;
  }
}
}  // namespace

const sema::Type* substitute(const sema::Type* type, const std::map<std::string, const sema::Type*>& bindings) {
  if (!type) return type;
  if (type->kind == TypeKind::TypeVar) {
    auto it = bindings.find(type->name);
    return it == bindings.end() ? type : it->second;
  }
  if (type->args.empty()) return type;
  std::vector<const sema::Type*> args;
  bool changed = false;
  for (const sema::Type* a : type->args) {
    args.push_back(substitute(a, bindings));
    changed = changed || args.back() != a;
  }
  if (!changed) return type;
  return madeTypes().make(type->kind, std::move(args), type->dims, type->decl, type->name);
}

void bindTypeVariables(const sema::Type* declared, const sema::Type* actual, std::map<std::string, const sema::Type*>& bindings) {
  if (!declared || !actual || actual->kind == TypeKind::Error) return;
  if (declared->kind == TypeKind::TypeVar) {
    if (actual->kind == TypeKind::TypeVar) return;
    auto it = bindings.find(declared->name);
    if (it == bindings.end()) bindings[declared->name] = actual;
    else if (numericRank(actual) > numericRank(it->second) && numericRank(it->second) >= 0) it->second = actual;
    return;
  }
  // A relation matches a relation or a set of pairs (a literal): both are sets of pairs.
  declared = relationAsSet(declared);
  actual = relationAsSet(actual);
  if (declared->kind != actual->kind || declared->args.size() != actual->args.size()) return;
  for (std::size_t k = 0; k < declared->args.size(); ++k) bindTypeVariables(declared->args[k], actual->args[k], bindings);
}

std::string cppGenericType(const sema::Model& model, const sema::Type* type, bool exact,
                           std::vector<const sema::Type*>& capacities) {
  std::vector<std::string> vars;
  typeVariables(type, vars);
  if (vars.empty()) return cppType(model, type, exact);
  if (type->kind == TypeKind::TypeVar) return identifier(type->name);
  // A relation is the set of its pairs, here as everywhere (its capacity: that of ?X * ?Y).
  if (type->kind == TypeKind::Relation) return cppGenericType(model, relationAsSet(type), exact, capacities);
  auto element = [&](std::size_t k) {
    return k < type->args.size() ? cppGenericType(model, type->args[k], exact, capacities) : std::string();
  };
  // The capacity of a set of, or function from, a type with a type variable: a parameter.
  auto capacity = [&](const sema::Type* elem) {
    std::vector<std::string> inner;
    typeVariables(elem, inner);
    if (inner.empty()) return std::to_string(elementCapacity(elem));
    auto it = std::find(capacities.begin(), capacities.end(), elem);
    if (it == capacities.end()) it = capacities.insert(capacities.end(), elem);
    return "Cap" + std::to_string(it - capacities.begin() + 1);
  };
  return composedType(type, element, capacity);
}

std::size_t elementCapacity(const sema::Type* element) { return carrierCapacity(element); }

bool containsFunction(const sema::Model& model, const sema::Type* type, int depth) {
  if (!type || depth > 16) return false;
  if (type->kind == TypeKind::Function || type->kind == TypeKind::Relation) return true;
  for (const sema::Type* a : type->args)
    if (containsFunction(model, a, depth + 1)) return true;
  if (const auto* r = type->kind == TypeKind::Record ? ast::as<ast::RecordDecl>(type->decl) : nullptr)
    for (const auto& f : r->fields)
      if (containsFunction(model, model.typeOf(*f), depth + 1)) return true;
  return false;
}

const char* commonNumericType(const sema::Type* a, const sema::Type* b) {
  auto is = [&](TypeKind k) { return (a && a->kind == k) || (b && b->kind == k); };
  if (is(TypeKind::Real)) return "double";
  if (is(TypeKind::Int)) return "std::int64_t";
  return "std::uint64_t";
}

}  // namespace rc::codegen
