// print → parse round trip over the whole corpus: every `.rct` and `.assertions` file (outside
// csp-gen/) that parses without errors prints to text that parses without errors to an equal
// tree (same dumpAst), and printing that tree again gives the same text.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "corpus/corpus_files.h"
#include "syntax/ast_dump.h"
#include "syntax/parser.h"
#include "syntax/printer.h"

namespace {

using rc::testing::corpusFiles;

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Parsed {
  rc::SourceManager sm;
  rc::DiagnosticEngine diags;
  std::unique_ptr<rc::ast::File> file;

  std::string errors() const {
    std::string out;
    for (const auto& d : diags.all())
      if (d.severity == rc::Severity::Error) out += rc::renderText(sm, d);
    return out;
  }
};

std::unique_ptr<Parsed> parseAs(const std::string& path, std::string text) {
  auto p = std::make_unique<Parsed>();
  rc::FileId id = p->sm.addBuffer(path, std::move(text));
  p->file = rc::parseFile(p->sm, id, p->diags);
  return p;
}

// The first line where two texts differ, for readable failures.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    bool ea = !std::getline(sa, la), eb = !std::getline(sb, lb);
    if (ea && eb) return "(no difference)";
    if (ea != eb || la != lb)
      return "line " + std::to_string(line) + ":\n  - " + (ea ? "<end>" : la) + "\n  + " + (eb ? "<end>" : lb);
  }
}

TEST(CorpusRoundTrip, PrintParseEqualAndIdempotent) {
  auto files = corpusFiles({".rct", ".assertions"});
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << RC_CORPUS_DIR;
  size_t checked = 0, skippedWithErrors = 0;
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    auto original = parseAs(path.string(), readFile(path));
    if (original->diags.hasErrors() || !original->file) {
      // Files that do not parse (syntax-error tests) are the parser tests' business.
      ++skippedWithErrors;
      std::printf("[ round trip ] skipped (syntax errors): %s\n", path.string().c_str());
      continue;
    }
    ++checked;
    const std::string printed = rc::printFile(*original->file);
    auto again = parseAs(path.string(), printed);
    ASSERT_FALSE(again->diags.hasErrors()) << "the printed text does not parse:\n"
                                           << again->errors() << "\nprinted:\n"
                                           << printed;
    ASSERT_TRUE(again->file);
    const std::string before = rc::dumpAst(*original->file), after = rc::dumpAst(*again->file);
    EXPECT_EQ(before, after) << "the tree changed; first difference in the dumps at "
                             << firstDifference(before, after);
    const std::string reprinted = rc::printFile(*again->file);
    EXPECT_EQ(printed, reprinted) << "printing is not idempotent; first difference at "
                                  << firstDifference(printed, reprinted);
  }
  std::printf("[ round trip ] %zu files checked, %zu skipped because they have syntax errors\n", checked,
              skippedWithErrors);
  // The corpus is meant to parse entirely (EXPECTED-FAILURES.tsv lists no syntax errors); allow a
  // few parser gaps but not a round trip that silently checks nothing.
  EXPECT_GE(checked * 10, files.size() * 9);
}

}  // namespace
