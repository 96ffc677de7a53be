// C++ code generation for a RoboChart module (issue 6, decisions.md §8): from a checked model
// and a module, the files of a self-contained CMake project — the runtime headers, the
// generated classes (Module, RoboticPlatform, controllers, state machines, operations, event
// channels), a main program with the Sense → Execute → Actuate cycle and a scripted platform,
// and a skeleton of the user's platform code (written once, never overwritten).
//
// The generator reads the structure the semantics engine compiles (semantics/system_build.h),
// so the generated code follows the same machine definitions, event bindings and visible
// names as `verify` and `animate`. What it cannot translate is a diagnostic, never a crash.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sema/model.h"
#include "syntax/diagnostics.h"

namespace rc::codegen {

enum class TypeMode { Native, Exact };

struct GenerateOptions {
  TypeMode types = TypeMode::Native;
  // `--set NAME=VALUE` (decisions.md §4, level 5): constants and bounds.
  std::vector<std::pair<std::string, std::string>> sets;
  // Project folders searched for instantiations.csp.
  std::vector<std::string> roots;
  // The project's files and folders as the trace header names them (absolute paths), so that
  // `robochart conform` finds the model from the trace alone; empty: the header names none.
  std::vector<std::string> projectPaths;
  // Where the user's platform code lives; empty: `platform/` inside the project. A path
  // relative to the output folder or absolute.
  std::string platformDir;
  // Native mode: the capacity of every sequence, set and function override table (`--seq-capacity`);
  // a run that needs more stops with a report. Exact mode uses the checker's bounds instead.
  std::size_t seqCapacity = 16;
};

struct GeneratedFile {
  std::string path;        // relative to the output folder (or absolute for --platform)
  std::string text;
  bool writeOnce = false;  // the user's files: written only when absent
};

struct GeneratedProject {
  std::string programName;  // the executable the CMake project builds
  std::vector<GeneratedFile> files;
};

// Generates the project for `module` (a ModuleDecl). False when an error was reported in
// `diags` (file:line:col of the construct that is not supported).
bool generateModule(const sema::Model& model, const ast::Decl& module, const GenerateOptions& options,
                    GeneratedProject& out, DiagnosticEngine& diags);

struct WriteOptions {
  // Write into a folder that holds files generate did not write, overwriting them.
  bool force = false;
};

// Writes the project under `dir` (created as needed): generated files are rewritten, files
// marked writeOnce are left alone when they exist. Refuses `/`, the home folder, a folder of
// files generate did not write (no manifest) and any file that is not its own or lies behind a
// symbolic link, unless `options.force` (links never). Messages (one per problem) in `errors`;
// `written` / `kept` list what happened to each file.
bool writeProject(const GeneratedProject& project, const std::string& dir, const WriteOptions& options,
                  std::vector<std::string>& written, std::vector<std::string>& kept, std::vector<std::string>& errors);
// The same with the default options.
inline bool writeProject(const GeneratedProject& project, const std::string& dir, std::vector<std::string>& written,
                         std::vector<std::string>& kept, std::vector<std::string>& errors) {
  return writeProject(project, dir, WriteOptions{}, written, kept, errors);
}

}  // namespace rc::codegen
