// Every `.rct` and `.assertions` file of the corpus (outside csp-gen/) parses with zero errors.
// The robochart-fail models are included: their faults are semantic, not syntactic.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "corpus/corpus_files.h"
#include "syntax/parser.h"

namespace {

class CorpusParse : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(CorpusParse, ParsesWithoutErrors) {
  std::ifstream in(GetParam(), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  rc::SourceManager sm;
  rc::DiagnosticEngine diags;
  rc::FileId id = sm.addBuffer(GetParam().string(), text.str());
  auto file = rc::parseFile(sm, id, diags);
  std::string errors;
  for (const auto& d : diags.all())
    if (d.severity == rc::Severity::Error) errors += rc::renderText(sm, d);
  EXPECT_EQ(diags.errorCount(), 0u) << errors;
  ASSERT_TRUE(file);
  EXPECT_EQ(file->isAssertions, GetParam().extension() == ".assertions");
}

std::vector<std::filesystem::path> files() { return rc::testing::corpusFiles({".rct", ".assertions"}); }

std::string testName(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string rel = std::filesystem::relative(info.param, rc::testing::corpusDir()).string();
  std::string out;
  for (char c : rel) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out + "_" + std::to_string(info.index);
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusParse, ::testing::ValuesIn(files()), testName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CorpusParse);

TEST(CorpusParseSummary, CorpusIsPresent) {
  if (!rc::testing::haveCorpus()) GTEST_SKIP() << "corpus not found at " << rc::testing::corpusDir();
  EXPECT_GT(files().size(), 200u);
}

}  // namespace
