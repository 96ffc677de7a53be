// Assertions that need CSP processes (issue 4): `refines`, `equals`, `does not refine`,
// `is not equal to` between model elements and processes of csp blocks, and the unary forms on
// a csp-block process. One call checks one semantics (untimed or timed).
#pragma once

#include "cli/verify_assertions.h"
#include "cli/verify_checks.h"
#include "cli/verify_result.h"

namespace rc::cli {

// Does this assertion need the CSP process layer (a refinement form, or a subject that is a
// process of a csp block)?
bool needsProcesses(const sema::Model& model, const ast::AssertionDecl& assertion);

SemanticsResult verifyWithProcesses(const sema::Project& project, const AssertionEntry& entry,
                                    const VerifySettings& settings, bool timed);

}  // namespace rc::cli
