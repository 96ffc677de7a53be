// Assertions for the well-formedness rule tests: a diagnostic with an exact code, severity,
// message fragment and line; or no error at all.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "sema/test_util.h"

namespace rc::test {

inline ::testing::AssertionResult hasRule(const sema::Project& p, const std::string& code,
                                          Severity severity, const std::string& fragment,
                                          uint32_t line) {
  for (const auto& d : p.diags.all()) {
    if (d.code != code || d.severity != severity) continue;
    if (d.message.find(fragment) == std::string::npos) continue;
    if (!d.range.valid() || p.sources.lineCol(d.range.file, d.range.begin).line != line) continue;
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "no " << (severity == Severity::Error ? "error" : "warning") << " [" << code
         << "] containing \"" << fragment << "\" on line " << line << "; got:\n"
         << allDiags(p);
}

inline ::testing::AssertionResult ruleError(const sema::Project& p, const std::string& code,
                                            const std::string& fragment, uint32_t line) {
  return hasRule(p, code, Severity::Error, fragment, line);
}
inline ::testing::AssertionResult ruleWarning(const sema::Project& p, const std::string& code,
                                              const std::string& fragment, uint32_t line) {
  return hasRule(p, code, Severity::Warning, fragment, line);
}

// No error at all, and no diagnostic with `code` (when given).
inline ::testing::AssertionResult clean(const sema::Project& p, const std::string& code = "") {
  bool bad = p.diags.errorCount() > 0;
  for (const auto& d : p.diags.all()) bad = bad || (!code.empty() && d.code == code);
  if (!bad) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected no errors" << (code.empty() ? "" : " and no [" + code + "]")
                                       << "; got:\n" << allDiags(p);
}

inline bool hasCode(const sema::Project& p, const std::string& code) {
  for (const auto& d : p.diags.all())
    if (d.code == code) return true;
  return false;
}

}  // namespace rc::test
