#include "cli/verify_project.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "verify/target.h"
#include "sema/project.h"
#include "common/json_text.h"

namespace rc::cli {

nlohmann::ordered_json failureJson(const std::string& message) {
  return {{"diagnostics", nlohmann::ordered_json::array()}, {"errors", 0}, {"warnings", 0}, {"error", message}};
}

std::unique_ptr<sema::Project> loadProjectForChecking(const std::vector<std::string>& paths, bool json,
                                                      bool noWarnings, std::string* jsonOut,
                                                      const std::string& element, std::vector<std::string>* loaded) {
  std::vector<std::string> chosen = paths;
  if (auto split = sema::splitProjects(paths); split.size() > 1) {
    std::vector<const sema::ProjectPaths*> having;
    if (!element.empty())
      for (const auto& p : split) {
        auto probe = sema::checkPaths(p.paths);
        std::string ignored;
        if (probe->ioErrors.empty() && resolveTarget(probe->model, element, ignored)) having.push_back(&p);
      }
    if (having.size() != 1) {
      std::string names;
      for (const auto& p : split) names += "\n  " + p.label;
      std::string why = element.empty()         ? "name one of them"
                        : having.empty()        ? "none of them has '" + element + "'"
                                                : fmt::format("{} of them have '{}'; name one", having.size(), element);
      fmt::print(stderr, "robochart: error: the paths hold {} projects (folders with a .project file); {}:{}\n",
                 split.size(), why, names);
      if (json && !jsonOut)
        std::cout << jsonText(failureJson(fmt::format("the paths hold {} projects (folders with a .project file); {}",
                                                      split.size(), why)))
                  << "\n";
      return nullptr;
    }
    fmt::print(stderr, "robochart: '{}' is in project {}: loading that project only\n", element, having[0]->label);
    chosen = having[0]->paths;
  }
  if (loaded) *loaded = chosen;
  auto project = sema::checkPaths(chosen);
  if (!project->ioErrors.empty()) {
    for (const auto& e : project->ioErrors) fmt::print(stderr, "robochart: error: {}\n", e);
    if (json) {
      if (jsonOut) *jsonOut = jsonText(failureJson(project->ioErrors.front()));
      else std::cout << jsonText(failureJson(project->ioErrors.front())) << "\n";
    }
    return nullptr;
  }
  const auto& diags = project->diags;
  if (json && diags.hasErrors()) {
    std::vector<Diagnostic> shown;
    for (const auto& d : diags.all())
      if (!(noWarnings && d.severity == Severity::Warning)) shown.push_back(d);
    if (jsonOut)
      *jsonOut = renderJson(project->sources, shown);
    else
      std::cout << renderJson(project->sources, shown) << "\n";
    return nullptr;
  }
  // Warnings go to stderr in both formats, so that stdout stays one JSON object.
  const bool color = isatty(fileno(stderr));
  for (const auto& d : diags.all()) {
    if (noWarnings && d.severity == Severity::Warning) continue;
    std::fputs(renderText(project->sources, d, color).c_str(), stderr);
  }
  if (diags.hasErrors()) {
    fmt::print(stderr, "cannot verify: the model has {}\n", renderSummary(diags.errorCount(), diags.warningCount()));
    return nullptr;
  }
  return project;
}

std::vector<std::string> rootFolders(const std::vector<std::string>& paths) {
  std::vector<std::string> roots;
  for (const auto& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) roots.push_back(p);
  }
  return roots;
}

std::optional<std::vector<std::pair<std::string, std::string>>> parseSetPairs(
    const std::vector<std::string>& raw, std::string& error) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& item : raw) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = fmt::format("--set expects NAME=VALUE (e.g. core_nat={{0..3}} or Stm::c=2), got '{}'", item);
      return std::nullopt;
    }
    pairs.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return pairs;
}

std::optional<std::size_t> parseMemorySize(const std::string& text) {
  std::size_t pos = 0;
  while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) ++pos;
  if (pos == 0 || pos > 15) return std::nullopt;
  std::size_t value = std::stoull(text.substr(0, pos));
  std::string unit = text.substr(pos);
  for (auto& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() >= 2 && unit.substr(unit.size() - 2) == "IB") unit.resize(unit.size() - 2);
  else if (unit.size() >= 2 && unit.back() == 'B') unit.pop_back();
  else if (unit == "B") unit.clear();
  std::size_t factor = 1;
  if (unit == "K") factor = std::size_t{1} << 10;
  else if (unit == "M") factor = std::size_t{1} << 20;
  else if (unit == "G") factor = std::size_t{1} << 30;
  else if (unit == "T") factor = std::size_t{1} << 40;
  else if (!unit.empty()) return std::nullopt;
  if (value == 0) return std::nullopt;
  return value * factor;
}

}  // namespace rc::cli
