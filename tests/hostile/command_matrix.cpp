#include "hostile/command_matrix.h"

#include <fstream>

namespace rc::hostile {

namespace fs = std::filesystem;

namespace {

// The model files `format` is given: the case's .rct and .assertions files, or its one path.
std::vector<std::string> formatTargets(const HostileCase& c, const CaseFolders& f) {
  if (!c.path.empty()) return {c.path.front() == '/' ? c.path : (f.project / c.path).string()};
  std::vector<std::string> out;
  for (const auto& [name, text] : c.files) {
    const auto ext = fs::path(name).extension();
    if (ext == ".rct" || ext == ".assertions") out.push_back((f.project / name).string());
  }
  for (const auto& name : c.alsoFormat) out.push_back((f.project / name).string());
  return out;
}

}  // namespace

std::vector<Invocation> everyCommand(const HostileCase& c, const CaseFolders& f, const std::string& robochart) {
  fs::create_directories(f.inputs);
  fs::create_directories(f.outputs);
  const std::string trace = (f.inputs / "trace.txt").string();
  const std::string script = (f.inputs / "animate.txt").string();
  const std::string scenario = (f.inputs / "scenario.json").string();
  std::ofstream(trace) << c.trace;
  std::ofstream(script) << c.animateScript;
  std::ofstream(scenario) << "{\"duration\": 5}\n";

  const std::string project = c.path.empty() ? f.project.string()
                              : c.path.front() == '/' ? c.path
                                                      : (f.project / c.path).string();
  auto out = [&](const std::string& name) { return (f.outputs / name).string(); };
  const std::vector<std::string> bounded = {"--max-states", "20000", "--max-memory", "1G", "--threads", "2"};

  std::vector<Invocation> runs;
  auto add = [&](std::string label, std::vector<std::string> args, bool json = false, std::string in = "") {
    Invocation inv;
    inv.label = std::move(label);
    inv.argv = {robochart};
    inv.argv.insert(inv.argv.end(), args.begin(), args.end());
    inv.json = json;
    inv.stdinPath = std::move(in);
    runs.push_back(std::move(inv));
  };
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& more) {
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };

  add("check", {"check", project});
  add("check --format json", {"check", "--format", "json", project}, true);
  add("verify", with({"verify", project}, bounded));
  add("verify --format json", with({"verify", "--format", "json", project}, bounded), true);
  add("verify --format junit", with({"verify", "--format", "junit", project}, bounded));
  add("explore", {"explore", project, "--target", c.target, "--max-states", "20000", "--threads", "2"});
  add("explore --timed", {"explore", project, "--target", c.target, "--timed", "--max-states", "20000", "--threads", "2"});
  add("animate", {"animate", project, "--target", c.target}, false, script);
  add("generate", {"generate", project, "--module", c.module, "-o", out("generate")});
  add("generate --types exact", {"generate", project, "--module", c.module, "--types", "exact", "-o", out("generate-exact")});
  add("conform", {"conform", project, "--target", c.target, "--trace", trace, "--max-states", "20000"});
  add("conform --format json",
      {"conform", project, "--target", c.target, "--trace", trace, "--format", "json", "--max-states", "20000"}, true);
  add("simulate", {"simulate", project, "--scenario", scenario, "-o", out("simulate"), "--module", c.module});
  add("diagram", {"diagram", project, "-o", out("diagram")});
  add("report", {"report", project, "-o", out("report"), "--max-states", "20000"});
  for (const auto& file : formatTargets(c, f)) {
    add("format " + fs::path(file).filename().string(), {"format", file});
    runs.back().printsModelText = true;
  }
  return runs;
}

}  // namespace rc::hostile
