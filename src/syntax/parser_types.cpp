// Type expressions (language.md §3.2): `<->` loosest and right-associative, then `->`
// (right-associative), then the product `*`, then vector/matrix and the atoms.
#include "syntax/parser_internal.h"

namespace rc::detail {

namespace {
ast::TypeExprPtr makeType(ast::TypeExprKind k) {
  auto t = std::make_unique<ast::TypeExpr>();
  t->kind = k;
  return t;
}
}  // namespace

ast::TypeExprPtr Parser::parseType() {
  DepthGuard guard(*this);
  if (!guard) return nullptr;
  uint32_t begin = startOffset();
  auto left = parseFunType();
  if (!left || !at(TK::Relation)) return left;
  advance();
  auto right = parseType();
  if (!right) return nullptr;
  auto t = makeType(ast::TypeExprKind::Relation);
  t->args.reserve(2);  // one allocation, not one per push
  t->args.push_back(std::move(left));
  t->args.push_back(std::move(right));
  t->range = rangeFrom(begin);
  return t;
}

ast::TypeExprPtr Parser::parseFunType() {
  DepthGuard guard(*this);
  if (!guard) return nullptr;
  uint32_t begin = startOffset();
  auto left = parseProductType();
  if (!left || !at(TK::Arrow)) return left;
  advance();
  auto right = parseFunType();
  if (!right) return nullptr;
  auto t = makeType(ast::TypeExprKind::Function);
  t->args.reserve(2);  // one allocation, not one per push
  t->args.push_back(std::move(left));
  t->args.push_back(std::move(right));
  t->range = rangeFrom(begin);
  return t;
}

ast::TypeExprPtr Parser::parseProductType() {
  uint32_t begin = startOffset();
  auto first = parseTypeAtom();
  if (!first || !at(TK::Star)) return first;
  auto t = makeType(ast::TypeExprKind::Product);
  t->args.push_back(std::move(first));
  while (accept(TK::Star)) {
    auto next = parseTypeAtom();
    if (!next) return nullptr;
    t->args.push_back(std::move(next));
  }
  t->range = rangeFrom(begin);
  return t;
}

ast::TypeExprPtr Parser::parseTypeAtom() {
  DepthGuard guard(*this);
  if (!guard) return nullptr;
  uint32_t begin = startOffset();
  switch (kind()) {
    case TK::Ident: {
      auto t = makeType(ast::TypeExprKind::Named);
      if (!parseQualifiedName(t->name, "a type name")) return nullptr;
      t->range = t->name.range;
      return t;
    }
    case TK::SetParen:
    case TK::SeqParen: {
      auto t = makeType(at(TK::SetParen) ? ast::TypeExprKind::Set : ast::TypeExprKind::Seq);
      const char* what = at(TK::SetParen) ? "')' to close 'Set('" : "')' to close 'Seq('";
      advance();
      auto elem = parseType();
      if (!elem || !expect(TK::RParen, what)) return nullptr;
      t->args.push_back(std::move(elem));
      t->range = rangeFrom(begin);
      return t;
    }
    case TK::Question: {
      advance();
      auto t = makeType(ast::TypeExprKind::TypeVar);
      ast::Name n;
      if (!parseName(n, "a type variable name after '?'")) return nullptr;
      t->name.parts.push_back(std::move(n));
      t->name.range = rangeFrom(begin);
      t->range = t->name.range;
      return t;
    }
    case TK::LParen: {
      advance();
      auto inner = parseType();
      if (!inner || !expect(TK::RParen, "')' to close the parenthesised type")) return nullptr;
      auto t = makeType(ast::TypeExprKind::Paren);
      t->args.push_back(std::move(inner));
      t->range = rangeFrom(begin);
      return t;
    }
    case TK::KwVector:
    case TK::KwMatrix: {
      bool isMatrix = at(TK::KwMatrix);
      advance();
      auto t = makeType(isMatrix ? ast::TypeExprKind::Matrix : ast::TypeExprKind::Vector);
      if (!expect(TK::LParen, isMatrix ? "'(' after 'matrix'" : "'(' after 'vector'")) return nullptr;
      auto elem = parseType();
      if (!elem) return nullptr;
      t->args.push_back(std::move(elem));
      for (int i = 0; i < (isMatrix ? 2 : 1); ++i) {
        if (!expect(TK::Comma, "',' before the dimension")) return nullptr;
        // A dimension is an integer literal or the name of a constant.
        uint32_t dimBegin = startOffset();
        auto dim = std::make_unique<ast::Expr>();
        if (at(TK::IntLit)) {
          dim->kind = ast::ExprKind::IntLit;
          dim->text = std::string(text(advance()));
        } else if (at(TK::Ident)) {
          dim->kind = ast::ExprKind::NameRef;
          if (!parseQualifiedName(dim->name, "a dimension")) return nullptr;
        } else {
          expectedHere("a dimension (an integer literal or a constant name)");
          return nullptr;
        }
        dim->range = rangeFrom(dimBegin);
        t->dims.push_back(std::move(dim));
      }
      if (!expect(TK::RParen, isMatrix ? "')' to close 'matrix('" : "')' to close 'vector('"))
        return nullptr;
      t->range = rangeFrom(begin);
      return t;
    }
    default:
      if (isKeyword(kind())) {
        ast::Name ignored;
        parseName(ignored, "a type");  // explains how to escape a keyword
      } else {
        expectedHere("a type");
      }
      return nullptr;
  }
}

}  // namespace rc::detail
