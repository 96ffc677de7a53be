// Tokens of `.rct` and `.assertions` files (language.md §1, §10).
//
// A token is a kind plus a byte range into the file's text; its spelling is a string_view into
// the source (no copy, no allocation per token).
#pragma once

#include <cstdint>
#include <string_view>

namespace rc {

// Reserved words of the .rct language (language.md §1). They are reserved in both grammars;
// `^word` always makes an identifier of them.
#define RC_KEYWORDS(X)                                                                          \
  X(Action, "action") X(As, "as") X(Cat, "cat") X(Clock, "clock") X(Condition, "condition")      \
  X(Connection, "connection") X(Const, "const") X(Controller, "controller") X(Cref, "cref")       \
  X(Datatype, "datatype") X(Diagram, "diagram") X(During, "during") X(Else, "else")              \
  X(End, "end") X(Entry, "entry") X(Enumeration, "enumeration") X(Event, "event")                \
  X(Exists, "exists") X(Exists1, "exists1") X(Exit, "exit") X(False, "false") X(Final, "final")  \
  X(Forall, "forall") X(From, "from") X(Function, "function") X(If, "if") X(Iff, "iff")          \
  X(Import, "import") X(In, "in") X(Initial, "initial") X(Interface, "interface")                \
  X(Inverse, "inverse") X(Is, "is") X(Junction, "junction") X(Lambda, "lambda") X(Let, "let")    \
  X(Matrix, "matrix") X(Module, "module") X(Mult, "mult") X(Not, "not") X(On, "on")              \
  X(Operation, "operation") X(Opref, "opref") X(Package, "package") X(Platform, "platform")      \
  X(Postcondition, "postcondition") X(Precondition, "precondition")                              \
  X(Probabilistic, "probabilistic") X(Probability, "probability") X(Provides, "provides")        \
  X(Record, "record") X(Requires, "requires") X(Result, "result") X(Robotic, "robotic")          \
  X(Rref, "rref") X(Send, "send") X(Since, "since") X(SinceEntry, "sinceEntry") X(Skip, "skip")  \
  X(Sref, "sref") X(State, "state") X(Stm, "stm") X(Terminates, "terminates") X(The, "the")      \
  X(Then, "then") X(To, "to") X(Transition, "transition") X(Transpose, "transpose")              \
  X(Trigger, "trigger") X(True, "true") X(Type, "type") X(Uses, "uses") X(Var, "var")            \
  X(Vector, "vector") X(Wait, "wait") X(Async, "_async") X(Broadcast, "_broadcast")

// Punctuation, longest spellings first within each family (the lexer munches maximally).
#define RC_PUNCTUATION(X)                                                                       \
  X(ColonColonStar, "::*") X(ColonColon, "::") X(Colon, ":") X(LParenBar, "(|")                  \
  X(BarRParen, "|)") X(LBrackBar, "[|") X(BarRBrack, "|]") X(LtLBrace, "<{") X(And, "/\\")       \
  X(Or, "\\/") X(Implies, "=>") X(Arrow, "->") X(Relation, "<->") X(EqEq, "==") X(NotEq, "!=")   \
  X(LtEq, "<=") X(GtEq, ">=") X(SetParen, "Set(") X(SeqParen, "Seq(") X(LParen, "(")             \
  X(RParen, ")") X(LBrack, "[") X(RBrack, "]") X(LBrace, "{") X(RBrace, "}") X(Lt, "<")          \
  X(Gt, ">") X(Eq, "=") X(Comma, ",") X(Semi, ";") X(Dot, ".") X(Bar, "|") X(Hash, "#")          \
  X(Question, "?") X(Bang, "!") X(At, "@") X(Plus, "+") X(Minus, "-") X(Star, "*")               \
  X(Slash, "/") X(Percent, "%") X(Caret, "^")

// Words that exist only in `.assertions` files and contain a hyphen or a space, so they are
// single tokens there (language.md §10). Every other assertion word ("refines", "set", …) is an
// ordinary identifier recognised by the parser in context.
#define RC_ASSERTION_TOKENS(X)                                                                  \
  X(DeadlockFree, "deadlock-free") X(DivergenceFree, "divergence-free")                          \
  X(TimelockFree, "timelock-free") X(TickTock, "tick-tock") X(CspBegin, "csp-begin")             \
  X(CspEnd, "csp-end") X(TracesModel, "traces model") X(FailuresModel, "failures model")        \
  X(FailuresDivergencesModel, "failures divergences model") X(TickTockModel, "tick-tock model")

enum class TokenKind : uint8_t {
  Eof,
  Ident,      // also `^word`: the Escaped flag is set and the spelling keeps the `^`
  IntLit,
  RealLit,
  StringLit,  // spelling includes the quotes
  RawText,    // the verbatim CSPM between `csp-begin` and `csp-end`
  Garbage,    // a run of characters that start no token (already reported by the lexer)
#define RC_TK_ENUM(name, spelling) Kw##name,
  RC_KEYWORDS(RC_TK_ENUM)
#undef RC_TK_ENUM
#define RC_TK_ENUM(name, spelling) name,
  RC_PUNCTUATION(RC_TK_ENUM)
  RC_ASSERTION_TOKENS(RC_TK_ENUM)
#undef RC_TK_ENUM
};

// Token flags.
inline constexpr uint8_t kTokEscaped = 1;  // identifier written `^name`

struct Token {
  TokenKind kind = TokenKind::Eof;
  uint8_t flags = 0;
  uint32_t begin = 0;  // byte offsets into the file text, [begin, end)
  uint32_t end = 0;

  bool is(TokenKind k) const { return kind == k; }
  bool escaped() const { return flags & kTokEscaped; }
  std::string_view text(std::string_view src) const { return src.substr(begin, end - begin); }
};

// The fixed spelling of a keyword or punctuation kind ("state", "::*"), or a description of a
// class of tokens ("identifier", "end of file").
std::string_view tokenKindSpelling(TokenKind k);
bool isKeyword(TokenKind k);

}  // namespace rc
