// The lexer: token kinds, exact ranges, keywords, escapes, assertion-only tokens, raw csp mode,
// and the LEX… diagnostics.
#include <gtest/gtest.h>

#include "syntax/lexer.h"

namespace {

using rc::TokenKind;
using TK = rc::TokenKind;

std::vector<rc::Token> lexTokens(std::string_view text, bool assertions = false,
                                 std::vector<rc::Diagnostic>* diags = nullptr) {
  rc::LexResult r = rc::lex(text, 0, rc::LexOptions{assertions});
  if (diags) *diags = r.diagnostics;
  else EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().message;
  return r.tokens;
}

std::vector<TK> kinds(std::string_view text, bool assertions = false) {
  std::vector<TK> out;
  for (const auto& t : lexTokens(text, assertions)) out.push_back(t.kind);
  return out;
}

TEST(Lexer, EmptyInputGivesOnlyEof) {
  auto toks = lexTokens("");
  ASSERT_EQ(toks.size(), 1u);
  EXPECT_EQ(toks[0].kind, TK::Eof);
}

TEST(Lexer, KeywordsAndIdentifiersWithRanges) {
  std::string_view src = "stm  Foo { state s0 }";
  auto toks = lexTokens(src);
  ASSERT_EQ(toks.size(), 7u);
  EXPECT_EQ(toks[0].kind, TK::KwStm);
  EXPECT_EQ(toks[1].kind, TK::Ident);
  EXPECT_EQ(toks[1].begin, 5u);
  EXPECT_EQ(toks[1].end, 8u);
  EXPECT_EQ(toks[1].text(src), "Foo");
  EXPECT_EQ(toks[2].kind, TK::LBrace);
  EXPECT_EQ(toks[3].kind, TK::KwState);
  EXPECT_EQ(toks[4].text(src), "s0");
  EXPECT_EQ(toks[5].kind, TK::RBrace);
  EXPECT_EQ(toks[6].kind, TK::Eof);
}

TEST(Lexer, EveryReservedWordIsAKeyword) {
  for (std::string_view w : {"action", "sinceEntry", "exists1", "_async", "_broadcast", "postcondition",
                             "transpose", "probabilistic", "terminates", "the", "mult", "cat"})
    EXPECT_NE(rc::keywordKind(w), TK::Ident) << w;
  for (std::string_view w : {"Action", "states", "sinceentry", "exists2", "x", "set", "value", "timed"})
    EXPECT_EQ(rc::keywordKind(w), TK::Ident) << w;
  EXPECT_EQ(rc::keywordKind("sinceEntry"), TK::KwSinceEntry);
  EXPECT_EQ(rc::keywordKind("_async"), TK::KwAsync);
}

TEST(Lexer, CaretEscapesAKeyword) {
  std::string_view src = "^state ^P a ^ b";
  auto toks = lexTokens(src);
  ASSERT_EQ(toks.size(), 6u);
  EXPECT_EQ(toks[0].kind, TK::Ident);
  EXPECT_TRUE(toks[0].escaped());
  EXPECT_EQ(toks[0].text(src), "^state");
  EXPECT_TRUE(toks[1].escaped());
  EXPECT_FALSE(toks[2].escaped());
  EXPECT_EQ(toks[3].kind, TK::Caret);  // `^` followed by a space is the concatenation operator
}

TEST(Lexer, MultiCharacterTokens) {
  EXPECT_EQ(kinds(":: ::* (| |) [| |] <{ /\\ \\/ => -> <-> == != <= >="),
            (std::vector<TK>{TK::ColonColon, TK::ColonColonStar, TK::LParenBar, TK::BarRParen,
                             TK::LBrackBar, TK::BarRBrack, TK::LtLBrace, TK::And, TK::Or, TK::Implies,
                             TK::Arrow, TK::Relation, TK::EqEq, TK::NotEq, TK::LtEq, TK::GtEq, TK::Eof}));
  EXPECT_EQ(kinds("a::b::*"), (std::vector<TK>{TK::Ident, TK::ColonColon, TK::Ident, TK::ColonColonStar, TK::Eof}));
}

TEST(Lexer, SetAndSeqIncludeTheParenthesis) {
  std::string_view src = "Set(nat) Seq (x) Set";
  auto toks = lexTokens(src);
  EXPECT_EQ(toks[0].kind, TK::SetParen);
  EXPECT_EQ(toks[0].text(src), "Set(");
  EXPECT_EQ(toks[3].kind, TK::Ident);  // `Seq (` with a space is a name and a parenthesis
  EXPECT_EQ(toks[4].kind, TK::LParen);
  EXPECT_EQ(toks[7].kind, TK::Ident);
}

TEST(Lexer, NumbersAndStrings) {
  std::string_view src = "12 3.25 1. .5 \"a\\\"b\" 'c'";
  auto toks = lexTokens(src);
  EXPECT_EQ(toks[0].kind, TK::IntLit);
  EXPECT_EQ(toks[1].kind, TK::RealLit);
  EXPECT_EQ(toks[1].text(src), "3.25");
  EXPECT_EQ(toks[2].kind, TK::IntLit);  // `1.` is 1 then '.'
  EXPECT_EQ(toks[3].kind, TK::Dot);
  EXPECT_EQ(toks[4].kind, TK::Dot);  // `.5` is '.' then 5
  EXPECT_EQ(toks[5].kind, TK::IntLit);
  EXPECT_EQ(toks[6].kind, TK::StringLit);
  EXPECT_EQ(toks[6].text(src), "\"a\\\"b\"");
  EXPECT_EQ(toks[7].kind, TK::StringLit);
}

TEST(Lexer, CommentsAreSkipped) {
  EXPECT_EQ(kinds("a // x y\n b /* c \n d */ e /* /* */ f"),
            (std::vector<TK>{TK::Ident, TK::Ident, TK::Ident, TK::Ident, TK::Eof}));
}

TEST(Lexer, AssertionCompoundsOnlyInAssertionFiles) {
  EXPECT_EQ(kinds("deadlock-free", false), (std::vector<TK>{TK::Ident, TK::Minus, TK::Ident, TK::Eof}));
  EXPECT_EQ(kinds("deadlock-free divergence-free timelock-free tick-tock model traces model "
                  "failures model failures divergences model tick-tock",
                  true),
            (std::vector<TK>{TK::DeadlockFree, TK::DivergenceFree, TK::TimelockFree, TK::TickTockModel,
                             TK::TracesModel, TK::FailuresModel, TK::FailuresDivergencesModel,
                             TK::TickTock, TK::Eof}));
  // Two spaces are not the model phrase; a longer word is not a compound.
  EXPECT_EQ(kinds("traces  model deadlock-freedom", true),
            (std::vector<TK>{TK::Ident, TK::Ident, TK::Ident, TK::Minus, TK::Ident, TK::Eof}));
}

TEST(Lexer, CspBlockIsRawText) {
  std::string_view src = "csp S csp-begin P = a -> STOP [T= Q |~| R & ' csp-end x";
  auto toks = lexTokens(src, true);
  ASSERT_EQ(toks.size(), 7u);
  EXPECT_EQ(toks[2].kind, TK::CspBegin);
  EXPECT_EQ(toks[3].kind, TK::RawText);
  EXPECT_EQ(toks[3].text(src), " P = a -> STOP [T= Q |~| R & ' ");
  EXPECT_EQ(toks[3].begin, src.find("csp-begin") + 9);
  EXPECT_EQ(toks[4].kind, TK::CspEnd);
  EXPECT_EQ(toks[5].kind, TK::Ident);
}

TEST(Lexer, UnterminatedCspBlock) {
  std::vector<rc::Diagnostic> d;
  auto toks = lexTokens("csp S csp-begin P = STOP", true, &d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, "LEX6");
  EXPECT_EQ(toks[3].kind, TK::RawText);
}

TEST(Lexer, UnknownCharacter) {
  std::vector<rc::Diagnostic> d;
  auto toks = lexTokens("a $ b", false, &d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, "LEX1");
  EXPECT_EQ(d[0].range.begin, 2u);
  EXPECT_EQ(d[0].range.end, 3u);
  EXPECT_NE(d[0].message.find("'$'"), std::string::npos);
  EXPECT_EQ(toks[1].kind, TK::Garbage);
  EXPECT_EQ(toks[2].kind, TK::Ident);
}

TEST(Lexer, UnterminatedStringStopsAtLineEnd) {
  std::vector<rc::Diagnostic> d;
  auto toks = lexTokens("x = \"abc\ny", false, &d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, "LEX2");
  EXPECT_EQ(d[0].range.begin, 4u);
  EXPECT_EQ(d[0].range.end, 8u);
  EXPECT_EQ(toks[3].kind, TK::Ident);  // lexing goes on on the next line
}

TEST(Lexer, UnterminatedBlockComment) {
  std::vector<rc::Diagnostic> d;
  lexTokens("a /* never closed", false, &d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, "LEX3");
  EXPECT_EQ(d[0].range.begin, 2u);
}

TEST(Lexer, MalformedNumbers) {
  std::vector<rc::Diagnostic> d;
  lexTokens("12abc 1e5", false, &d);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].code, "LEX4");
  EXPECT_EQ(d[0].range.end, 5u);
  EXPECT_NE(d[1].message.find("exponent"), std::string::npos);
}

TEST(Lexer, GarbageRunIsReportedOnce) {
  std::string src = "a ";
  src += std::string("\x01\x02\xff\xfe \x00\x00\x80", 9);
  src += " b";
  std::vector<rc::Diagnostic> d;
  auto toks = lexTokens(src, false, &d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, "LEX5");
  EXPECT_EQ(d[0].range.begin, 2u);
  EXPECT_EQ(d[0].range.end, 11u);
  EXPECT_EQ(toks.size(), 4u);  // a, garbage, b, eof
}

TEST(Lexer, ValidUtf8OutsideStringsIsUnknownCharacter) {
  std::vector<rc::Diagnostic> d;
  lexTokens("x \xc3\xa9 y \"\xc3\xa9\" // \xff\n", false, &d);
  ASSERT_EQ(d.size(), 1u);  // strings and comments may hold any bytes
  EXPECT_EQ(d[0].code, "LEX1");
  EXPECT_EQ(d[0].range.end - d[0].range.begin, 2u);
}

}  // namespace
