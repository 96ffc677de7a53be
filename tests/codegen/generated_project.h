// Test support: generate a module's project with the codegen library, build it with CMake
// (-Wall -Wextra -Werror) once per test binary run, and run it on a script.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "codegen/codegen.h"
#include "sema/driver.h"

namespace rc::testing {

struct Shell {
  int status = -1;
  std::string output;  // stdout and stderr
};

inline Shell shell(const std::string& command) {
  Shell r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return r;
}

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

// A recorded trace's events: its lines without the header's comment lines (`# …`).
inline std::vector<std::string> traceEvents(const std::string& text) {
  std::vector<std::string> out;
  for (std::string& line : lines(text))
    if (line.empty() || line[0] != '#') out.push_back(std::move(line));
  return out;
}

inline const ast::Decl* findModule(const sema::Model& model, const std::string& name) {
  for (const auto& f : model.files)
    for (const auto& item : f->items)
      if (const auto* d = ast::as<ast::ModuleDecl>(item.get()); d && d->name.text == name) return d;
  return nullptr;
}

// One generated and built project.
struct BuiltProject {
  std::unique_ptr<sema::Project> project;
  const ast::Decl* module = nullptr;
  std::vector<std::pair<std::string, std::string>> sets;
  std::filesystem::path dir;
  std::filesystem::path program;
  std::string error;  // why it is not usable (empty: ready)

  struct Run {
    int status = -1;
    std::vector<std::string> trace;
    std::string messages;  // the program's standard error
  };

  // Runs the program on `script` (one line per cycle) with extra options.
  Run run(const std::string& name, const std::string& script, const std::string& options = "") const {
    Run r;
    const auto scriptPath = dir / (name + ".script");
    const auto tracePath = dir / (name + ".trace");
    std::ofstream(scriptPath) << script;
    std::filesystem::remove(tracePath);
    Shell s = shell(program.string() + " --fast --script " + scriptPath.string() + " --trace " + tracePath.string() +
                    " " + options);
    r.status = s.status;
    r.messages = s.output;
    r.trace = traceEvents(readText(tracePath));
    return r;
  }
};

inline std::filesystem::path testRoot() {
  static const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("robochart-codegen-test-" + std::to_string(getpid()));
  return root;
}

// Removes the test folder when the test binary ends (kept with RC_KEEP_CODEGEN_TEST=1).
class RemoveTestRoot : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!std::getenv("RC_KEEP_CODEGEN_TEST")) {
      std::error_code ec;
      std::filesystem::remove_all(testRoot(), ec);
    }
  }
};
inline ::testing::Environment* const kRemoveTestRoot = ::testing::AddGlobalTestEnvironment(new RemoveTestRoot);

// Generates and builds `module` of the model folder once per test binary run.
// A model folder under the test root holding one file `name.rct` with `text` (written once).
inline std::string modelFolder(const std::string& name, const std::string& text) {
  auto dir = testRoot() / (name + "-model");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".rct")) << text;
  return dir.string();
}

// `variant`: extra compiler flags for the generated project (a second build of the same module).
inline const BuiltProject& builtModel(const std::string& folder, const std::string& module,
                                      const std::vector<std::pair<std::string, std::string>>& sets,
                                      bool exact = false, const std::string& variant = "") {
  static std::map<std::string, std::unique_ptr<BuiltProject>> cache;
  auto& slot = cache[folder + "/" + module + (exact ? "/exact" : "") + "/" + variant];
  if (slot) return *slot;
  slot = std::make_unique<BuiltProject>();
  BuiltProject& b = *slot;
  b.project = sema::checkPaths({folder});
  b.sets = sets;
  if (b.project->diags.hasErrors()) {
    b.error = "the example has errors";
    return b;
  }
  b.module = findModule(b.project->model, module);
  if (!b.module) {
    b.error = "no module " + module;
    return b;
  }
  codegen::GenerateOptions options;
  options.sets = sets;
  if (exact) options.types = codegen::TypeMode::Exact;
  options.roots = {folder};
  codegen::GeneratedProject generated;
  DiagnosticEngine diags;
  if (!codegen::generateModule(b.project->model, *b.module, options, generated, diags)) {
    b.error = "generation failed:";
    for (const auto& d : diags.all()) b.error += " " + d.message;
    return b;
  }
  b.dir = testRoot() / (std::filesystem::path(folder).filename().string() + "-" + module + (exact ? "-exact" : "") +
                        (variant.empty() ? "" : "-variant" + std::to_string(std::hash<std::string>{}(variant) % 100000)));
  std::vector<std::string> written, kept, errors;
  // The test's own work folder, kept between runs (and made before the manifest existed).
  if (!codegen::writeProject(generated, b.dir.string(), codegen::WriteOptions{.force = true}, written, kept, errors)) {
    b.error = "cannot write the project";
    return b;
  }
  // Debug: the fastest build; the warnings are what a user's strict build would see.
  Shell configure = shell("cmake -S " + b.dir.string() + " -B " + (b.dir / "build").string() +
                          " -DCMAKE_BUILD_TYPE=Debug \"-DCMAKE_CXX_FLAGS=-Wall -Wextra -Werror " + variant + "\"");
  if (configure.status != 0) {
    b.error = "cmake configure failed:\n" + configure.output;
    return b;
  }
  Shell build = shell("cmake --build " + (b.dir / "build").string() + " -j1");
  if (build.status != 0) {
    b.error = "the generated project does not build:\n" + build.output;
    return b;
  }
  b.program = b.dir / "build" / generated.programName;
  return b;
}

// The project's control loop with heap allocations counted while the module runs (Sense left
// out: tests/codegen/programs/heap_probe_main.cpp), on `script` for `cycles` cycles; its output line
// ("allocations: N in C cycles"), or why it could not run.
inline std::string heapProbe(const BuiltProject& b, const std::string& script, int cycles) {
  const auto probe = b.dir / "heap_probe";
  if (!std::filesystem::exists(probe)) {
    std::string sources;
    for (const auto& entry : std::filesystem::directory_iterator(b.dir / "platform"))
      if (entry.path().extension() == ".cpp") sources += " " + entry.path().string();
    Shell build = shell("c++ -std=c++17 -O1 -Wall -Wextra -Werror -I " + (b.dir / "runtime").string() + " -I " +
                        (b.dir / "generated").string() + " -I " + (b.dir / "platform").string() + " " +
                        std::string(RC_SOURCE_DIR) + "/tests/codegen/programs/heap_probe_main.cpp" + sources + " -o " +
                        probe.string());
    if (build.status != 0) return "the heap probe does not build:\n" + build.output;
  }
  const auto scriptPath = b.dir / "heap.script";
  std::ofstream(scriptPath) << script;
  Shell run = shell(probe.string() + " " + scriptPath.string() + " " + (b.dir / "heap.trace").string() + " " +
                    std::to_string(cycles));
  return run.output + (run.status == 0 ? "" : "(exit " + std::to_string(run.status) + ")");
}

// The same for a module of an example of this project (examples/NAME).
inline const BuiltProject& builtExample(const std::string& example, const std::string& module,
                                        const std::vector<std::pair<std::string, std::string>>& sets,
                                        bool exact = false, const std::string& variant = "") {
  return builtModel(std::string(RC_SOURCE_DIR) + "/examples/" + example, module, sets, exact, variant);
}

}  // namespace rc::testing
