// Assertions side by side (verify.md "Threads"): with several assertions and several threads,
// each thread takes the next assertion and checks it alone on one thread. Separate checks share
// nothing they write (each builds its own system from the read-only project), so they scale
// with the cores, where one check on several threads shares its visited set between cores
// (docs/check-library.md "Threads"). Results, warnings and exit status are those of checking
// the assertions one after the other.
#pragma once

#include <string>
#include <vector>

#include "verify/assertions.h"
#include "verify/checks.h"
#include "verify/result.h"

namespace rc::cli {

// The results of `entries` in their order; `warnings` gets each assertion's instantiation and
// build warnings, in the order of the assertions. `threads` ≥ 2 workers; `settings.threads` is
// used by none (each check runs on its own thread); a Ctrl-C skips the assertions not begun.
std::vector<verify::AssertionResult> verifySideBySide(const sema::Project& project,
                                                      const std::vector<verify::AssertionEntry>& entries,
                                                      const verify::VerifySettings& settings, unsigned threads,
                                                      std::vector<std::string>& warnings);

}  // namespace rc::cli
