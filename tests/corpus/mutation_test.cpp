// Mutation testing of the whole front end: thousands of variants of real corpus files (tokens
// deleted, duplicated, swapped; truncation; stray bytes) must each end in diagnostics — no crash,
// no hang, no sanitizer report — and every diagnostic must point inside its file.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>

#include "corpus/corpus_files.h"
#include "sema/driver.h"

namespace {

using rc::testing::corpusFiles;

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A deliberately naive tokenizer (independent of the project's lexer): runs of identifier
// characters, runs of blanks, and single other characters.
std::vector<std::string> roughTokens(const std::string& text) {
  std::vector<std::string> out;
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)); };
  size_t i = 0;
  while (i < text.size()) {
    size_t j = i + 1;
    if (word(text[i]))
      while (j < text.size() && word(text[j])) ++j;
    else if (blank(text[i]))
      while (j < text.size() && blank(text[j])) ++j;
    out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string mutate(const std::string& text, std::mt19937& rng) {
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  std::vector<std::string> toks = roughTokens(text);
  if (toks.empty()) return "garbage";
  switch (pick(6)) {
    case 0: toks.erase(toks.begin() + pick(toks.size())); break;  // delete
    case 1: { size_t k = pick(toks.size()); toks.insert(toks.begin() + k, toks[k]); break; }  // duplicate
    case 2: std::swap(toks[pick(toks.size())], toks[pick(toks.size())]); break;  // swap
    case 3: { std::string s = text.substr(0, pick(text.size() + 1)); return s; }  // truncate
    case 4: { std::string s = text; s.insert(pick(s.size() + 1), 1, static_cast<char>(pick(256))); return s; }
    default: {  // several token edits at once
      for (int n = 0; n < 4 && !toks.empty(); ++n) toks.erase(toks.begin() + pick(toks.size()));
      break;
    }
  }
  std::string out;
  for (auto& t : toks) out += t;
  return out;
}

TEST(Mutation, CorpusVariantsNeverCrashOrHang) {
  auto files = corpusFiles({".rct", ".assertions"});
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << RC_CORPUS_DIR << "; skipping";
  std::vector<std::pair<std::string, std::string>> sources;
  for (auto& f : files) sources.emplace_back(f.filename().string(), readFile(f));
  std::mt19937 rng(20261213);
  const int variants = 3000;
  double slowest = 0;
  for (int v = 0; v < variants; ++v) {
    const auto& [name, text] = sources[v % sources.size()];
    std::string mutated = mutate(text, rng);
    auto start = std::chrono::steady_clock::now();
    auto project = rc::sema::checkBuffers({{name, mutated}});
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    slowest = std::max(slowest, secs);
    ASSERT_LT(secs, 10.0) << "variant " << v << " of " << name << " took too long";
    for (const auto& d : project->diags.all()) {
      if (!d.range.valid()) continue;
      ASSERT_LE(d.range.begin, d.range.end) << name << " variant " << v << ": " << d.message;
      ASSERT_LE(d.range.end, project->sources.text(d.range.file).size()) << name << " variant " << v;
    }
  }
  std::printf("%d variants, slowest %.3f s\n", variants, slowest);
}

}  // namespace
