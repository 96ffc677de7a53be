// "Did you mean …?" for names a user mistyped: a case-insensitive edit distance and the closest
// candidate within a small distance (a third of the name's length, at most 3).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rc::sema {

size_t editDistance(const std::string& a, const std::string& b);
// The closest candidate within a small distance, or "".
std::string closest(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace rc::sema
