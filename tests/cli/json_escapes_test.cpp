// Everything robochart writes as JSON escapes what a terminal or a viewer would act on (C1
// controls, DEL, bidirectional marks, embeddings, overrides and isolates) as \uXXXX, whichever
// command wrote it: a report piped to a terminal must not reorder the text around it.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"
#include "common/json_text.h"

namespace {

using namespace rc::testing;

// The raw UTF-8 of each character that must never reach JSON output unescaped, with its escape.
const std::vector<std::pair<std::string, std::string>> kUnsafe = {
    {"\x7f", "\\u007f"},         {"\xc2\x85", "\\u0085"},     {"\xc2\x9b", "\\u009b"},
    {"\xd8\x9c", "\\u061c"},     {"\xe2\x80\x8e", "\\u200e"}, {"\xe2\x80\x8f", "\\u200f"},
    {"\xe2\x80\xaa", "\\u202a"}, {"\xe2\x80\xae", "\\u202e"}, {"\xe2\x81\xa6", "\\u2066"},
    {"\xe2\x81\xa9", "\\u2069"}};

// DEL is left out of model text that must lex (the lexer takes DEL for binary garbage).
std::string allUnsafe(bool withDel = true) {
  std::string s;
  for (const auto& [raw, escape] : kUnsafe)
    if (withDel || raw != "\x7f") s += raw;
  return s;
}

// No raw unsafe character in `out`, every escape present, and `out` still parses as JSON.
void expectEscapedJson(const std::string& what, const std::string& out, bool withDel = true) {
  for (const auto& [raw, escape] : kUnsafe) {
    if (!withDel && raw == "\x7f") continue;
    EXPECT_EQ(out.find(raw), std::string::npos) << what << ": raw " << escape << " in\n" << out;
    EXPECT_NE(out.find(escape), std::string::npos) << what << ": no " << escape << " in\n" << out;
  }
  EXPECT_FALSE(nlohmann::json::parse(out, nullptr, false).is_discarded()) << what << ": not JSON:\n" << out;
}

TEST(JsonEscapes, TheWriterEscapesUnsafeCharactersAndKeepsTheRest) {
  nlohmann::json j = {{"k" + allUnsafe(), "a\x01" + allUnsafe() + "\xc3\xa9\xe2\x80\xa6\xf0\x9f\xa4\x96 \xff"}};
  const std::string out = rc::jsonText(j);
  expectEscapedJson("jsonText", out);
  EXPECT_NE(out.find("\\u0001"), std::string::npos) << out;
  // Printable non-ASCII (é, …, a 4-byte emoji) stays as it is; a byte that is not UTF-8 is U+FFFD.
  EXPECT_NE(out.find("\xc3\xa9\xe2\x80\xa6\xf0\x9f\xa4\x96 \xef\xbf\xbd"), std::string::npos) << out;
  auto back = nlohmann::json::parse(out);
  EXPECT_EQ(back.begin().key(), "k" + allUnsafe());
  EXPECT_EQ(rc::jsonText(nlohmann::json::parse("{\"a\":[1,2]}"), 2), "{\n  \"a\": [\n    1,\n    2\n  ]\n}");
}

// A model whose string holds every unsafe character, and a trace whose event does too.
struct UnsafeProject {
  TempProject p{Files{{"m.rct", "stm S {\n  var s : string = \"x" + allUnsafe() +
                                    "\"\n  initial i\n  state A { }\n  transition t { from i to A }\n}\n"},
                      {"m.assertions", "assertion a : S is deadlock-free\n"},
                      {"trace.txt", "nope" + allUnsafe() + "\n"},
                      {"bad/garbage.rct", "stm T { $" + allUnsafe(false) + " }\n"}}};
};

TEST(JsonEscapes, VerifyCounterExampleValuesAreEscaped) {
  UnsafeProject u;
  auto r = runStdout("verify --format json " + (u.p.dir / "m.rct").string() + " " + (u.p.dir / "m.assertions").string());
  EXPECT_EQ(r.status, 1) << r.output;
  expectEscapedJson("verify", r.output);
}

TEST(JsonEscapes, CheckDiagnosticTextIsEscaped) {
  UnsafeProject u;
  auto r = runStdout("check --format json " + (u.p.dir / "bad").string());
  EXPECT_EQ(r.status, 1) << r.output;
  expectEscapedJson("check", r.output, false);
}

TEST(JsonEscapes, ConformRejectedEventAndConfigurationAreEscaped) {
  UnsafeProject u;
  auto r = runStdout("conform --format json " + (u.p.dir / "m.rct").string() + " --target S --trace " +
                     (u.p.dir / "trace.txt").string());
  EXPECT_EQ(r.status, 1) << r.output;
  expectEscapedJson("conform", r.output);
}

TEST(JsonEscapes, FailureObjectsAreEscaped) {
  UnsafeProject u;
  // A missing path quoted in the failure object's "error".
  auto r = runStdout("verify --format json '" + (u.p.dir / ("missing" + allUnsafe())).string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  expectEscapedJson("verify failure", r.output);
}

}  // namespace
