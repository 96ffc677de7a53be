// Every instantiations.csp of the corpus parses and its value definitions evaluate; the csp
// blocks of the .assertions files parse.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "csp/helpers.h"

namespace rc::csp::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpusFiles(const std::function<bool(const fs::path&)>& want) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(RC_CORPUS_DIR))
    if (e.is_regular_file() && want(e.path())) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Names that RoboTool's generated files define elsewhere (its CSP library and the model's own
// definitions): an instantiations.csp may use them without defining them.
bool definedOutside(const Loaded& l, const Diagnostic& d) {
  const std::string& m = d.message;
  if (m.size() < 17 || m.compare(m.size() - 16, 16, "' is not defined") != 0) return false;
  std::string name = m.substr(1, m.size() - 17);
  return !l.eval.defines(name);
}

TEST(CspCorpus, InstantiationsParseAndEvaluate) {
  if (!fs::exists(RC_CORPUS_DIR)) GTEST_SKIP() << "corpus not found at " << RC_CORPUS_DIR;
  auto files = corpusFiles([](const fs::path& p) { return p.filename() == "instantiations.csp"; });
  ASSERT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    Loaded l(slurp(path));
    for (const auto& d : l.diags.all()) ADD_FAILURE() << renderText(l.sm, d);
    size_t before = l.diags.all().size(), evaluated = 0, external = 0, circular = 0;
    for (const Decl& d : l.script.decls) {
      if (d.hasParams || (d.kind != Decl::Kind::Definition && d.kind != Decl::Kind::Nametype)) continue;
      EXPECT_NE(d.kind, Decl::Kind::UnparsedProcess);
      size_t n = l.diags.all().size();
      if (l.eval.value(d.name)) {
        ++evaluated;
        continue;
      }
      ASSERT_GT(l.diags.all().size(), n);
      const Diagnostic& diag = l.diags.all().back();
      if (definedOutside(l, diag)) ++external;
      // The laptop study's timed file defines core_nat through LSeq(core_nat, 2): a defect of the
      // file (FDR cannot load it either), reported as such; the user gives the bound with --set.
      else if (diag.message == "the definition of 'core_nat' depends on itself") ++circular;
      else ADD_FAILURE() << d.name << ": " << renderText(l.sm, diag);
    }
    EXPECT_GT(evaluated, 0u);
    std::cout << path.string() << ": " << evaluated << " evaluated, " << external
              << " need names defined outside the file, " << circular << " depend on a circular core_nat, "
              << l.diags.all().size() - before << " diagnostics\n";
  }
}

TEST(CspCorpus, NavigationSequenceFunctionsComputeByHand) {
  fs::path path = fs::path(RC_CORPUS_DIR) / "navigation-case-study/RoboChart/csp-gen/instantiations.csp";
  if (!fs::exists(path)) GTEST_SKIP() << "corpus file not found: " << path;
  Loaded l(slurp(path));
  auto call = [&](const std::string& text) {
    FileId f = l.sm.addBuffer("call", text);
    auto e = parseExpression(f, l.sm.text(f), 0, l.diags);
    if (!e) return std::string("<parse error>");
    auto v = l.eval.evaluate(*e);
    return v ? toString(*v) : std::string("<error>");
  };
  EXPECT_EQ(l.value("core_nat"), "{0, 1, 2}");
  EXPECT_EQ(l.value("core_int"), "{-2, -1, 0, 1, 2}");
  EXPECT_EQ(call("sequence_functions_rotateSeq(<1, 2, 3>, 1)"), "<3, 1, 2>");
  EXPECT_EQ(call("sequence_functions_rotateSeq(<1, 2, 3>, -1)"), "<2, 3, 1>");
  EXPECT_EQ(call("sequence_functions_minReal(<3, 1, 2>)"), "1");
  EXPECT_EQ(call("sequence_functions_maxReal(<3, 1, 2>)"), "3");
  EXPECT_EQ(call("sequence_functions_zipSeqs(<1, 2>, <3, 4>)"), "<(1, 3), (2, 4)>");
  EXPECT_EQ(call("sequence_functions_rangeStep(0, 5, 2)"), "<0, 2, 4>");
  EXPECT_EQ(call("sequence_functions_hasMaxReal(<>)"), "false");
  EXPECT_EQ(call("Plus(2, 1, core_nat)"), "2");
  EXPECT_EQ(call("sequence_functions_minReal(<>)"), "<error>");
  EXPECT_NE(l.diags.all().back().message.find("Empty string has no minimum"), std::string::npos);
}

// The text between `csp-begin` and `csp-end` of every csp block, with its offset in the file.
std::vector<std::pair<uint32_t, std::string_view>> cspBlocks(std::string_view file) {
  std::vector<std::pair<uint32_t, std::string_view>> out;
  size_t at = 0;
  while ((at = file.find("csp-begin", at)) != std::string_view::npos) {
    size_t begin = at + 9, end = file.find("csp-end", begin);
    if (end == std::string_view::npos) break;
    size_t lineStart = file.rfind('\n', at);
    lineStart = lineStart == std::string_view::npos ? 0 : lineStart + 1;
    std::string_view line = file.substr(lineStart, at - lineStart);
    size_t firstChar = line.find_first_not_of(" \t");
    if (firstChar != std::string_view::npos && line.substr(firstChar, 2) == "//") {  // commented out
      at = end;
      continue;
    }
    out.emplace_back(static_cast<uint32_t>(begin), file.substr(begin, end - begin));
    at = end;
  }
  return out;
}

TEST(CspCorpus, AssertionCspBlocksParse) {
  if (!fs::exists(RC_CORPUS_DIR)) GTEST_SKIP() << "corpus not found at " << RC_CORPUS_DIR;
  auto files = corpusFiles([](const fs::path& p) { return p.extension() == ".assertions"; });
  size_t blocks = 0, values = 0, processes = 0, failed = 0;
  for (const auto& path : files) {
    SourceManager sm;
    std::string error;
    FileId f = sm.addFile(path.string(), &error);
    ASSERT_NE(f, kNoFile) << error;
    for (auto [offset, text] : cspBlocks(sm.text(f))) {
      ++blocks;
      DiagnosticEngine diags;
      Script s = parseScript(f, text, offset, diags);
      if (diags.hasErrors()) {
        ++failed;
        for (const auto& d : diags.all()) std::cout << renderText(sm, d) << "\n";
      }
      for (const Decl& d : s.decls) {
        values += d.kind == Decl::Kind::Definition || d.kind == Decl::Kind::Nametype;
        processes += d.kind == Decl::Kind::UnparsedProcess;
      }
    }
  }
  std::cout << blocks << " csp blocks: " << values << " value definitions, " << processes
            << " process definitions, " << failed << " blocks with errors\n";
  EXPECT_GT(blocks, 0u);
  EXPECT_EQ(failed, 0u);
}

TEST(CspCorpus, ChemicalDetectorBlockDeclarationsEvaluate) {
  fs::path path = fs::path(RC_CORPUS_DIR) /
                  "robochart-tests/AutonomousChemicalDetector/AutonomousChemicalDetector.assertions";
  if (!fs::exists(path)) GTEST_SKIP() << "corpus file not found: " << path;
  SourceManager sm;
  std::string error;
  FileId f = sm.addFile(path.string(), &error);
  ASSERT_NE(f, kNoFile) << error;
  DiagnosticEngine diags;
  Evaluator eval(diags);
  std::vector<Script> scripts;
  for (auto [offset, text] : cspBlocks(sm.text(f))) scripts.push_back(parseScript(f, text, offset, diags));
  for (const auto& s : scripts) eval.load(s);
  ASSERT_FALSE(diags.hasErrors());
  auto goreq = eval.call("AutonomousChemicalDetector_Chemical_goreq", {Value::integer(2), Value::integer(1)});
  ASSERT_TRUE(goreq);
  EXPECT_EQ(toString(*goreq), "true");
  auto nat = eval.value("core_nat");
  ASSERT_TRUE(nat);
  EXPECT_EQ(toString(*nat), "{0, 1, 2}");
  // A model name the block uses but does not define is reported at its use, in the .assertions file.
  auto angle = eval.call("AutonomousChemicalDetector_Chemical_angle", {Value::integer(1)});
  EXPECT_FALSE(angle);
  ASSERT_TRUE(diags.hasErrors());
  const Diagnostic& d = diags.all().back();
  EXPECT_NE(d.message.find("is not defined"), std::string::npos);
  EXPECT_EQ(sm.path(d.range.file), path.string());
  EXPECT_GT(sm.lineCol(f, d.range.begin).line, 100u);
}

}  // namespace
}  // namespace rc::csp::test
