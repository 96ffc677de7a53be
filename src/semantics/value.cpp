// Values: construction, the total order, hashing, the two spellings and the state encoding.
//
// Records in event names: RoboTool represents a record as the tuple of its field values
// (Types_defs.csp: `nametype Types_Direction = (core_real,core_real)`), so a record prints as
// `(1, 2)`; a record with a single field prints as that field's value (CSPM has no 1-tuples).
// Strings are sequences of character codes marked with `i = 1` (see value.h).
#include "semantics/value.h"

#include <cmath>

#include <charconv>
#include <cstdlib>

#include <algorithm>
#include <cstring>
#include <functional>

namespace rc::semantics {

Value Value::enumLiteral(const ast::Decl* enumDecl, std::int64_t index, std::vector<Value> args) {
  Value v;
  v.kind = ValueKind::Enum;
  v.decl = enumDecl;
  v.i = index;
  v.elems = std::move(args);
  return v;
}

std::vector<const sema::Type*> literalParameterTypes(const sema::Model& model, const ast::Decl* enumDecl, std::int64_t index) {
  std::vector<const sema::Type*> out;
  const auto* e = ast::as<ast::EnumDecl>(enumDecl);
  if (!e || index < 0 || static_cast<std::size_t>(index) >= e->literals.size()) return out;
  for (const auto& p : e->literals[static_cast<std::size_t>(index)]->params) out.push_back(p ? model.typeOf(*p) : nullptr);
  return out;
}

Value Value::tuple(std::vector<Value> elems) {
  Value v;
  v.kind = ValueKind::Tuple;
  v.elems = std::move(elems);
  return v;
}

Value Value::record(const ast::Decl* recordDecl, std::vector<Value> fields) {
  Value v;
  v.kind = ValueKind::Record;
  v.decl = recordDecl;
  v.elems = std::move(fields);
  return v;
}

Value Value::set(std::vector<Value> elems) {
  std::sort(elems.begin(), elems.end());
  elems.erase(std::unique(elems.begin(), elems.end()), elems.end());
  Value v;
  v.kind = ValueKind::Set;
  v.elems = std::move(elems);
  return v;
}

Value Value::seq(std::vector<Value> elems) {
  Value v;
  v.kind = ValueKind::Seq;
  v.elems = std::move(elems);
  return v;
}

Value Value::string(std::string_view text) {
  std::vector<Value> chars;
  chars.reserve(text.size());
  for (unsigned char c : text) chars.push_back(integer(c));
  Value v = seq(std::move(chars));
  v.i = 1;
  return v;
}

std::string Value::stringText() const {
  std::string s;
  for (const Value& c : elems) s.push_back(static_cast<char>(c.i));
  return s;
}

namespace {

bool isNumber(ValueKind k) { return k == ValueKind::Int || k == ValueKind::Real; }

template <class T> int cmp3(T a, T b) { return a < b ? -1 : (b < a ? 1 : 0); }

}  // namespace

int compare(const Value& a, const Value& b) {
  if (isNumber(a.kind) && isNumber(b.kind)) {
    if (a.kind == ValueKind::Int && b.kind == ValueKind::Int) return cmp3(a.i, b.i);
    return cmp3(a.asDouble(), b.asDouble());
  }
  if (a.kind != b.kind) return cmp3(static_cast<int>(a.kind), static_cast<int>(b.kind));
  switch (a.kind) {
    case ValueKind::Bool:
    case ValueKind::Given:
      return cmp3(a.i, b.i);
    case ValueKind::Enum: {
      if (a.decl != b.decl) return std::less<const ast::Decl*>()(a.decl, b.decl) ? -1 : 1;
      if (int c = cmp3(a.i, b.i)) return c;
      size_t n = std::min(a.elems.size(), b.elems.size());  // a literal's arguments
      for (size_t k = 0; k < n; ++k)
        if (int c = compare(a.elems[k], b.elems[k])) return c;
      return cmp3(a.elems.size(), b.elems.size());
    }
    case ValueKind::Record:
      if (a.decl != b.decl) return std::less<const ast::Decl*>()(a.decl, b.decl) ? -1 : 1;
      [[fallthrough]];
    case ValueKind::Tuple:
    case ValueKind::Set:
    case ValueKind::Seq: {
      size_t n = std::min(a.elems.size(), b.elems.size());
      for (size_t k = 0; k < n; ++k)
        if (int c = compare(a.elems[k], b.elems[k])) return c;
      return cmp3(a.elems.size(), b.elems.size());
    }
    default:
      return 0;
  }
}

std::size_t hashValue(const Value& v) {
  auto mix = [](std::size_t h, std::size_t x) { return h ^ (x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)); };
  // Int and Real that compare equal must hash equal: hash integral doubles as integers.
  if (v.kind == ValueKind::Real) {
    double d = v.r;
    if (d == static_cast<double>(static_cast<std::int64_t>(d)))
      return hashValue(Value::integer(static_cast<std::int64_t>(d)));
    return mix(static_cast<std::size_t>(ValueKind::Real), std::hash<double>()(d));
  }
  // `i` of a Seq only marks strings, which compare equal to the same characters as a sequence.
  bool scalar = v.kind == ValueKind::Int || v.kind == ValueKind::Bool || v.kind == ValueKind::Enum ||
                v.kind == ValueKind::Given;
  std::size_t h = mix(static_cast<std::size_t>(v.kind), std::hash<std::int64_t>()(scalar ? v.i : 0));
  h = mix(h, std::hash<const void*>()(v.decl));
  for (const Value& e : v.elems) h = mix(h, hashValue(e));
  return h;
}

namespace {


std::string realText(double d) {
  if (d == static_cast<double>(static_cast<std::int64_t>(d)) && d > -1e15 && d < 1e15)
    return std::to_string(static_cast<std::int64_t>(d));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  // Shortest spelling that reads back to the same double.
  for (int prec = 1; prec <= 17; ++prec) {
    char probe[64];
    std::snprintf(probe, sizeof probe, "%.*g", prec, d);
    if (std::strtod(probe, nullptr) == d) return probe;
  }
  return buf;
}

const ast::EnumLiteralDecl* literalOf(const Value& v) {
  const auto* e = ast::as<ast::EnumDecl>(v.decl);
  if (!e || v.i < 0 || static_cast<size_t>(v.i) >= e->literals.size()) return nullptr;
  return e->literals[static_cast<size_t>(v.i)].get();
}

void joinEvent(std::string& out, const std::vector<Value>& elems, const sema::Model& model) {
  for (size_t k = 0; k < elems.size(); ++k) {
    if (k) out += ", ";
    out += toEventString(elems[k], model);
  }
}

void joinSource(std::string& out, const std::vector<Value>& elems) {
  for (size_t k = 0; k < elems.size(); ++k) {
    if (k) out += ", ";
    out += toSourceString(elems[k]);
  }
}

}  // namespace

std::string mangleQualifiedName(std::string_view qualified) {
  std::string out;
  for (size_t k = 0; k < qualified.size(); ++k) {
    if (qualified.compare(k, 2, "::") == 0) {
      out.push_back('_');
      ++k;
    } else {
      out.push_back(qualified[k]);
    }
  }
  return out;
}

std::string enumLiteralEventName(const ast::Decl* enumDecl, std::int64_t index, const sema::Model& model) {
  const auto* e = ast::as<ast::EnumDecl>(enumDecl);
  if (!e || index < 0 || static_cast<size_t>(index) >= e->literals.size()) return "?";
  auto it = model.qualifiedName.find(enumDecl);
  std::string enumName = it != model.qualifiedName.end() ? it->second : enumDecl->name.text;
  return mangleQualifiedName(enumName) + "_" + e->literals[static_cast<size_t>(index)]->name.text;
}

namespace {

// A decimal number as traces write it: -?digits(.digits)?([eE][+-]?digits)? — no hexadecimal,
// no `nan` or `inf`, no leading `+` or blanks (docs/conform.md); nullopt for anything else or a
// value that is not finite (1e400).
std::optional<double> parseDecimal(std::string_view text) {
  std::size_t k = 0;
  auto digits = [&] {
    const std::size_t from = k;
    while (k < text.size() && text[k] >= '0' && text[k] <= '9') ++k;
    return k > from;
  };
  if (k < text.size() && text[k] == '-') ++k;
  if (!digits()) return std::nullopt;
  if (k < text.size() && text[k] == '.') {
    ++k;
    if (!digits()) return std::nullopt;
  }
  if (k < text.size() && (text[k] == 'e' || text[k] == 'E')) {
    ++k;
    if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
    if (!digits()) return std::nullopt;
  }
  if (k != text.size()) return std::nullopt;
  const std::string copy(text);
  const double d = std::strtod(copy.c_str(), nullptr);
  if (!std::isfinite(d)) return std::nullopt;
  return d;
}

std::optional<std::int64_t> parseInteger(std::string_view text) {
  std::int64_t n = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return n;
}

}  // namespace

std::vector<std::string_view> splitOutsideBrackets(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  int depth = 0;
  bool quoted = false;  // inside a string ("a, b"): no separators, no brackets
  std::size_t start = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (ch == '"') quoted = !quoted;
    if (quoted) continue;
    if (ch == '(' || ch == '<' || ch == '{') ++depth;
    if (ch == ')' || ch == '>' || ch == '}') --depth;
    if (ch == sep && depth == 0) {
      parts.push_back(text.substr(start, k - start));
      start = k + 1;
    }
  }
  parts.push_back(text.substr(start));
  for (auto& part : parts)
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
  return parts;
}

std::optional<Value> parseEventValue(std::string_view text, const sema::Type* type, const sema::Model& model,
                                     bool concreteReals) {
  if (!type) return std::nullopt;
  switch (type->kind) {
    case sema::TypeKind::Boolean:
      if (text == "true") return Value::boolean(true);
      if (text == "false") return Value::boolean(false);
      return std::nullopt;
    case sema::TypeKind::Nat:
    case sema::TypeKind::Int: {
      auto n = parseInteger(text);
      if (!n || (type->kind == sema::TypeKind::Nat && *n < 0)) return std::nullopt;
      return Value::integer(*n);
    }
    case sema::TypeKind::Real: {
      if (!concreteReals)
        if (auto n = parseInteger(text)) return Value::integer(*n);
      const auto d = parseDecimal(text);
      if (!d) return std::nullopt;
      if (concreteReals) return Value::real(*d);
      // Bounded reals are integers: a whole number written with a fraction (35.0) is that integer.
      if (*d != std::floor(*d) || std::fabs(*d) >= 9e15) return std::nullopt;
      return Value::integer(static_cast<std::int64_t>(*d));
    }
    case sema::TypeKind::Enum: {
      const auto* e = ast::as<ast::EnumDecl>(type->decl);
      if (!e) return std::nullopt;
      for (std::size_t k = 0; k < e->literals.size(); ++k) {
        const std::string name = enumLiteralEventName(type->decl, static_cast<std::int64_t>(k), model);
        if (e->literals[k]->params.empty()) {
          if (name == text) return Value::enumLiteral(type->decl, static_cast<std::int64_t>(k));
          continue;
        }
        // `Pkg_Enum_go.1.true`: the literal, then one field per parameter.
        if (text.size() <= name.size() || text.compare(0, name.size(), name) != 0 || text[name.size()] != '.') continue;
        auto types = literalParameterTypes(model, type->decl, static_cast<std::int64_t>(k));
        // One parameter takes the whole rest (a real's own dot stays in it: `Pkg_E_at.0.5`).
        const std::string_view rest = text.substr(name.size() + 1);
        auto fields = types.size() == 1 ? std::vector<std::string_view>{rest} : splitOutsideBrackets(rest, '.');
        if (fields.size() != types.size()) continue;
        std::vector<Value> args;
        for (std::size_t f = 0; f < fields.size(); ++f) {
          auto a = parseEventValue(fields[f], types[f], model, concreteReals);
          if (!a) return std::nullopt;
          args.push_back(std::move(*a));
        }
        return Value::enumLiteral(type->decl, static_cast<std::int64_t>(k), std::move(args));
      }
      return std::nullopt;
    }
    case sema::TypeKind::String:
      // As toEventString prints it: the characters between quotes.
      if (text.size() < 2 || text.front() != '"' || text.back() != '"') return std::nullopt;
      return Value::string(text.substr(1, text.size() - 2));
    case sema::TypeKind::Given: {
      auto n = parseInteger(text);
      if (!n || *n < 0) return std::nullopt;
      Value v;
      v.kind = ValueKind::Given;
      v.decl = type->decl;
      v.i = *n;
      return v;
    }
    case sema::TypeKind::Product: {
      if (text.size() < 2 || text.front() != '(' || text.back() != ')') return std::nullopt;
      const auto parts = splitOutsideBrackets(text.substr(1, text.size() - 2), ',');
      if (parts.size() != type->args.size()) return std::nullopt;
      std::vector<Value> elems;
      for (std::size_t k = 0; k < parts.size(); ++k) {
        auto v = parseEventValue(parts[k], type->args[k], model, concreteReals);
        if (!v) return std::nullopt;
        elems.push_back(std::move(*v));
      }
      return Value::tuple(std::move(elems));
    }
    case sema::TypeKind::Record: {
      // As toEventString prints it: `(f1, f2, …)`, a one-field record as its field's value.
      const auto* r = ast::as<ast::RecordDecl>(type->decl);
      if (!r || r->fields.empty()) return std::nullopt;
      std::vector<Value> fields;
      if (r->fields.size() == 1) {
        auto v = parseEventValue(text, model.typeOf(*r->fields[0]), model, concreteReals);
        if (!v) return std::nullopt;
        fields.push_back(std::move(*v));
        return Value::record(type->decl, std::move(fields));
      }
      if (text.size() < 2 || text.front() != '(' || text.back() != ')') return std::nullopt;
      const auto parts = splitOutsideBrackets(text.substr(1, text.size() - 2), ',');
      if (parts.size() != r->fields.size()) return std::nullopt;
      for (std::size_t k = 0; k < parts.size(); ++k) {
        auto v = parseEventValue(parts[k], model.typeOf(*r->fields[k]), model, concreteReals);
        if (!v) return std::nullopt;
        fields.push_back(std::move(*v));
      }
      return Value::record(type->decl, std::move(fields));
    }
    case sema::TypeKind::Seq:
    case sema::TypeKind::Set: {
      // `<a, b>` and `{a, b}`; `<>` and `{}` are empty.
      const bool seq = type->kind == sema::TypeKind::Seq;
      if (text.size() < 2 || text.front() != (seq ? '<' : '{') || text.back() != (seq ? '>' : '}')) return std::nullopt;
      const std::string_view inner = text.substr(1, text.size() - 2);
      std::vector<Value> elems;
      if (inner.find_first_not_of(' ') != std::string_view::npos) {
        for (std::string_view part : splitOutsideBrackets(inner, ',')) {
          auto v = parseEventValue(part, type->args[0], model, concreteReals);
          if (!v) return std::nullopt;
          elems.push_back(std::move(*v));
        }
      }
      return seq ? Value::seq(std::move(elems)) : Value::set(std::move(elems));
    }
    case sema::TypeKind::Function:
    case sema::TypeKind::Relation: {
      // The engine's value of either is the set of its pairs, printed as a set of pairs:
      // `{(1, Pkg_Col_red), (2, Pkg_Col_blue)}`, `{}` when empty. A function's pairs have
      // distinct first components, or the text is no function.
      if (type->args.size() != 2) return std::nullopt;
      sema::Type pair;
      pair.kind = sema::TypeKind::Product;
      pair.args = {type->args[0], type->args[1]};
      sema::Type pairs;
      pairs.kind = sema::TypeKind::Set;
      pairs.args = {&pair};
      auto v = parseEventValue(text, &pairs, model, concreteReals);
      if (!v || type->kind == sema::TypeKind::Relation) return v;
      for (std::size_t k = 1; k < v->elems.size(); ++k)  // sorted: equal first components are adjacent
        if (v->elems[k].elems[0] == v->elems[k - 1].elems[0]) return std::nullopt;
      return v;
    }
    case sema::TypeKind::Vector:
    case sema::TypeKind::Matrix: {
      // Spelled as sequences (`<1, 2>`, a matrix `<<1, 2>, <3, 4>>`) of exactly the type's shape.
      if (text.size() < 2 || text.front() != '<' || text.back() != '>') return std::nullopt;
      const std::string_view inner = text.substr(1, text.size() - 2);
      std::vector<Value> elems;
      if (inner.find_first_not_of(' ') != std::string_view::npos) {
        for (std::string_view part : splitOutsideBrackets(inner, ',')) {
          std::optional<Value> v;
          if (type->kind == sema::TypeKind::Vector) {
            v = parseEventValue(part, type->args[0], model, concreteReals);
          } else {
            // a row: a vector of the matrix's columns
            sema::Type row;
            row.kind = sema::TypeKind::Vector;
            row.args = {type->args[0]};
            row.dims = {type->dims.size() > 1 ? type->dims[1] : -1};
            v = parseEventValue(part, &row, model, concreteReals);
          }
          if (!v) return std::nullopt;
          elems.push_back(std::move(*v));
        }
      }
      const std::int64_t want = type->dims.empty() ? -1 : type->dims[0];
      if (want >= 0 && elems.size() != static_cast<std::size_t>(want)) return std::nullopt;
      return Value::seq(std::move(elems));
    }
    default:
      return std::nullopt;
  }
}

std::string toEventString(const Value& v, const sema::Model& model) {
  std::string out;
  switch (v.kind) {
    case ValueKind::Int: return std::to_string(v.i);
    case ValueKind::Real: return realText(v.r);
    case ValueKind::Bool: return v.i ? "true" : "false";
    case ValueKind::Enum:
      // A literal with parameters is a datatype constructor with fields: `Pkg_Enum_go.1`.
      out = enumLiteralEventName(v.decl, v.i, model);
      for (const Value& a : v.elems) {
        out += '.';
        out += toEventString(a, model);
      }
      return out;
    case ValueKind::Given:
      // RoboTool leaves the carrier of a given type to the user's CSP, which writes integers
      // (`nametype Pkg_Chem = {0,1}` in AutonomousChemicalDetector): the k-th value is k.
      return std::to_string(v.i);
    case ValueKind::Record:
      if (v.elems.size() == 1) return toEventString(v.elems[0], model);
      [[fallthrough]];
    case ValueKind::Tuple:
      out = "(";
      joinEvent(out, v.elems, model);
      return out + ")";
    case ValueKind::Set:
      out = "{";
      joinEvent(out, v.elems, model);
      return out + "}";
    case ValueKind::Seq:
      if (v.i == 1) {  // a string: CSPM string literal (appended piecewise: GCC 12 warns
        out = "\"";   // falsely about `"\"" + text + "\""`)
        out += v.stringText();
        out += '"';
        return out;
      }
      out = "<";
      joinEvent(out, v.elems, model);
      return out + ">";
    case ValueKind::Unit: return "";
  }
  return "?";
}

std::string toSourceString(const Value& v) {
  std::string out;
  switch (v.kind) {
    case ValueKind::Int: return std::to_string(v.i);
    case ValueKind::Real: {
      std::string s = realText(v.r);
      if (s.find_first_of(".en") == std::string::npos) s += ".0";
      return s;
    }
    case ValueKind::Bool: return v.i ? "true" : "false";
    case ValueKind::Enum: {
      const ast::EnumLiteralDecl* lit = literalOf(v);
      if (!lit) return "?";
      out = v.decl->name.text + "::" + lit->name.text;
      if (!v.elems.empty()) {
        out += '(';
        joinSource(out, v.elems);
        out += ')';
      }
      return out;
    }
    case ValueKind::Given: return (v.decl ? v.decl->name.text : std::string("T")) + "#" + std::to_string(v.i);
    case ValueKind::Tuple:
      out = "(| ";
      joinSource(out, v.elems);
      return out + " |)";
    case ValueKind::Record: {
      const auto* r = ast::as<ast::RecordDecl>(v.decl);
      out = (v.decl ? v.decl->name.text : std::string("R")) + "(| ";
      for (size_t k = 0; k < v.elems.size(); ++k) {
        if (k) out += ", ";
        if (r && k < r->fields.size()) out += r->fields[k]->name.text + " = ";
        out += toSourceString(v.elems[k]);
      }
      return out + " |)";
    }
    case ValueKind::Set:
      out = "{";
      joinSource(out, v.elems);
      return out + "}";
    case ValueKind::Seq:
      if (v.i == 1) return "\"" + v.stringText() + "\"";
      out = "<";
      joinSource(out, v.elems);
      return out + ">";
    case ValueKind::Unit: return "()";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Encoding

namespace {

void putVarint(std::uint64_t n, std::string& out) {
  while (n >= 0x80) {
    out.push_back(static_cast<char>((n & 0x7f) | 0x80));
    n >>= 7;
  }
  out.push_back(static_cast<char>(n));
}

bool getVarint(std::string_view& bytes, std::uint64_t& n) {
  n = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (bytes.empty()) return false;
    auto b = static_cast<unsigned char>(bytes.front());
    bytes.remove_prefix(1);
    n |= static_cast<std::uint64_t>(b & 0x7f) << shift;
    if (!(b & 0x80)) return true;
  }
  return false;
}

std::uint64_t zigzag(std::int64_t n) {
  return (static_cast<std::uint64_t>(n) << 1) ^ static_cast<std::uint64_t>(n >> 63);
}
std::int64_t unzigzag(std::uint64_t n) {
  return static_cast<std::int64_t>(n >> 1) ^ -static_cast<std::int64_t>(n & 1);
}

struct Decoder {
  const sema::Model* model;
  bool concreteReals;
  bool ok = true;

  std::int64_t readSigned(std::string_view& b) {
    std::uint64_t n = 0;
    if (!getVarint(b, n)) ok = false;
    return unzigzag(n);
  }
  std::uint64_t readUnsigned(std::string_view& b) {
    std::uint64_t n = 0;
    if (!getVarint(b, n)) ok = false;
    return n;
  }

  Value read(const sema::Type* t, std::string_view& b) {
    using sema::TypeKind;
    if (!t || !ok) {
      ok = false;
      return Value::unit();
    }
    switch (t->kind) {
      case TypeKind::Nat:
      case TypeKind::Int:
        return Value::integer(readSigned(b));
      case TypeKind::Real: {
        if (!concreteReals) return Value::integer(readSigned(b));
        if (b.size() < 8) {
          ok = false;
          return Value::real(0);
        }
        double d;
        std::memcpy(&d, b.data(), 8);
        b.remove_prefix(8);
        return Value::real(d);
      }
      case TypeKind::Boolean:
        return Value::boolean(readUnsigned(b) != 0);
      case TypeKind::Enum: {
        const auto index = static_cast<std::int64_t>(readUnsigned(b));
        std::vector<Value> args;
        if (model)
          for (const sema::Type* p : literalParameterTypes(*model, t->decl, index)) args.push_back(read(p, b));
        return Value::enumLiteral(t->decl, index, std::move(args));
      }
      case TypeKind::Given: {
        Value v;
        v.kind = ValueKind::Given;
        v.decl = t->decl;
        v.i = static_cast<std::int64_t>(readUnsigned(b));
        return v;
      }
      case TypeKind::String: {
        std::uint64_t n = readUnsigned(b);
        std::string s;
        for (std::uint64_t k = 0; k < n && ok; ++k) s.push_back(static_cast<char>(readUnsigned(b)));
        return Value::string(s);
      }
      case TypeKind::Set:
      case TypeKind::Seq: {
        std::uint64_t n = readUnsigned(b);
        std::vector<Value> elems;
        for (std::uint64_t k = 0; k < n && ok; ++k) elems.push_back(read(t->args[0], b));
        if (t->kind == TypeKind::Seq) return Value::seq(std::move(elems));
        Value v;  // already canonical: skip the sort
        v.kind = ValueKind::Set;
        v.elems = std::move(elems);
        return v;
      }
      case TypeKind::Vector:
      case TypeKind::Matrix: {
        // Encoded as the sequence it is (vector_values.h): a length, then the elements; a
        // matrix's elements are its rows, each encoded as a vector.
        std::uint64_t n = readUnsigned(b);
        std::vector<Value> elems;
        for (std::uint64_t k = 0; k < n && ok; ++k) {
          if (t->kind == TypeKind::Vector) {
            elems.push_back(read(t->args[0], b));
            continue;
          }
          std::uint64_t m = readUnsigned(b);
          std::vector<Value> row;
          for (std::uint64_t j = 0; j < m && ok; ++j) row.push_back(read(t->args[0], b));
          elems.push_back(Value::seq(std::move(row)));
        }
        return Value::seq(std::move(elems));
      }
      case TypeKind::Function:
      case TypeKind::Relation: {
        std::uint64_t n = readUnsigned(b);
        std::vector<Value> elems;
        for (std::uint64_t k = 0; k < n && ok; ++k) {
          Value x = read(t->args[0], b);
          Value y = read(t->args[1], b);
          elems.push_back(Value::tuple({std::move(x), std::move(y)}));
        }
        Value v;
        v.kind = ValueKind::Set;
        v.elems = std::move(elems);
        return v;
      }
      case TypeKind::Product: {
        std::vector<Value> elems;
        for (const sema::Type* a : t->args) elems.push_back(read(a, b));
        return Value::tuple(std::move(elems));
      }
      case TypeKind::Record: {
        const auto* r = ast::as<ast::RecordDecl>(t->decl);
        if (!r || !model) {
          ok = false;
          return Value::unit();
        }
        std::vector<Value> fields;
        for (const auto& f : r->fields) fields.push_back(read(model->typeOf(*f), b));
        return Value::record(t->decl, std::move(fields));
      }
      case TypeKind::Unit:
        return Value::unit();
      default:
        ok = false;
        return Value::unit();
    }
  }
};

}  // namespace

void encodeValue(const Value& v, std::string& out) {
  switch (v.kind) {
    case ValueKind::Int: putVarint(zigzag(v.i), out); return;
    case ValueKind::Real: {
      char buf[8];
      std::memcpy(buf, &v.r, 8);
      out.append(buf, 8);
      return;
    }
    case ValueKind::Bool:
    case ValueKind::Given:
      putVarint(static_cast<std::uint64_t>(v.i), out);
      return;
    case ValueKind::Enum:  // the literal, then its arguments (each by its parameter's type)
      putVarint(static_cast<std::uint64_t>(v.i), out);
      for (const Value& e : v.elems) encodeValue(e, out);
      return;
    case ValueKind::Set:
    case ValueKind::Seq:
      putVarint(v.elems.size(), out);
      if (v.kind == ValueKind::Seq && v.i == 1) {  // string: raw character codes
        for (const Value& c : v.elems) putVarint(static_cast<std::uint64_t>(c.i) & 0xff, out);
        return;
      }
      [[fallthrough]];
    case ValueKind::Tuple:
    case ValueKind::Record:
      for (const Value& e : v.elems) encodeValue(e, out);
      return;
    case ValueKind::Unit: return;
  }
}

Value decodeValue(const sema::Type* type, std::string_view& bytes, bool concreteReals,
                  const sema::Model& model, bool* ok) {
  Decoder d{&model, concreteReals};
  Value v = d.read(type, bytes);
  if (ok) *ok = d.ok;
  return v;
}

}  // namespace rc::semantics
