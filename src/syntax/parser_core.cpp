// Token access, diagnostics, recovery helpers, names, and the public entry points.
#include <fmt/format.h>

#include "syntax/parser_internal.h"

namespace rc {
namespace detail {

Parser::Parser(const SourceManager& sm, FileId file, DiagnosticEngine& diags, ParseOptions options)
    : sm_(sm), file_(file), diags_(diags), options_(options), src_(sm.text(file)) {
  LexResult lexed = lex(src_, file_, LexOptions{options_.assertions});
  toks_ = std::move(lexed.tokens);
  lexDiags_ = std::move(lexed.diagnostics);
  // Garbage tokens were reported by the lexer; the parser never sees them, so one run of bad
  // bytes gives one diagnostic and no cascade of "expected …" errors. Every garbage run comes
  // with a lexer diagnostic, so a clean file (the common case) skips this pass.
  if (!lexDiags_.empty()) std::erase_if(toks_, [](const Token& t) { return t.kind == TK::Garbage; });
}

std::unique_ptr<ast::File> Parser::run() {
  auto file = std::make_unique<ast::File>();
  file->id = file_;
  file->isAssertions = options_.assertions;
  parseTopItems(*file);
  // Lexer diagnostics inside the raw text of PRISM items do not count: that text is not ours.
  size_t lexErrors = 0;
  for (auto& d : lexDiags_) {
    bool inRaw = false;
    for (auto [b, e] : rawRanges_) inRaw |= d.range.begin >= b && d.range.begin < e;
    if (inRaw) continue;
    if (lexErrors++ == kMaxErrors) {
      diags_.error(code::kTooManyErrors, d.range,
                   fmt::format("too many lexical errors ({}); the others are not shown", kMaxErrors));
      break;
    }
    diags_.report(std::move(d));
  }
  return file;
}

// ---------------------------------------------------------------------------------------------
// Tokens

const Token& Parser::advance() {
  const Token& t = peek();
  if (!stopped_ && pos_ < toks_.size() - 1) {
    prevEnd_ = t.end;
    ++pos_;
  }
  return t;
}

bool Parser::accept(TK k) {
  if (!at(k)) return false;
  advance();
  return true;
}

bool Parser::acceptWord(std::string_view w) {
  if (!atWord(w)) return false;
  advance();
  return true;
}

bool Parser::expect(TK k, const LazyText& what) {
  if (accept(k)) return true;
  expectedHere(what);
  return false;
}

bool Parser::expectWord(std::string_view w, const LazyText& what) {
  if (acceptWord(w)) return true;
  expectedHere(what);
  return false;
}

std::string Parser::describe(const Token& t) const {
  switch (t.kind) {
    case TK::Eof: return "end of file";
    case TK::Ident: return fmt::format("'{}'", text(t));
    case TK::IntLit:
    case TK::RealLit: return fmt::format("number '{}'", text(t));
    case TK::StringLit: return "a string literal";
    case TK::RawText: return "raw CSP text";
    case TK::Garbage: return "invalid characters";
    default:
      if (isKeyword(t.kind)) return fmt::format("keyword '{}'", text(t));
      return fmt::format("'{}'", tokenKindSpelling(t.kind));
  }
}

// ---------------------------------------------------------------------------------------------
// Diagnostics

Diagnostic* Parser::error(const char* c, SourceRange r, std::string msg) {
  if (panic_ || stopped_) return nullptr;
  panic_ = true;
  if (lastErrorToken_ == pos_) return nullptr;  // never two errors at one token
  lastErrorToken_ = pos_;
  if (++errorCount_ > kMaxErrors) {
    diags_.error(code::kTooManyErrors, r,
                 fmt::format("too many syntax errors ({}); the rest of the file was not checked",
                             kMaxErrors));
    stopped_ = true;
    return nullptr;
  }
  return &diags_.error(c, r, std::move(msg));
}

void Parser::expectedHere(const LazyText& what) {
  if (panic_ || stopped_) return;
  error(code::kExpected, rangeOf(peek()), fmt::format("expected {}, found {}", what.str(), describeCurrent()));
}

void Parser::warning(const char* c, SourceRange r, std::string msg) { diags_.warning(c, r, std::move(msg)); }

bool Parser::enter() {
  if (++depth_ <= kMaxNesting) return true;
  error(code::kTooDeep, rangeOf(peek()),
        fmt::format("nesting too deep (more than {} levels); split the expression or statement",
                    kMaxNesting));
  return false;
}

bool Parser::atMemberStart() const {
  switch (kind()) {
    case TK::KwVar: case TK::KwConst: case TK::KwEvent: case TK::KwBroadcast: case TK::KwClock:
    case TK::KwUses: case TK::KwProvides: case TK::KwRequires: case TK::KwOperation:
    case TK::KwOpref: case TK::KwStm: case TK::KwSref: case TK::KwConnection: case TK::KwRobotic:
    case TK::KwRref: case TK::KwController: case TK::KwCref: case TK::KwInitial:
    case TK::KwJunction: case TK::KwFinal: case TK::KwProbabilistic: case TK::KwState:
    case TK::KwTransition: case TK::KwEntry: case TK::KwDuring: case TK::KwExit:
    case TK::KwTerminates: case TK::KwPrecondition: case TK::KwPostcondition:
      return true;
    default:
      return false;
  }
}

bool Parser::atTopItemStart() const {
  switch (kind()) {
    case TK::KwPackage: case TK::KwImport: case TK::KwDiagram: case TK::KwType:
    case TK::KwDatatype: case TK::KwRecord: case TK::KwEnumeration: case TK::KwInterface:
    case TK::KwRobotic: case TK::KwController: case TK::KwStm: case TK::KwOperation:
    case TK::KwFunction: case TK::KwModule:
      return true;
    default:
      return assertions() && atAssertionItemStart();
  }
}

bool Parser::atClauseKeyword() const {
  switch (kind()) {
    case TK::KwTrigger: case TK::KwProbability: case TK::Hash: case TK::LtLBrace:
    case TK::KwCondition: case TK::KwAction:
      return true;
    default:
      return false;
  }
}

bool Parser::atStatementFollow() const {
  switch (kind()) {
    case TK::Eof: case TK::RBrace: case TK::KwEnd: case TK::KwElse: case TK::RParen:
      return true;
    default:
      return atMemberStart() || (atClauseKeyword() && !at(TK::Hash) && !at(TK::LtLBrace)) ||
             atTopItemStart();
  }
}

// ---------------------------------------------------------------------------------------------
// Names

void Parser::takeNameInto(ast::Name& out) {
  const Token& t = advance();
  std::string_view s = text(t);
  out.escaped = t.escaped();
  if (out.escaped) s.remove_prefix(1);
  out.text.assign(s.data(), s.size());  // in place: no temporary string, no move
  out.range = rangeOf(t);
}

ast::Name Parser::takeName() {
  ast::Name n;
  takeNameInto(n);
  return n;
}

bool Parser::parseName(ast::Name& out, const LazyText& what) {
  if (!atName()) {
    if (isKeyword(kind()))
      error(code::kExpected, rangeOf(peek()),
            fmt::format("expected {}, found keyword '{}' (write '^{}' to use a keyword as a name)",
                        what.str(), text(peek()), text(peek())));
    else
      expectedHere(what);
    return false;
  }
  takeNameInto(out);
  return true;
}

bool Parser::parseQualifiedName(ast::QualifiedName& out, const LazyText& what, bool allowWildcard) {
  uint32_t begin = startOffset();
  if (!atName()) {
    ast::Name unused;
    return parseName(unused, what);  // reports the error
  }
  takeNameInto(out.parts.emplace_back());
  while (true) {
    if (at(TK::ColonColon) && kind(1) == TK::Ident) {
      advance();
      takeNameInto(out.parts.emplace_back());
      continue;
    }
    if (at(TK::ColonColon)) {
      advance();
      expectedHere([&] { return fmt::format("a name after '::' in '{}'", out.str()); });
      out.range = rangeFrom(begin);
      return false;
    }
    if (at(TK::ColonColonStar)) {
      if (!allowWildcard) {
        errorHere(code::kExpected, "a wildcard '::*' is only allowed at the end of an import");
        advance();
        out.range = rangeFrom(begin);
        return false;
      }
      advance();
      out.wildcard = true;
    }
    break;
  }
  out.range = rangeFrom(begin);
  return true;
}

}  // namespace detail

std::unique_ptr<ast::File> parse(const SourceManager& sm, FileId file, DiagnosticEngine& diags,
                                 ParseOptions options) {
  return detail::Parser(sm, file, diags, options).run();
}

std::unique_ptr<ast::File> parseFile(const SourceManager& sm, FileId file, DiagnosticEngine& diags) {
  const std::string& path = sm.path(file);
  constexpr std::string_view ext = ".assertions";
  ParseOptions options;
  options.assertions = path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  return parse(sm, file, diags, options);
}

}  // namespace rc
