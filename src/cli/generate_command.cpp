// `robochart generate PATH... --module NAME -o DIR [--types native|exact] [--platform DIR]
// [--set NAME=VALUE] [--seq-capacity N] [--no-warnings] [--force]`: a self-contained CMake project with the C++ code of one module
// (docs/generate.md). Generated files are rewritten; the user's platform files are written once.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/verify_project.h"
#include "verify/target.h"
#include "codegen/codegen.h"

namespace rc::cli {

namespace {

struct GenerateCommandOptions {
  std::vector<std::string> paths;
  std::string module;
  std::string output;
  std::string types = "native";
  std::string platform;
  std::vector<std::string> sets;
  std::size_t seqCapacity = 16;
  bool noWarnings = false;
  bool force = false;
};

int fail(const std::string& message, int status) {
  fmt::print(stderr, "robochart generate: error: {}\n", message);
  return status;
}

int runGenerate(const GenerateCommandOptions& opt) {
  std::string error;
  auto sets = parseSetPairs(opt.sets, error);
  if (!sets) return fail(error, kExitUsage);
  std::vector<std::string> projectPaths;
  auto project = loadProjectForChecking(opt.paths, false, opt.noWarnings, nullptr, opt.module, &projectPaths);
  if (!project) return kExitUsage;
  const ast::Decl* module = resolveTarget(project->model, opt.module, error);
  if (!module) return fail(error, kExitUsage);

  codegen::GenerateOptions options;
  options.types = opt.types == "exact" ? codegen::TypeMode::Exact : codegen::TypeMode::Native;
  options.sets = *sets;
  options.seqCapacity = opt.seqCapacity;
  options.roots = rootFolders(projectPaths);
  for (const auto& path : projectPaths)  // the trace header names the project (conform reads it)
    options.projectPaths.push_back(std::filesystem::absolute(path).lexically_normal().string());
  if (!opt.platform.empty()) options.platformDir = std::filesystem::absolute(opt.platform).lexically_normal().string();
  codegen::GeneratedProject generated;
  DiagnosticEngine diags;
  const bool ok = codegen::generateModule(project->model, *module, options, generated, diags);
  diags.sort(project->sources);
  const bool color = isatty(fileno(stderr));
  for (const auto& d : diags.all())
    if (d.severity == Severity::Error || !opt.noWarnings) std::fputs(renderText(project->sources, d, color).c_str(), stderr);
  if (!ok) {
    fmt::print(stderr, "generate failed: {}\n", renderSummary(diags.errorCount(), diags.warningCount()));
    return kExitModelErrors;
  }
  std::vector<std::string> written, kept, errors;
  codegen::WriteOptions writeOptions;
  writeOptions.force = opt.force;
  codegen::writeProject(generated, opt.output, writeOptions, written, kept, errors);
  for (const auto& e : errors) fmt::print(stderr, "robochart generate: error: {}\n", e);
  if (!errors.empty()) return kExitUsage;
  fmt::print(stderr, "generated {} in {}: {} file{} written, {} unchanged, {} user file{} kept\n",
             generated.programName, opt.output, written.size(), written.size() == 1 ? "" : "s",
             generated.files.size() - written.size() - kept.size(), kept.size(), kept.size() == 1 ? "" : "s");
  if (!kept.empty())
    fmt::print(stderr, "  (after a model change, compare them with {}/generated/skeleton/)\n", opt.output);
  return kExitOk;
}

}  // namespace

void addGenerateCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<GenerateCommandOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate a C++ project (CMake) for a module");
  cmd->add_option("paths", opt->paths, "model files and folders")->required();
  cmd->add_option("--module", opt->module, "the module (qualified name or a unique suffix)")->required();
  cmd->add_option("-o,--output", opt->output, "folder of the generated project")->required();
  cmd->add_option("--types", opt->types, "native (C++ types) or exact (the checker's bounded types)")
      ->check(CLI::IsMember({"native", "exact"}));
  cmd->add_option("--platform", opt->platform, "folder of the user's platform code (default DIR/platform)");
  cmd->add_option("--set", opt->sets, "NAME=VALUE: a constant (Stm::c=2) or a type bound");
  cmd->add_option("--seq-capacity", opt->seqCapacity,
                  "native types: the most elements a sequence or set holds (default 16); more is reported at run time")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 20));
  cmd->add_flag("--no-warnings", opt->noWarnings, "do not print the model's warnings");
  cmd->add_flag("--force", opt->force, "write into a folder holding files generate did not write, overwriting them");
  cmd->callback([opt, &run] { run = [opt] { return runGenerate(*opt); }; });
}

}  // namespace rc::cli
