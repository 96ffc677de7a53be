// Test support: random input scripts from a list of possible tokens (fixed seed).
#pragma once

#include <random>
#include <string>
#include <vector>

namespace rc::testing {

// `cycles` lines, each with 0–2 tokens (about half the lines empty).
inline std::string randomScript(std::mt19937& rng, const std::vector<std::string>& tokens, int cycles) {
  std::string out;
  std::uniform_int_distribution<int> count(-2, 2), pick(0, static_cast<int>(tokens.size()) - 1);
  for (int c = 0; c < cycles; ++c) {
    for (int k = 0, n = count(rng); k < n; ++k) out += (k ? " " : "") + tokens[static_cast<std::size_t>(pick(rng))];
    out += "\n";
  }
  return out;
}

}  // namespace rc::testing
