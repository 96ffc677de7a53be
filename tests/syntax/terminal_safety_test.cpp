// Terminal safety (issue 18): what a terminal would interpret is printed escaped in diagnostics,
// and a UTF-8 byte-order mark at the start of a file is not a character of the model.
#include <gtest/gtest.h>

#include "syntax/diagnostics.h"
#include "syntax/lexer.h"
#include "syntax/source.h"

namespace {

TEST(TerminalSafety, ControlCharactersAreEscaped) {
  EXPECT_EQ(rc::terminalSafe("a\x1b[31mb"), "a\\x1b[31mb");
  EXPECT_EQ(rc::terminalSafe(std::string("x\0y", 3)), "x\\x00y");
  EXPECT_EQ(rc::terminalSafe("del\x7f"), "del\\x7f");
  EXPECT_EQ(rc::terminalSafe("tab\tand\nline"), "tab\tand\nline");
  EXPECT_EQ(rc::terminalSafe("csi \xc2\x9b"), "csi \\u009b");                     // C1
  EXPECT_EQ(rc::terminalSafe("rlo \xe2\x80\xae!"), "rlo \\u202e!");               // U+202E
  EXPECT_EQ(rc::terminalSafe("lre \xe2\x80\xaa fsi \xe2\x81\xa8"), "lre \\u202a fsi \\u2068");
  EXPECT_EQ(rc::terminalSafe("pdi \xe2\x81\xa9"), "pdi \\u2069");
  EXPECT_EQ(rc::terminalSafe("bad \xff\xc3"), "bad \\xff\\xc3");                  // not UTF-8
  // The invisible direction marks: left-to-right, right-to-left, Arabic letter mark.
  EXPECT_EQ(rc::terminalSafe("lrm\xe2\x80\x8e rlm\xe2\x80\x8f alm\xd8\x9c"), "lrm\\u200e rlm\\u200f alm\\u061c");
}

TEST(TerminalSafety, OrdinaryTextIsKept) {
  EXPECT_EQ(rc::terminalSafe("état … ✓ 日本 \xf0\x9f\x98\x80"), "état … ✓ 日本 \xf0\x9f\x98\x80");
  EXPECT_EQ(rc::terminalSafe("em\xe2\x80\x94" "dash \xe2\x80\xa9"), "em\xe2\x80\x94" "dash \xe2\x80\xa9");
}

TEST(TerminalSafety, RenderedDiagnosticEscapesMessageAndExcerpt) {
  rc::SourceManager sm;
  rc::FileId f = sm.addBuffer("m\x1b.rct", "x \xe2\x80\xae y\n");
  rc::Diagnostic d{rc::Severity::Error, "T1", "found '\xe2\x80\xae' \x1b[2J", {f, 6, 7}, {}};
  std::string out = rc::renderText(sm, d);
  EXPECT_EQ(out.find('\x1b'), std::string::npos) << out;
  EXPECT_EQ(out.find("\xe2\x80\xae"), std::string::npos) << out;
  EXPECT_NE(out.find("m\\x1b.rct:1:7: error[T1]: found '\\u202e' \\x1b[2J"), std::string::npos) << out;
  // The caret stays under `y`, past the escape's six characters.
  EXPECT_NE(out.find("  x \\u202e y\n  " + std::string(9, ' ') + "^\n"), std::string::npos) << out;
}

TEST(TerminalSafety, ByteOrderMarkIsSkipped) {
  rc::LexResult r = rc::lex("\xef\xbb\xbfstm S { }", 0, rc::LexOptions{});
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().message;
  ASSERT_GE(r.tokens.size(), 2u);
  EXPECT_EQ(r.tokens[0].kind, rc::TokenKind::KwStm);
  EXPECT_EQ(r.tokens[0].begin, 3u);
  // Elsewhere it is still a character that starts no token.
  rc::LexResult mid = rc::lex("stm \xef\xbb\xbfS { }", 0, rc::LexOptions{});
  EXPECT_EQ(mid.diagnostics.size(), 1u);
}

}  // namespace
