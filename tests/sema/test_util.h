// Helpers shared by the sema tests (resolution, type checking, well-formedness rules).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sema/driver.h"
#include "syntax/diagnostics.h"

namespace rc::test {

// Runs the whole front end on in-memory files {path, text}; the extension picks the grammar.
inline std::unique_ptr<sema::Project> checkText(
    const std::vector<std::pair<std::string, std::string>>& files) {
  return sema::checkBuffers(files);
}

// One `.rct` file named "test.rct".
inline std::unique_ptr<sema::Project> checkText(const std::string& rct) {
  return sema::checkBuffers({{"test.rct", rct}});
}

// Is there a diagnostic with this code whose message contains `messagePart`?
inline bool hasDiag(const sema::Project& p, const std::string& code,
                    const std::string& messagePart = "") {
  for (const auto& d : p.diags.all())
    if (d.code == code && d.message.find(messagePart) != std::string::npos) return true;
  return false;
}

// The first diagnostic with this code, or null.
inline const Diagnostic* findDiag(const sema::Project& p, const std::string& code) {
  for (const auto& d : p.diags.all())
    if (d.code == code) return &d;
  return nullptr;
}

// Number of error diagnostics.
inline size_t errorCount(const sema::Project& p) { return p.diags.errorCount(); }

// Every diagnostic rendered as text, for failure messages: EXPECT_…() << allDiags(*p).
inline std::string allDiags(const sema::Project& p) {
  std::string out;
  for (const auto& d : p.diags.all()) out += renderText(p.sources, d) + "\n";
  return out;
}

// "line:col" of the start of a diagnostic's range.
inline std::string where(const sema::Project& p, const Diagnostic& d) {
  if (!d.range.valid()) return "?";
  LineCol lc = p.sources.lineCol(d.range.file, d.range.begin);
  return std::to_string(lc.line) + ":" + std::to_string(lc.column);
}

}  // namespace rc::test
