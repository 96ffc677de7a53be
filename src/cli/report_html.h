// The HTML page of `robochart report` (docs/report.md): one self-contained file — inline SVG,
// our own CSS and a few lines of script, nothing fetched — from plain data gathered by
// report_command.cpp (diagrams, diagnostics, verify's results, the generated code's summary).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/report_simulation.h"

#include "diagram/diagram.h"
#include "verify/result.h"

namespace rc::cli {

struct ReportDiagram {
  std::string qualifiedName;  // "Pkg::Stm"
  std::string kind;           // "stm", "operation", "controller", "module"
  diagram::Graph graph;       // ids of its states and transitions (for highlighting)
  std::string svg;            // as `robochart diagram` writes it
  std::string error;          // Graphviz could not lay it out (no svg)
};

struct ReportCodeSummary {
  std::string module;       // qualified name
  std::string programName;  // the executable the generated CMake project builds
  std::vector<std::pair<std::string, std::size_t>> files;  // path, lines
  std::string error;        // why it could not be generated
};

struct ReportProject {
  std::string label;                     // the paths it was read from
  std::vector<std::string> diagnostics;  // rendered as `check` prints them (no colour)
  std::size_t errors = 0, warnings = 0;
  std::size_t ioErrors = 0;              // files or folders that could not be read (also in errors)
  std::vector<ReportDiagram> diagrams;
  bool verified = false;                 // false when the model has errors
  std::vector<verify::AssertionResult> results;
  std::vector<std::string> verifyWarnings;
  std::vector<ReportCodeSummary> code;
  std::optional<ReportSimulation> simulation;  // with --scenario
};

std::string renderReportHtml(const std::vector<ReportProject>& projects);

}  // namespace rc::cli
