// The assertions `verify` runs, in file then source order: every `assertion` item of the
// selected `.assertions` files, and every `assert` line inside their csp blocks (named
// `BLOCK#N`, N counted from 1 within the block; decisions.md §6).
#pragma once

#include <string>
#include <vector>

#include "sema/model.h"

namespace rc::verify {

struct AssertionEntry {
  std::string name;
  const ast::File* file = nullptr;
  std::string path;  // as the project loaded it
  unsigned line = 0;
  const ast::AssertionDecl* assertion = nullptr;  // null for an assert line of a csp block
  const ast::CspBlock* block = nullptr;           // the block of a `BLOCK#N` entry
  std::string cspText;                             // that assert line (from `assert`), for messages
  SourceRange cspRange;                            // where cspText lies in the file
  bool cspTimed = false;                           // written inside a Timed(…) { … } section
};

// `onlyFiles` empty: every .assertions file of the project; else only the files whose
// canonical path is one of these.
std::vector<AssertionEntry> collectAssertions(const sema::Model& model, const std::vector<std::string>& onlyFiles);

}  // namespace rc::verify
