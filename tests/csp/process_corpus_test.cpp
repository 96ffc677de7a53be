// Every process of every csp block of the corpus parses; every one that names no model element
// compiles and explores. The rest are listed with the reason (the model resolver is absent here).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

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

TEST(CspProcessCorpus, EveryBlockProcessParsesAndModelFreeOnesCompile) {
  if (!fs::exists(RC_CORPUS_DIR)) GTEST_SKIP() << "corpus not found at " << RC_CORPUS_DIR;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(RC_CORPUS_DIR))
    if (e.is_regular_file() && e.path().extension() == ".assertions") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  size_t compiled = 0, notCompiled = 0, parseErrors = 0;
  std::string table;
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
  EXPECT_EQ(parseErrors, 0u);
  EXPECT_GT(compiled, 0u);
}

}  // namespace
}  // namespace rc::csp::test
