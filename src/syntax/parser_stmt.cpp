// Statements and communications (language.md §6, §7).
#include <fmt/format.h>

#include "syntax/parser_internal.h"

namespace rc::detail {

using ast::StmtKind;
using ast::StmtPtr;

namespace {
StmtPtr makeStmt(StmtKind k) {
  auto s = std::make_unique<ast::Stmt>();
  s->kind = k;
  return s;
}

bool isBinaryOperator(TK k) {
  switch (k) {
    case TK::Plus: case TK::Minus: case TK::Star: case TK::Slash: case TK::Percent:
    case TK::KwCat: case TK::Caret: case TK::EqEq: case TK::NotEq: case TK::Lt: case TK::LtEq:
    case TK::Gt: case TK::GtEq: case TK::And: case TK::Or: case TK::Implies: case TK::KwIff:
    case TK::KwIn: case TK::Dot: case TK::LBrack: case TK::KwAs: case TK::KwIs:
      return true;
    default:
      return false;
  }
}
}  // namespace

// Statement ::= Timed (';' Timed)*. One error per basic statement: after an error the parser
// skips to the next ';' (or to what may follow the whole statement) and goes on.
StmtPtr Parser::parseStatement() {
  DepthGuard guard(*this);
  if (!guard) return nullptr;
  uint32_t begin = startOffset();
  auto syncStatement = [&] {
    if (panicking()) skipUntil([&] { return at(TK::Semi) || atStatementFollow(); });
  };
  auto first = parseTimedStatement();
  syncStatement();
  if (!at(TK::Semi)) return first;
  std::vector<StmtPtr> children;
  if (first) children.push_back(std::move(first));
  while (at(TK::Semi)) {
    const Token& semi = advance();
    if (atStatementFollow()) {
      error(code::kTrailingSemi, rangeOf(semi),
            fmt::format("';' separates statements and cannot end them: remove this ';' or add a "
                        "statement before {}",
                        describeCurrent()));
      break;
    }
    recovered();
    auto next = parseTimedStatement();
    syncStatement();
    if (next) children.push_back(std::move(next));
  }
  if (children.size() == 1) return std::move(children[0]);
  if (children.empty()) return nullptr;
  auto s = makeStmt(StmtKind::Seq);
  s->children = std::move(children);
  s->range = rangeFrom(begin);
  return s;
}

// Timed ::= Basic ('<{' Expression '}')?
StmtPtr Parser::parseTimedStatement() {
  uint32_t begin = startOffset();
  auto basic = parseBasicStatement();
  if (!basic || !at(TK::LtLBrace)) return basic;
  advance();
  auto s = makeStmt(StmtKind::Deadline);
  s->expr = parseExpr();
  if (!s->expr || !expect(TK::RBrace, "'}' to close the deadline '<{ … }'")) return nullptr;
  s->children.push_back(std::move(basic));
  s->range = rangeFrom(begin);
  return s;
}

StmtPtr Parser::parseBasicStatement() {
  DepthGuard guard(*this);
  if (!guard) return nullptr;
  uint32_t begin = startOffset();
  switch (kind()) {
    case TK::KwIf: return parseIfStatement();
    case TK::KwSkip: {
      advance();
      auto s = makeStmt(StmtKind::Skip);
      s->range = rangeFrom(begin);
      return s;
    }
    case TK::KwWait: {
      advance();
      auto s = makeStmt(StmtKind::Wait);
      if (!expect(TK::LParen, "'(' after 'wait'")) return nullptr;
      s->expr = parseExpr();
      if (!s->expr || !expect(TK::RParen, "')' to close 'wait('")) return nullptr;
      s->range = rangeFrom(begin);
      return s;
    }
    case TK::Hash: {
      advance();
      auto s = makeStmt(StmtKind::Reset);
      if (!parseName(s->clock, "a clock name after '#'")) return nullptr;
      s->range = rangeFrom(begin);
      return s;
    }
    case TK::LParen: {
      advance();
      auto inner = parseStatement();
      if (!inner || !expect(TK::RParen, "')' to close the parenthesised statement")) return nullptr;
      auto s = makeStmt(StmtKind::Paren);
      s->children.push_back(std::move(inner));
      s->range = rangeFrom(begin);
      return s;
    }
    case TK::KwSend: {
      advance();
      if (!at(TK::Ident)) {
        ast::Name ignored;
        parseName(ignored, "an event name after 'send'");
        return nullptr;
      }
      return parseIdentStatement(begin, true);
    }
    case TK::Ident: return parseIdentStatement(begin, false);
    default:
      if (isKeyword(kind()) && !atStatementFollow() && !at(TK::KwThen)) {
        ast::Name ignored;
        parseName(ignored, "a statement");
      } else {
        expectedHere("a statement");
      }
      return nullptr;
  }
}

StmtPtr Parser::parseIfStatement() {
  uint32_t begin = startOffset();
  advance();
  auto s = makeStmt(StmtKind::If);
  s->expr = parseExpr();
  if (!s->expr || !expect(TK::KwThen, "'then' after the condition of 'if'")) return nullptr;
  auto thenPart = parseStatement();
  if (!thenPart) return nullptr;
  s->children.push_back(std::move(thenPart));
  if (accept(TK::KwElse)) {
    auto elsePart = parseStatement();
    if (!elsePart) return nullptr;
    s->children.push_back(std::move(elsePart));
  }
  if (!expect(TK::KwEnd, "'end' to close the 'if' statement")) return nullptr;
  s->range = rangeFrom(begin);
  return s;
}

// Scans (without consuming) `QN (. ID | [ … ])*` and tells whether `=` follows.
bool Parser::looksLikeAssignment() const {
  size_t k = 1;
  while (peek(k).kind == TK::ColonColon && peek(k + 1).kind == TK::Ident) k += 2;
  while (true) {
    TK t = peek(k).kind;
    if (t == TK::Dot && peek(k + 1).kind == TK::Ident) {
      k += 2;
    } else if (t == TK::LBrack) {
      int depth = 0;
      for (;; ++k) {
        TK u = peek(k).kind;
        if (u == TK::Eof) return false;
        if (u == TK::LBrack || u == TK::LParen || u == TK::LBrace || u == TK::LBrackBar ||
            u == TK::LParenBar || u == TK::SetParen || u == TK::SeqParen || u == TK::LtLBrace)
          ++depth;
        if (u == TK::RBrack || u == TK::RParen || u == TK::RBrace || u == TK::BarRBrack ||
            u == TK::BarRParen)
          if (--depth == 0) break;
        if (u == TK::Semi) return false;
      }
      ++k;
    } else {
      return t == TK::Eq;
    }
  }
}

// A statement starting with a name: a call `op(args)`, an assignment `x.f[i] = e`, or a
// communication `e`, `e?x`, `e!v`, `e.v` (decided by looking ahead).
StmtPtr Parser::parseIdentStatement(uint32_t begin, bool send) {
  if (!send && looksLikeAssignment()) {
    auto s = makeStmt(StmtKind::Assign);
    if (!parseLValue(s->lhs)) return nullptr;
    if (!expect(TK::Eq, "'=' in the assignment")) return nullptr;
    s->expr = parseExpr();
    if (!s->expr) return nullptr;
    s->range = rangeFrom(begin);
    return s;
  }
  // A call: QN '(' …  (a plain name followed by '(').
  size_t k = 1;
  while (peek(k).kind == TK::ColonColon && peek(k + 1).kind == TK::Ident) k += 2;
  if (!send && peek(k).kind == TK::LParen) {
    auto s = makeStmt(StmtKind::Call);
    if (!parseQualifiedName(s->callee, "an operation name")) return nullptr;
    advance();  // '('
    if (!accept(TK::RParen) && !parseExprList(s->args, TK::RParen, "')' to close the argument list"))
      return nullptr;
    s->range = rangeFrom(begin);
    return s;
  }
  if (k > 1) {
    // `a::b` followed by neither '(' nor '=': only calls and assignments take qualified names.
    ast::QualifiedName qn;
    parseQualifiedName(qn, "a name");
    expectedHere([&] { return fmt::format("'(' to call '{}' or '=' to assign to it (events are not qualified)", qn.str()); });
    return nullptr;
  }
  auto s = makeStmt(StmtKind::Comm);
  s->send = send;
  if (!parseCommunication(s->comm, false)) return nullptr;
  s->range = rangeFrom(begin);
  return s;
}

bool Parser::parseLValue(ast::LValue& out) {
  uint32_t begin = startOffset();
  if (!parseQualifiedName(out.base, "a variable name")) return false;
  while (true) {
    uint32_t selBegin = startOffset();
    ast::LValueSelector sel;
    if (accept(TK::Dot)) {
      sel.isField = true;
      if (!parseName(sel.field, "a field name after '.'")) return false;
    } else if (accept(TK::LBrack)) {
      sel.isField = false;
      if (!parseExprList(sel.index, TK::RBrack, "']' to close the index")) return false;
    } else {
      break;
    }
    sel.range = rangeFrom(selBegin);
    out.selectors.push_back(std::move(sel));
  }
  out.range = rangeFrom(begin);
  return true;
}

// Communication ::= ID Filter? ( '?' QN | '!' CallLevel | '.' CallLevel )?
bool Parser::parseCommunication(ast::Communication& out, bool trigger) {
  uint32_t begin = startOffset();
  if (!parseName(out.event, trigger ? "an event name after 'trigger'" : "an event name")) return false;
  if (at(TK::LBrackBar)) {
    uint32_t fb = startOffset();
    advance();
    ast::CommFilter f;
    if (at(TK::Ident) && kind(1) == TK::Eq && kind(2) == TK::KwFrom) {
      f.hasBinder = true;
      f.binder = takeName();
      advance();  // '='
      advance();  // 'from'
      if (accept(TK::Bar)) {
        f.expr = parseExpr();
        if (!f.expr) return false;
      }
    } else if (!at(TK::BarRBrack)) {
      f.expr = parseExpr();
      if (!f.expr) return false;
    }
    if (!expect(TK::BarRBrack, "'|]' to close the communication filter")) return false;
    f.range = rangeFrom(fb);
    out.filter = std::move(f);
  }
  switch (kind()) {
    case TK::Question:
      advance();
      out.kind = ast::CommKind::Input;
      if (!parseQualifiedName(out.inputVar, [&] { return fmt::format("a variable name after '{} ?'", out.event.text); }))
        return false;
      break;
    case TK::Bang:
    case TK::Dot: {
      bool output = at(TK::Bang);
      advance();
      out.kind = output ? ast::CommKind::Output : ast::CommKind::Sync;
      out.value = parseCallLevel();
      if (!out.value) return false;
      if (isBinaryOperator(kind())) {
        std::string_view v = src_.substr(out.value->range.begin, out.value->range.end - out.value->range.begin);
        errorHere(code::kOutputValue,
                  fmt::format("the value after '{}' must be a name, a literal or a call; put a "
                              "larger expression in parentheses: '{} {} ({} …)'",
                              output ? "!" : ".", out.event.text, output ? "!" : ".",
                              v.size() <= 30 ? v : "…"));
        return false;
      }
      break;
    }
    default:
      break;
  }
  out.range = rangeFrom(begin);
  return true;
}

}  // namespace rc::detail
