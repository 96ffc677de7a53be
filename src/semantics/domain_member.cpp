// Membership in a carrier without building it (ValueDomain::memberOf). It mirrors
// ValueDomain::build case by case: a value is a member exactly when build would have produced
// an element equal to it, and the element returned is that one (integers for numbers, the
// string flag as the carrier sets it), so an input completed with it is the same successor as
// when the carrier was enumerated. Sizes never matter here: that is the point.
#include <algorithm>
#include <cmath>

#include "semantics/domain.h"
#include "semantics/vector_values.h"

namespace rc::semantics {

std::optional<Value> ValueDomain::memberOf(const sema::Type* type, const Value& v, std::string* error) const {
  if (!type) return v;  // untyped events carry a unit, not checked against anything
  if (kind_ == DomainKind::Concrete) {
    // Types with a carrier were enumerated before inputs were deferred, the others offered
    // every value (assignments still check the variable's type).
    const auto* values = carrier(type, nullptr);
    if (!values) return v;
    auto it = std::lower_bound(values->begin(), values->end(), v);
    if (it == values->end() || *it != v) return std::nullopt;
    return *it;
  }
  return finiteMember(type, v, error);
}

std::optional<Value> ValueDomain::finiteMember(const sema::Type* type, const Value& v, std::string* error) const {
  using sema::TypeKind;
  auto all = [&](const std::vector<const sema::Type*>& parts, std::vector<Value>& out) {
    if (v.elems.size() != parts.size()) return false;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (!parts[k]) {
        if (error) *error = "a field without a type";
        return false;
      }
      auto e = finiteMember(parts[k], v.elems[k], error);
      if (!e) return false;
      out.push_back(std::move(*e));
    }
    return true;
  };
  auto each = [&](const sema::Type* element, std::vector<Value>& out) {
    for (const Value& x : v.elems) {
      auto e = finiteMember(element, x, error);
      if (!e) return false;
      out.push_back(std::move(*e));
    }
    return true;
  };
  std::vector<Value> elems;
  switch (type->kind) {
    case TypeKind::Nat:
    case TypeKind::Int:
    case TypeKind::Real: {
      // compare() equates an integral Real with the Int of the carrier.
      std::int64_t n = 0;
      if (v.kind == ValueKind::Int) {
        n = v.i;
      } else if (v.kind == ValueKind::Real && std::isfinite(v.r) && v.r == std::floor(v.r) &&
                 std::fabs(v.r) < 9e15) {
        n = static_cast<std::int64_t>(v.r);
      } else {
        return std::nullopt;
      }
      if (!inBounds(type, n)) return std::nullopt;
      return Value::integer(n);
    }
    case TypeKind::Boolean:
      if (v.kind != ValueKind::Bool || (v.i != 0 && v.i != 1)) return std::nullopt;
      return v;
    case TypeKind::Enum: {
      const auto* e = ast::as<ast::EnumDecl>(type->decl);
      if (!e) return std::nullopt;
      if (v.kind != ValueKind::Enum || v.decl != type->decl || v.i < 0 ||
          static_cast<std::size_t>(v.i) >= e->literals.size())
        return std::nullopt;
      // A literal with parameters: each argument a member of its parameter's type.
      const auto params = literalParameterTypes(model_, type->decl, v.i);
      if (params.size() != v.elems.size() || !all(params, elems)) return std::nullopt;
      return Value::enumLiteral(type->decl, v.i, std::move(elems));
    }
    case TypeKind::Given:
      if (v.kind != ValueKind::Given || v.decl != type->decl || v.i < 0 ||
          static_cast<std::size_t>(v.i) >= givenSize(type->decl))
        return std::nullopt;
      return v;
    case TypeKind::Unit:
      if (v.kind != ValueKind::Unit) return std::nullopt;
      return v;
    case TypeKind::Product:
      if (v.kind != ValueKind::Tuple || !all(type->args, elems)) return std::nullopt;
      return Value::tuple(std::move(elems));
    case TypeKind::Record: {
      const auto* r = ast::as<ast::RecordDecl>(type->decl);
      if (!r || v.kind != ValueKind::Record || v.decl != type->decl) return std::nullopt;
      std::vector<const sema::Type*> parts;
      for (const auto& f : r->fields) parts.push_back(model_.typeOf(*f));
      if (!all(parts, elems)) return std::nullopt;
      return Value::record(type->decl, std::move(elems));
    }
    case TypeKind::Set:
      if (v.kind != ValueKind::Set || !each(type->args[0], elems)) return std::nullopt;
      return Value::set(std::move(elems));
    case TypeKind::Relation:
    case TypeKind::Function: {
      if (v.kind != ValueKind::Set) return std::nullopt;
      for (std::size_t k = 0; k < v.elems.size(); ++k) {
        const Value& p = v.elems[k];
        if (p.kind != ValueKind::Tuple || p.elems.size() != 2) return std::nullopt;
        auto a = finiteMember(type->args[0], p.elems[0], error);
        auto b = a ? finiteMember(type->args[1], p.elems[1], error) : std::nullopt;
        if (!b) return std::nullopt;
        // A partial function maps each element at most once (sorted: duplicates are adjacent).
        if (type->kind == TypeKind::Function && k > 0 && elems.back().elems[0] == *a) return std::nullopt;
        elems.push_back(Value::tuple({std::move(*a), std::move(*b)}));
      }
      return Value::set(std::move(elems));
    }
    case TypeKind::Seq: {
      if (v.kind != ValueKind::Seq || v.elems.size() > bounds_.seqMaxLength || !each(type->args[0], elems))
        return std::nullopt;
      return Value::seq(std::move(elems));
    }
    case TypeKind::Vector:
    case TypeKind::Matrix: {
      // A sequence of the type's shape whose elements are members (vector_values.h).
      if (!hasShape(v, type)) return std::nullopt;
      Value m = v;
      bool ok = true;
      forEachElement(m, type, [&](Value& x) {
        if (!ok) return;
        auto e = finiteMember(type->args[0], x, error);
        if (e) x = std::move(*e); else ok = false;
      });
      if (!ok) return std::nullopt;
      return m;
    }
    case TypeKind::String: {
      if (v.kind != ValueKind::Seq) return std::nullopt;
      if (bounds_.stringValues) {
        if (!std::binary_search(bounds_.stringValues->begin(), bounds_.stringValues->end(), v.stringText()))
          return std::nullopt;
        Value s = v;
        s.i = 1;
        return s;
      }
      if (v.isString() && std::binary_search(bounds_.stringLiterals.begin(), bounds_.stringLiterals.end(), v.stringText()))
        return v;
      if (v.elems.size() > bounds_.seqMaxLength) return std::nullopt;
      for (const Value& c : v.elems) {
        if (c.kind != ValueKind::Int || c.i < 0 || c.i > 255 ||
            bounds_.stringChars.find(static_cast<char>(c.i)) == std::string::npos)
          return std::nullopt;
      }
      Value s = v;
      s.i = 1;  // as build marks the carrier's strings
      return s;
    }
    default:
      if (error) *error = "the type " + sema::typeToString(type) + " has no enumerable carrier";
      return std::nullopt;
  }
}

}  // namespace rc::semantics
