// Spelling model names as C++: identifiers that cannot clash with keywords, string literals.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace rc::codegen {

// A C++ identifier for `name`: characters other than letters, digits and `_` become `_`
// (`a::b` → `a_b`), and a keyword gets a trailing `_`.
std::string identifier(std::string_view name);

// A C++ string literal (with quotes) holding `text`.
std::string stringLiteral(std::string_view text);

// The pieces joined (instead of `"(" + f() + ")"`, which GCC 12 at -O3 warns about wrongly).
std::string concat(std::initializer_list<std::string_view> pieces);

}  // namespace rc::codegen
