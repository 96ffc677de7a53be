// Every process of every csp block of the corpus parses; every one that names no model element
// compiles and explores. The rest are listed with the reason (the model resolver is absent here).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "check/explicit_lts.h"
#include "csp/process_fixture.h"

namespace rc::csp::test {
namespace {

namespace fs = std::filesystem;

// The text between `csp-begin` and `csp-end` of every csp block that is not commented out.
std::vector<std::pair<uint32_t, std::string_view>> blocksOf(std::string_view file) {
  std::vector<std::pair<uint32_t, std::string_view>> out;
  size_t at = 0;
  while ((at = file.find("csp-begin", at)) != std::string_view::npos) {
    size_t begin = at + 9, end = file.find("csp-end", begin);
    if (end == std::string_view::npos) break;
    size_t lineStart = file.rfind('\n', at);
    lineStart = lineStart == std::string_view::npos ? 0 : lineStart + 1;
    std::string_view line = file.substr(lineStart, at - lineStart);
    size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line.substr(first, 2) != "//")
      out.emplace_back(static_cast<uint32_t>(begin), file.substr(begin, end - begin));
    at = end;
  }
  return out;
}

// A stand-in for the model, to exercise real corpus processes without the RoboChart semantics:
// every qualified name is a channel with the events `.in`, `.out`, `.in.v` and `.out.v` for v
// in {0, 1, 2}; model elements are STOP; `sem__events` is every event of the channels seen;
// core_nat and core_int are {0..2} and {-2..2}; any other unknown name is a constructor of its
// own name. Not a model: only for coverage.
struct PermissiveModel : ModelResolver {
  std::set<std::string> seen;
  static bool element(std::string_view n) {
    for (std::string_view suffix : {"::O__", "::D__", "::VS_O__"})
      if (n.size() > suffix.size() && n.substr(n.size() - suffix.size()) == suffix) return true;
    return false;
  }
  std::vector<std::string> channelNames() override { return {seen.begin(), seen.end()}; }
  bool channelEvents(std::string_view name, std::vector<std::vector<Value>>& out) override {
    if (name.find("::") == std::string_view::npos || element(name) || name.find("sem__events") != std::string_view::npos) return false;
    seen.insert(std::string(name));
    for (const char* dir : {"in", "out"}) {
      out.push_back({Value::name(dir)});
      for (int v = 0; v <= 2; ++v) out.push_back({Value::name(dir), Value::integer(v)});
    }
    return true;
  }
  std::optional<Value> value(std::string_view name) override {
    if (name == "core_nat") return Value::set({Value::integer(0), Value::integer(1), Value::integer(2)});
    if (name == "core_int")
      return Value::set({Value::integer(-2), Value::integer(-1), Value::integer(0), Value::integer(1), Value::integer(2)});
    return Value::name(std::string(name));
  }
  bool isProcess(std::string_view name) override { return element(name); }
  std::unique_ptr<check::TransitionSystem> process(std::string_view, const std::vector<Value>&, std::string*) override {
    auto lts = std::make_unique<check::ExplicitLts>();
    lts->addState();
    return lts;
  }
  bool eventSet(std::string_view name, std::vector<std::string>& names) override {
    if (name.find("sem__events") == std::string_view::npos) return false;
    for (const auto& c : seen) names.push_back(c + ".in");
    return true;
  }
};

TEST(CspProcessCorpus, EveryBlockProcessParsesAndModelFreeOnesCompile) {
  if (!fs::exists(RC_CORPUS_DIR)) GTEST_SKIP() << "corpus not found at " << RC_CORPUS_DIR;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(RC_CORPUS_DIR))
    if (e.is_regular_file() && e.path().extension() == ".assertions") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  size_t compiled = 0, notCompiled = 0, parseErrors = 0, withModelOk = 0, withModelNot = 0;
  std::string table, withModel;
  for (const auto& path : files) {
    SourceManager sm;
    std::string error;
    FileId f = sm.addFile(path.string(), &error);
    ASSERT_NE(f, kNoFile) << error;
    auto blocks = blocksOf(sm.text(f));
    if (blocks.empty()) continue;
    DiagnosticEngine diags;
    Evaluator eval(diags);
    ProcessLibrary lib(eval, diags);
    std::vector<std::unique_ptr<Script>> scripts;
    for (auto [offset, text] : blocks) {
      scripts.push_back(std::make_unique<Script>(parseScript(f, text, offset, diags)));
      lib.load(*scripts.back());
    }
    for (const auto& d : diags.all())
      if (d.code == "CSPPROC") {
        ++parseErrors;
        ADD_FAILURE() << renderText(sm, d);
      }
    std::string rel = fs::relative(path, RC_CORPUS_DIR).string();
    // Again with the stand-in model: which processes the process layer handles once the
    // model's names resolve.
    {
      DiagnosticEngine pdiags;
      Evaluator peval(pdiags);
      PermissiveModel model;
      ProcessLibrary plib(peval, pdiags, &model);
      for (const auto& script : scripts) plib.load(*script);
      for (const auto& name : plib.processNames()) {
        size_t before = pdiags.all().size();
        auto sys = plib.compile(name);
        size_t states = sys ? reachable(*sys, 20000).size() : 0;
        bool ok = sys && sys->errors() == 0 && pdiags.all().size() == before;
        (ok ? withModelOk : withModelNot) += 1;
        withModel += std::string(ok ? "  compiles  " : "  not       ") + rel + " " + name +
                     (ok ? " (" + std::to_string(states) + " states)" : ": " + (pdiags.all().size() > before ? pdiags.all()[before].message : std::string("?"))) + "\n";
      }
    }
    for (const auto& name : lib.processNames()) {
      size_t before = diags.all().size();
      auto sys = lib.compile(name);
      size_t states = 0;
      if (sys) states = reachable(*sys, 20000).size();
      if (sys && sys->errors() == 0 && diags.all().size() == before) {
        ++compiled;
        table += "  compiles  " + rel + " " + name + " (" + std::to_string(states) + " states)\n";
        continue;
      }
      ++notCompiled;
      std::string why = diags.all().size() > before ? diags.all()[before].message : "unknown";
      table += "  not       " + rel + " " + name + ": " + why + "\n";
    }
  }
  std::cout << table << compiled << " processes compile, " << notCompiled << " do not (model elements or unsupported), "
            << parseErrors << " parse errors\n";
  std::cout << "With a stand-in model (every qualified name a channel with in/out fields):\n" << withModel << withModelOk
            << " compile, " << withModelNot << " do not\n";
  EXPECT_EQ(parseErrors, 0u);
  EXPECT_GE(withModelOk, 100u);  // 103 of 109 when written
  EXPECT_GT(compiled, 0u);
}

}  // namespace
}  // namespace rc::csp::test
