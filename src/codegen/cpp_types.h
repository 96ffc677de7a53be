// RoboChart types and values as C++ (decisions.md §8). Native mode: real → double,
// int → std::int64_t, nat → std::uint64_t; exact mode: every number is a std::int64_t inside its
// type's bounds. Both: boolean → bool, an enumeration → an enum class named like its CSP
// spelling (`Pkg_Loc`), a given type → the index of its value. Other types are not supported yet.
#pragma once

#include <string>

#include "sema/model.h"
#include "semantics/value.h"

namespace rc::codegen {

// Empty when the type has no C++ counterpart yet. An untyped event (null / unit) is
// `robochart::Signal`.
std::string cppType(const sema::Model& model, const sema::Type* type, bool exact = false);

bool isNumeric(const sema::Type* type);

// `Pkg_Loc` for an EnumDecl.
std::string enumTypeName(const sema::Model& model, const ast::Decl* enumDecl);

// A C++ expression for value `v` of type `type`; empty when not supported.
std::string valueLiteral(const sema::Model& model, const semantics::Value& v, const sema::Type* type,
                         bool exact = false);

// The default initial value of a variable of `type` (semantics.md §3: 0, true, first literal).
std::string defaultLiteral(const sema::Model& model, const sema::Type* type, bool exact = false);

// The C++ type two numeric operands are compared or combined in: real, else int when either
// is int, else nat.
const char* commonNumericType(const sema::Type* a, const sema::Type* b);

}  // namespace rc::codegen
