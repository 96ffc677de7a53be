// Test support: random input scripts from a list of possible tokens (fixed seed).
#pragma once

#include <random>
#include <string>
#include <vector>

namespace rc::testing {

// `cycles` lines, each with 0–2 tokens (three lines in five empty); `dense`: 1–3 tokens on every
// line, so that a model waiting for an input with a deadline (often in cycle 0) gets it in time
// more often and its runs go deeper.
inline std::string randomScript(std::mt19937& rng, const std::vector<std::string>& tokens, int cycles, bool dense = false) {
  std::string out;
  std::uniform_int_distribution<int> count(dense ? 1 : -2, dense ? 3 : 2), pick(0, static_cast<int>(tokens.size()) - 1);
  for (int c = 0; c < cycles; ++c) {
    for (int k = 0, n = count(rng); k < n; ++k) out += (k ? " " : "") + tokens[static_cast<std::size_t>(pick(rng))];
    out += "\n";
  }
  return out;
}

}  // namespace rc::testing
