// The `assert` lines of csp blocks (FDR syntax, decisions.md §6): `assert [not] Spec [T= Impl`
// (also `[F=`, `[FD=`) and `assert [not] P :[property]` with the properties `deadlock free`,
// `divergence free`, `livelock free`, `deterministic`, each with an optional model suffix
// (`:[deadlock free [F]]`), and `assert P :[has trace]: <e1, …>`. Both sides are process
// expressions of the csp dialect, compiled in the context of the file's csp blocks; the block's
// timing chooses the semantics (`timed csp` timed, `untimed csp` untimed, unprefixed both).
#pragma once

#include <string>

#include "verify/assertions.h"
#include "verify/checks.h"
#include "verify/refinement.h"
#include "verify/result.h"

namespace rc::verify {

// An assert line read into a query, or why it cannot be (an `error` with file:line:col for
// bad syntax, `unsupported` for a form this tool does not check).
struct CspAssertQuery {
  bool ok = false;
  AssertionVerdict verdict = AssertionVerdict::Error;  // when !ok
  std::string message;                                  // when !ok
  ProcessQuery query;
};

CspAssertQuery readCspAssert(const SourceManager& sources, const AssertionEntry& entry);

// Checks a `BLOCK#N` entry (entry.block set, entry.assertion null).
AssertionResult verifyCspAssert(const sema::Project& project, const AssertionEntry& entry,
                                const VerifySettings& settings);

}  // namespace rc::verify
