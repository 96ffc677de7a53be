// `robochart diagram PATH... [--element NAME] -o DIR`: one SVG per state machine, operation,
// controller and module of the project (or of the named element), laid out with Graphviz.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/commands.h"
#include "diagram/diagram.h"
#include "sema/driver.h"
#include "sema/suggest.h"

namespace rc::cli {

namespace {

namespace fs = std::filesystem;

struct DiagramOptions {
  std::vector<std::string> paths;
  std::string element;
  std::string output;
  bool noWarnings = false;
};

int fail(const std::string& message, int status) {
  fmt::print(stderr, "robochart diagram: error: {}\n", message);
  return status;
}

std::string simpleName(const std::string& qn) {
  size_t p = qn.rfind("::");
  return p == std::string::npos ? qn : qn.substr(p + 2);
}

// The elements named `name`: by qualified name, else by simple name (every one of that name).
std::vector<diagram::Element> select(const std::vector<diagram::Element>& all, const std::string& name) {
  std::vector<diagram::Element> out;
  for (const auto& e : all)
    if (e.qualifiedName == name) out.push_back(e);
  if (out.empty())
    for (const auto& e : all)
      if (simpleName(e.qualifiedName) == name) out.push_back(e);
  return out;
}

int runDiagram(const DiagramOptions& opt) {
  auto project = sema::checkPaths(opt.paths);
  if (!project->ioErrors.empty()) {
    for (const auto& e : project->ioErrors) fmt::print(stderr, "robochart: error: {}\n", e);
    return kExitUsage;
  }
  const auto& diags = project->diags;
  const bool color = isatty(fileno(stderr));
  for (const auto& d : diags.all())
    if (d.severity == Severity::Error || !opt.noWarnings) std::fputs(renderText(project->sources, d, color).c_str(), stderr);
  if (diags.hasErrors()) {
    fmt::print(stderr, "cannot draw: the model has {}\n", renderSummary(diags.errorCount(), diags.warningCount()));
    return kExitModelErrors;
  }

  auto elements = diagram::listElements(project->model);
  if (!opt.element.empty()) {
    auto chosen = select(elements, opt.element);
    if (chosen.empty()) {
      std::vector<std::string> names;
      for (const auto& e : elements) {
        names.push_back(e.qualifiedName);
        names.push_back(simpleName(e.qualifiedName));
      }
      std::string hint = sema::closest(opt.element, names);
      return fail(fmt::format("no state machine, operation, controller or module named '{}'{}", opt.element,
                              hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)),
                  kExitUsage);
    }
    elements = std::move(chosen);
  }

  std::error_code ec;
  fs::path dir(opt.output);
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    return fail(fmt::format("cannot write to the output folder '{}'{}", opt.output, ec ? ": " + ec.message() : ""),
                kExitUsage);
  }
  size_t written = 0, tooLarge = 0;
  for (const auto& e : elements) {
    diagram::Graph graph = diagram::buildGraph(project->model, e);
    diagram::Layout layout = diagram::layoutGraph(graph);
    if (layout.tooLarge) {
      // The other elements are still drawn; the exit status says that one is missing.
      fmt::print(stderr, "robochart diagram: error: {}: {}; not drawn\n", e.qualifiedName, layout.error);
      ++tooLarge;
      continue;
    }
    if (!layout.error.empty()) return fail(e.qualifiedName + ": " + layout.error, kExitUsage);
    std::string svg = diagram::renderSvg(graph, layout);
    fs::path file = dir / e.fileName;
    std::ofstream out(file, std::ios::binary);
    out << svg;
    out.close();
    if (!out) return fail(fmt::format("cannot write '{}' in the output folder '{}'", file.string(), opt.output), kExitUsage);
    fmt::print("{}\n", file.string());
    ++written;
  }
  fmt::print(stderr, "drew {} diagram{} in {}{}\n", written, written == 1 ? "" : "s", opt.output,
             tooLarge ? fmt::format("; {} too large to draw", tooLarge) : "");
  return tooLarge ? kExitModelErrors : kExitOk;
}

}  // namespace

void addDiagramCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<DiagramOptions>();
  CLI::App* cmd = app.add_subcommand(
      "diagram", "Draw one SVG per state machine, operation, controller and module (or of --element)");
  cmd->add_option("paths", opt->paths, "model files (.rct) and folders")->required();
  cmd->add_option("--element", opt->element, "only this state machine, operation, controller or module");
  cmd->add_option("-o,--output", opt->output, "folder for the SVG files (created if missing)")->required();
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print the model's warnings");
  cmd->callback([opt, &run] { run = [opt] { return runDiagram(*opt); }; });
}

}  // namespace rc::cli
