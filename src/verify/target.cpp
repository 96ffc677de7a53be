#include "verify/target.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace rc::verify {

bool isBehaviouralElement(const ast::Decl& decl) {
  switch (decl.kind) {
    case ast::ItemKind::StateMachine:
    case ast::ItemKind::Operation:
    case ast::ItemKind::Controller:
    case ast::ItemKind::Module:
    case ast::ItemKind::Reference: return true;
    default: return false;
  }
}

namespace {

bool endsWithSegment(const std::string& qualified, const std::string& suffix) {
  if (qualified == suffix) return true;
  if (qualified.size() <= suffix.size() + 2) return false;
  return qualified.compare(qualified.size() - suffix.size(), suffix.size(), suffix) == 0 &&
         qualified.compare(qualified.size() - suffix.size() - 2, 2, "::") == 0;
}

}  // namespace

const ast::Decl* resolveTarget(const sema::Model& model, const std::string& name, std::string& error) {
  std::vector<std::pair<std::string, const ast::Decl*>> exact, bySuffix, all;
  for (const auto& [decl, qualified] : model.qualifiedName) {
    if (!isBehaviouralElement(*decl)) continue;
    auto fileIt = model.fileOf.find(decl);
    if (fileIt != model.fileOf.end() && model.isBuiltin(fileIt->second)) continue;
    all.emplace_back(qualified, decl);
    if (qualified == name) exact.emplace_back(qualified, decl);
    else if (endsWithSegment(qualified, name)) bySuffix.emplace_back(qualified, decl);
  }
  if (exact.size() == 1) return exact.front().second;
  auto& found = exact.empty() ? bySuffix : exact;
  if (found.size() == 1) return found.front().second;
  auto listOf = [](std::vector<std::pair<std::string, const ast::Decl*>> items) {
    std::vector<std::string> names;
    for (const auto& item : items) names.push_back(item.first);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return fmt::format("{}", fmt::join(names, ", "));
  };
  if (found.empty()) {
    error = all.empty() ? fmt::format("no state machine, operation, controller or module is named '{}' "
                                      "(the project has none)", name)
                        : fmt::format("no state machine, operation, controller or module is named '{}'; "
                                      "the project has: {}", name, listOf(all));
    return nullptr;
  }
  error = fmt::format("'{}' is ambiguous: it names {}; write the qualified name", name, listOf(found));
  return nullptr;
}

}  // namespace rc::verify
