#include "verify/build.h"

#include <fmt/format.h>

#include <algorithm>

namespace rc::verify {

std::string diagnosticLine(const SourceManager& sources, const Diagnostic& d) {
  if (!d.range.valid() || d.range.file >= sources.fileCount()) return d.message;
  const LineCol at = sources.lineCol(d.range.file, d.range.begin);
  return fmt::format("{}:{}:{}: {}", sources.path(d.range.file), at.line, at.column, d.message);
}

std::vector<std::string> outOfBoundsWarnings(const SourceManager& sources, const semantics::ValueDomain& domain) {
  std::vector<std::string> out;
  for (const auto& note : domain.outOfBoundsNotes()) {
    Diagnostic d;
    d.range = note.where;
    d.message = note.what;
    out.push_back("warning: " + diagnosticLine(sources, d));
  }
  return out;
}

void collectOutOfBoundsWarnings(const SourceManager& sources, const std::vector<BuiltSystem>& built,
                                std::vector<std::string>& out) {
  for (const BuiltSystem& b : built)
    if (b.instantiation)
      for (auto& w : outOfBoundsWarnings(sources, b.instantiation->domain()))
        if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(std::move(w));
}

std::string withOutOfBoundsSummary(const std::string& message, const std::vector<std::string>& warnings) {
  if (warnings.empty()) return message;
  std::string first = warnings.front().substr(std::string_view("warning: ").size());
  std::string more = warnings.size() > 1 ? fmt::format(" (and {} more)", warnings.size() - 1) : std::string();
  const std::string summary = "warning: " + first + more;
  return message.empty() ? summary : message + "; " + summary;
}

namespace {

// Moves the diagnostics into `built`: warnings as lines, the first error as the error.
void collect(const SourceManager& sources, const DiagnosticEngine& diags, BuiltSystem& built) {
  for (const auto& d : diags.all()) {
    if (d.severity == Severity::Warning) built.warnings.push_back("warning: " + diagnosticLine(sources, d));
    else if (built.error.empty()) built.error = diagnosticLine(sources, d);
  }
}

}  // namespace

BuiltSystem buildElementSystem(const sema::Project& project, const BuildRequest& request) {
  BuiltSystem built;
  semantics::InstantiationRequest ir;
  ir.domain = request.domain;
  ir.timed = request.timed;
  ir.assertionsFile = request.assertionsFile;
  ir.with = request.with;
  ir.sets = request.sets;
  ir.roots = request.roots;
  DiagnosticEngine instDiags;
  built.instantiation = semantics::instantiate(project.model, ir, instDiags);
  collect(project.sources, instDiags, built);
  if (!built.instantiation) {
    if (built.error.empty()) built.error = "the finite instantiation failed";
    return built;
  }
  // An instantiation problem that still left a usable instantiation (e.g. one bad --set) is
  // an error all the same: the verdict would not be about the values the user asked for.
  if (!built.error.empty()) return built;
  semantics::SystemOptions options;
  options.timed = request.timed;
  options.observedClock = request.observedClock;
  options.visibleStates = request.visibleStates;
  options.replay = request.replay;
  options.chaseLocalSteps = request.chaseLocalSteps;
  DiagnosticEngine buildDiags;
  built.system = semantics::buildSystem(project.model, *request.element, *built.instantiation, options, buildDiags);
  collect(project.sources, buildDiags, built);
  if (!built.system && built.error.empty()) built.error = "the semantics of this element could not be built";
  if (built.system) built.error.clear();
  return built;
}

}  // namespace rc::verify
