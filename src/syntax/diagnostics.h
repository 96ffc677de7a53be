// The diagnostics engine: every user-facing problem is a Diagnostic with a stable code, a range
// and optional notes pointing at related places. Rendering (text with caret, JSON) is separate.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "syntax/source.h"

namespace rc {

enum class Severity { Error, Warning };

struct DiagnosticNote {
  SourceRange range;  // may be invalid (a note about no particular place)
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;     // stable, e.g. "STM3", "L1", "P001" (parse), "LEX1"
  std::string message;  // one sentence, no trailing period needed
  SourceRange range;
  std::vector<DiagnosticNote> notes;
};

class DiagnosticEngine {
 public:
  Diagnostic& error(std::string code, SourceRange range, std::string message);
  Diagnostic& warning(std::string code, SourceRange range, std::string message);
  Diagnostic& report(Diagnostic d);

  const std::vector<Diagnostic>& all() const { return diags_; }
  size_t errorCount() const { return errors_; }
  size_t warningCount() const { return diags_.size() - errors_; }
  bool hasErrors() const { return errors_ > 0; }

  // Stable order for output: by file, then position, then insertion order.
  void sort(const SourceManager& sm);

 private:
  std::vector<Diagnostic> diags_;
  size_t errors_ = 0;
};

// Compiler-style text: "file:line:col: error[CODE]: message", the source line, a caret line
// under the range, then each note the same way; finally nothing (the summary is the caller's).
std::string renderText(const SourceManager& sm, const Diagnostic& d, bool color = false);

// `text` safe to print on a terminal: control characters (C0 but tab and line break, DEL, C1),
// the bidirectional marks, overrides and isolates (common/unsafe_characters.h) and bytes that are
// not UTF-8 are written as escapes (`\x1b`, `\u202e`); everything else is kept. renderText
// applies it to everything it prints that comes from a model or a path.
std::string terminalSafe(std::string_view text);
// "N errors, M warnings" style summary line.
std::string renderSummary(size_t errors, size_t warnings);
// The JSON object of decisions.md §2 (as a string, pretty-printed).
std::string renderJson(const SourceManager& sm, const std::vector<Diagnostic>& diags);

}  // namespace rc
