// verify's results as JUnit XML (`verify --format junit`), the format CI servers read: one
// <testsuite> per project and assertions file, one <testcase> per assertion and semantics, a
// <failure> carrying the counter-example, an <error> for a check that could not decide, a
// <skipped> for an unsupported form (docs/verify.md).
#pragma once

#include <string>
#include <vector>

#include "verify/result.h"

namespace rc::cli {

struct JUnitProject {
  std::string label;  // the project's name; empty when the command line is one project
  std::vector<verify::AssertionResult> results;
};

std::string renderJUnitReport(const std::vector<JUnitProject>& projects, double seconds);

}  // namespace rc::cli
