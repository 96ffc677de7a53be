#include "syntax/diagnostics.h"

#include <algorithm>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/json_text.h"
#include "common/unsafe_characters.h"

namespace rc {

Diagnostic& DiagnosticEngine::error(std::string code, SourceRange range, std::string message) {
  return report(Diagnostic{Severity::Error, std::move(code), std::move(message), range, {}});
}

Diagnostic& DiagnosticEngine::warning(std::string code, SourceRange range, std::string message) {
  return report(Diagnostic{Severity::Warning, std::move(code), std::move(message), range, {}});
}

Diagnostic& DiagnosticEngine::report(Diagnostic d) {
  if (d.severity == Severity::Error) ++errors_;
  diags_.push_back(std::move(d));
  return diags_.back();
}

void DiagnosticEngine::sort(const SourceManager& sm) {
  std::stable_sort(diags_.begin(), diags_.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    const std::string& pa = a.range.valid() ? sm.path(a.range.file) : std::string();
    const std::string& pb = b.range.valid() ? sm.path(b.range.file) : std::string();
    if (pa != pb) return pa < pb;
    return a.range.begin < b.range.begin;
  });
}

namespace {

const char* severityName(Severity s) { return s == Severity::Error ? "error" : "warning"; }

// The escape of the character (or byte) at the start of `s`, of `len` bytes; empty when it
// prints as it is. Which characters are escaped is common/unsafe_characters.h's to say.
std::string escapeOf(std::string_view s, size_t len) {
  unsigned char c = static_cast<unsigned char>(s[0]);
  if (len == 0) return fmt::format("\\x{:02x}", c);
  uint32_t cp = utf8CodePoint(s, len);
  if (!isUnsafeCodePoint(cp)) return "";
  return len == 1 ? fmt::format("\\x{:02x}", c) : fmt::format("\\u{:04x}", cp);
}

// Appends "path:line:col: " for a valid range.
std::string where(const SourceManager& sm, SourceRange r) {
  if (!r.valid()) return "";
  LineCol lc = sm.lineCol(r.file, r.begin);
  return fmt::format("{}:{}:{}: ", terminalSafe(sm.path(r.file)), lc.line, lc.column);
}

// The source line of the range start and a caret line under the part of the range on that line.
// Tabs in the source are kept in the caret line so the caret lines up in a terminal. What a
// terminal would interpret (control characters, bidirectional overrides, binary garbage) is shown
// escaped, and the caret line is widened to match.
std::string excerpt(const SourceManager& sm, SourceRange r) {
  if (!r.valid()) return "";
  LineCol lc = sm.lineCol(r.file, r.begin);
  std::string_view line = sm.lineText(r.file, lc.line);
  uint32_t col = lc.column - 1;
  std::string shown, caret;
  size_t i = 0;
  for (; i < line.size() && i < 400;) {
    size_t len = utf8SequenceLength(line.substr(i));
    std::string esc = escapeOf(line.substr(i), len);
    size_t step = len == 0 ? 1 : len;
    if (!esc.empty()) {
      shown += esc;
      if (i < col) caret.append(esc.size(), ' ');
    } else {
      shown.append(line.substr(i, step));
      for (size_t k = i; k < i + step && k < col; ++k) caret += line[k] == '\t' ? '\t' : ' ';
    }
    i += step;
  }
  if (i < line.size()) shown += "…";
  uint32_t len = r.end > r.begin ? r.end - r.begin : 1;
  uint32_t room = line.size() > col ? static_cast<uint32_t>(line.size()) - col : 1;
  len = std::max<uint32_t>(1, std::min({len, room, 200u}));
  caret += '^';
  caret.append(len - 1, '~');
  return fmt::format("  {}\n  {}\n", shown, caret);
}

}  // namespace

std::string terminalSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    size_t len = utf8SequenceLength(text.substr(i));
    std::string esc = escapeOf(text.substr(i), len);
    size_t step = len == 0 ? 1 : len;
    if (esc.empty()) out.append(text.substr(i, step));
    else out += esc;
    i += step;
  }
  return out;
}

std::string renderText(const SourceManager& sm, const Diagnostic& d, bool color) {
  const char* bold = color ? "\033[1m" : "";
  const char* reset = color ? "\033[0m" : "";
  const char* sev = color ? (d.severity == Severity::Error ? "\033[1;31m" : "\033[1;35m") : "";
  std::string out = fmt::format("{}{}{}{}[{}]:{} {}\n", bold, where(sm, d.range), sev,
                                severityName(d.severity), d.code, reset, terminalSafe(d.message));
  out += excerpt(sm, d.range);
  for (const auto& n : d.notes) {
    out += fmt::format("{}{}note:{} {}\n", where(sm, n.range), color ? "\033[1;36m" : "", reset,
                       terminalSafe(n.message));
    out += excerpt(sm, n.range);
  }
  return out;
}

std::string renderSummary(size_t errors, size_t warnings) {
  return fmt::format("{} error{}, {} warning{}", errors, errors == 1 ? "" : "s", warnings,
                     warnings == 1 ? "" : "s");
}

std::string renderJson(const SourceManager& sm, const std::vector<Diagnostic>& diags) {
  nlohmann::ordered_json out;
  out["diagnostics"] = nlohmann::ordered_json::array();
  size_t errors = 0, warnings = 0;
  for (const auto& d : diags) {
    nlohmann::ordered_json j;
    LineCol b{0, 0}, e{0, 0};
    if (d.range.valid()) {
      b = sm.lineCol(d.range.file, d.range.begin);
      e = sm.lineCol(d.range.file, d.range.end);
    }
    j["file"] = d.range.valid() ? sm.path(d.range.file) : "";
    j["line"] = b.line;
    j["column"] = b.column;
    j["end_line"] = e.line;
    j["end_column"] = e.column;
    j["severity"] = severityName(d.severity);
    j["code"] = d.code;
    j["message"] = d.message;
    j["notes"] = nlohmann::ordered_json::array();
    for (const auto& n : d.notes) {
      LineCol nl{0, 0};
      if (n.range.valid()) nl = sm.lineCol(n.range.file, n.range.begin);
      j["notes"].push_back({{"file", n.range.valid() ? sm.path(n.range.file) : ""},
                            {"line", nl.line},
                            {"column", nl.column},
                            {"message", n.message}});
    }
    (d.severity == Severity::Error ? errors : warnings)++;
    out["diagnostics"].push_back(std::move(j));
  }
  out["errors"] = errors;
  out["warnings"] = warnings;
  return jsonText(out, 2);
}

}  // namespace rc
