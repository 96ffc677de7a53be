// Values of RoboChart expressions as the semantics engine computes them, and their compact
// encoding inside state vectors.
//
// One Value type serves both value domains (decisions.md §8): in the finite domain every
// number is an integer (RoboTool's `core_real` holds integers, `/` is integer division); in
// the concrete domain `real` values are doubles. Scalars never touch the heap; only sets,
// sequences, tuples and records own an element vector.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sema/model.h"
#include "sema/types.h"
#include "syntax/ast.h"

namespace rc::semantics {

enum class ValueKind : std::uint8_t {
  Int,     // nat, int, and real in the finite domain; `i`
  Real,    // real in the concrete domain; `r`
  Bool,    // `i` is 0 or 1
  Enum,    // `i` = index of the literal in its EnumDecl; `decl` = the EnumDecl; elems = the
           // arguments of a literal with parameters (`go(1)`), empty otherwise
  Given,   // a value of a given type `type T`: `i` = index in its finite carrier
  Tuple,   // elems = components (also products and maplets)
  Record,  // elems = fields in declaration order; `decl` = the RecordDecl
  Set,     // elems sorted (by compare) and without duplicates
  Seq,     // elems in order; `i` = 1 marks a string (elems = character codes as Int)
  Unit,    // no value (untyped events, operation calls)
};

struct Value {
  ValueKind kind = ValueKind::Int;
  std::int64_t i = 0;
  double r = 0;
  const ast::Decl* decl = nullptr;
  std::vector<Value> elems;

  static Value integer(std::int64_t n) { Value v; v.i = n; return v; }
  static Value real(double d) { Value v; v.kind = ValueKind::Real; v.r = d; return v; }
  static Value boolean(bool b) { Value v; v.kind = ValueKind::Bool; v.i = b; return v; }
  static Value unit() { Value v; v.kind = ValueKind::Unit; return v; }
  static Value enumLiteral(const ast::Decl* enumDecl, std::int64_t index, std::vector<Value> args = {});
  static Value tuple(std::vector<Value> elems);
  static Value record(const ast::Decl* recordDecl, std::vector<Value> fields);
  static Value set(std::vector<Value> elems);  // sorts and removes duplicates
  static Value seq(std::vector<Value> elems);
  // A `string` value: a Seq of character codes with `i` = 1.
  static Value string(std::string_view text);
  std::string stringText() const;  // the characters of a string value
  bool isString() const { return kind == ValueKind::Seq && i == 1; }

  bool isTrue() const { return kind == ValueKind::Bool && i != 0; }
  // Numeric value as a double (Int or Real).
  double asDouble() const { return kind == ValueKind::Real ? r : static_cast<double>(i); }
};

// A total order: kinds first, then contents (Int and Real compare numerically).
int compare(const Value& a, const Value& b);
inline bool operator==(const Value& a, const Value& b) { return compare(a, b) == 0; }
inline bool operator!=(const Value& a, const Value& b) { return compare(a, b) != 0; }
inline bool operator<(const Value& a, const Value& b) { return compare(a, b) < 0; }
std::size_t hashValue(const Value& v);

// The spelling RoboTool uses in event names and FDR output: `3`, `true`, `Pkg_Enum_Lit`
// (package `a::b` becomes `a_b`), `(1, 2)` for tuples, `{0, 1}` for sets, `<1, 2>` for
// sequences; records as value.cpp documents. Enumeration and record names come from
// `model.qualifiedName`.
std::string toEventString(const Value& v, const sema::Model& model);
// The parts of an event name or value spelling separated by `sep` outside brackets: `(1, 2)`,
// `<0, 1>`, `{…}` and strings (`"a, b"`) stay whole. Leading spaces of each part are dropped (`(a, b)` → `a`, `b`).
std::vector<std::string_view> splitOutsideBrackets(std::string_view text, char sep);
// The types of the parameters of an enumeration literal (`go(nat)`: nat); empty for a plain one.
std::vector<const sema::Type*> literalParameterTypes(const sema::Model& model, const ast::Decl* enumDecl, std::int64_t index);

// The inverse of toEventString for a value of `type` (bool, nat, int, real, strings, enumerations,
// given types, and tuples, records, sequences and sets of those; relations and functions as the
// sets of pairs they are, `{(1, 2), (3, 4)}`): the value a recorded trace spells
// `text`, or nullopt when `text` is not such a value. `concreteReals`: a `real` reads as a
// double (else as an integer).
std::optional<Value> parseEventValue(std::string_view text, const sema::Type* type, const sema::Model& model,
                                     bool concreteReals);
// `Pkg_Enum_Lit` for literal `index` of `enumDecl` (also the CSP name of the literal).
std::string enumLiteralEventName(const ast::Decl* enumDecl, std::int64_t index, const sema::Model& model);

// The spelling a RoboChart user writes: `3`, `true`, `Loc::left`, `(| 1, 2 |)`, `{0, 1}`,
// `<1, 2>`, `R(| f = 1 |)` — used in configurations of counter-examples.
std::string toSourceString(const Value& v);

// RoboTool's mangling of a qualified name into one CSP identifier: `a::b::E` → `a_b_E`.
std::string mangleQualifiedName(std::string_view qualified);

// Compact, canonical byte encoding inside a state vector. The type says how to decode, so
// the encoding carries no tags: Int as zig-zag varint, Bool/Enum/Given as one byte (varint
// when larger), Real as 8 bytes, Set/Seq as a length varint then the elements, Tuple/Record
// as their fields. Equal values have equal encodings.
void encodeValue(const Value& v, std::string& out);
// Reads one value of type `type` from the front of `bytes` and advances it. Field types of
// records come from `model`; `ok` (optional) is false when the bytes ran out or the type has
// no encoding (type variables, vectors).
Value decodeValue(const sema::Type* type, std::string_view& bytes, bool concreteReals,
                  const sema::Model& model, bool* ok = nullptr);

}  // namespace rc::semantics
