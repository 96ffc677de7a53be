// The assertion language (language.md §10). Assertion words other than the hyphenated ones and
// the model phrases are plain identifiers recognised here by their spelling (unless escaped
// with `^`), so a model element called `value` or `set` still works where it is not ambiguous.
#include <fmt/format.h>

#include "syntax/parser_internal.h"

namespace rc::detail {

namespace {

constexpr std::string_view kItemWords[] = {"assertion", "timed",  "untimed", "csp",     "instantiate",
                                           "prob",      "constants", "label", "formula", "rewards",
                                           "defs",      "pmodules"};

bool isOneOf(std::string_view w, const auto& words) {
  for (std::string_view x : words)
    if (x == w) return true;
  return false;
}

}  // namespace

bool Parser::atAssertionWordKeyword(size_t k) const {
  const Token& t = peek(k);
  return t.kind == TK::Ident && !t.escaped() && isOneOf(text(t), kItemWords);
}

bool Parser::atAssertionItemStart() const {
  if (!atAssertionWordKeyword()) return false;
  std::string_view w = text(peek());
  if (w == "timed" || w == "untimed") return atWord("assertion", 1) || atWord("csp", 1);
  if (w == "csp") return kind(1) == TK::Ident;
  if (w == "assertion") return kind(1) == TK::Ident;
  return true;
}

ast::ItemPtr Parser::parseAssertionItem() {
  uint32_t begin = startOffset();
  ast::Timing timing = ast::Timing::Default;
  if (atWord("timed") || atWord("untimed")) {
    timing = atWord("timed") ? ast::Timing::Timed : ast::Timing::Untimed;
    advance();
  }
  if (atWord("assertion")) return parseAssertion(begin, timing);
  if (atWord("csp")) return parseCspBlock(begin, timing);
  if (timing != ast::Timing::Default) {
    expectedHere("'assertion' or 'csp' after the timing prefix");
    return nullptr;
  }
  if (atWord("instantiate")) return parseInstantiate();
  return parseProbabilisticItem();
}

ast::ItemPtr Parser::parseAssertion(uint32_t begin, ast::Timing timing) {
  using ast::AssertionKind;
  auto a = std::make_unique<ast::AssertionDecl>();
  a->timing = timing;
  advance();  // 'assertion'
  if (!parseName(a->name, "an assertion name after 'assertion'")) return nullptr;
  std::string name = a->name.text;
  if (!expect(TK::Colon, [&] { return fmt::format("':' after the assertion name '{}'", name); })) return nullptr;

  if (accept(TK::KwClock)) {
    a->assertionKind = AssertionKind::ClockInitialised;
    if (!parseQualifiedName(a->lhs, "a clock name after 'clock'")) return nullptr;
    if (!expect(TK::KwIs, "'is' after the clock name")) return nullptr;
    a->negated = accept(TK::KwNot);
    if (!expectWord("initialised", "'initialised'")) return nullptr;
  } else {
    if (!parseQualifiedName(a->lhs, [&] { return fmt::format("the element checked by assertion '{}'", name); })) return nullptr;
    if (accept(TK::KwIs)) {
      a->negated = accept(TK::KwNot);
      switch (kind()) {
        case TK::DeadlockFree: a->assertionKind = AssertionKind::DeadlockFree; advance(); break;
        case TK::DivergenceFree: a->assertionKind = AssertionKind::DivergenceFree; advance(); break;
        case TK::TimelockFree: a->assertionKind = AssertionKind::TimelockFree; advance(); break;
        default:
          if (acceptWord("deterministic")) {
            a->assertionKind = AssertionKind::Deterministic;
          } else if (acceptWord("reachable")) {
            a->assertionKind = AssertionKind::Reachable;
            if (!expect(TK::KwIn, "'in' and the machine after 'reachable'")) return nullptr;
            if (!parseQualifiedName(a->rhs, "the machine or module after 'reachable in'")) return nullptr;
          } else if (a->negated && acceptWord("equal")) {
            a->assertionKind = AssertionKind::NotEqual;
            a->negated = false;
            if (!expect(TK::KwTo, "'to' after 'is not equal'")) return nullptr;
            if (!parseQualifiedName(a->rhs, "the element after 'is not equal to'")) return nullptr;
          } else {
            expectedHere(a->negated ? "'deadlock-free', 'divergence-free', 'timelock-free', "
                                      "'deterministic', 'reachable' or 'equal to'"
                                    : "'deadlock-free', 'divergence-free', 'timelock-free', "
                                      "'deterministic', 'reachable' or 'not'");
            return nullptr;
          }
      }
    } else if (accept(TK::KwTerminates)) {
      a->assertionKind = AssertionKind::Terminates;
    } else if (acceptWord("does")) {
      if (!expect(TK::KwNot, "'not' after 'does'")) return nullptr;
      if (acceptWord("terminate")) {
        a->assertionKind = AssertionKind::DoesNotTerminate;
      } else if (acceptWord("refine")) {
        a->assertionKind = AssertionKind::DoesNotRefine;
        if (!parseQualifiedName(a->rhs, "the element after 'does not refine'")) return nullptr;
      } else {
        expectedHere("'terminate' or 'refine' after 'does not'");
        return nullptr;
      }
    } else if (atWord("refines") || atWord("equals")) {
      a->assertionKind = atWord("refines") ? AssertionKind::Refines : AssertionKind::Equals;
      std::string word(text(advance()));
      if (!parseQualifiedName(a->rhs, [&] { return fmt::format("the element after '{}'", word); })) return nullptr;
    } else {
      expectedHere([&] { return fmt::format("'is', 'terminates', 'does not', 'refines' or 'equals' after '{}'", a->lhs.str()); });
      return nullptr;
    }
  }

  // `in the traces model` (after a reachability body, `in` was already consumed there).
  if (at(TK::KwIn) && kind(1) == TK::KwThe) {
    uint32_t mb = startOffset();
    advance();
    advance();
    switch (kind()) {
      case TK::TracesModel: a->model = ast::SemanticModel::Traces; break;
      case TK::FailuresModel: a->model = ast::SemanticModel::Failures; break;
      case TK::FailuresDivergencesModel: a->model = ast::SemanticModel::FailuresDivergences; break;
      case TK::TickTockModel: a->model = ast::SemanticModel::TickTock; break;
      default:
        expectedHere("'traces model', 'failures model', 'failures divergences model' or 'tick-tock "
                     "model' (one space between the words)");
        return nullptr;
    }
    advance();
    a->modelRange = rangeFrom(mb);
  }

  if (acceptWord("with")) {
    // with P ((, P)* ,? and P)?
    while (true) {
      ast::WithParam p;
      if (!parseWithParam(p)) return nullptr;
      a->with.push_back(std::move(p));
      bool comma = accept(TK::Comma);
      if (acceptWord("and")) {
        ast::WithParam last;
        if (!parseWithParam(last)) return nullptr;
        a->with.push_back(std::move(last));
        break;
      }
      if (!comma) break;
    }
  }
  if (accept(TK::Dot)) a->trailingDot = true;
  a->range = rangeFrom(begin);
  return a;
}

// `constant c of X set to e` / `parameter p of Op assigned e` / `… with value e`.
bool Parser::parseWithParam(ast::WithParam& out) {
  uint32_t begin = startOffset();
  if (acceptWord("parameter")) {
    out.isParameter = true;
  } else if (!expectWord("constant", "'constant' or 'parameter' in the 'with' clause")) {
    return false;
  }
  const char* what = out.isParameter ? "parameter" : "constant";
  if (!parseName(out.name, [&] { return fmt::format("the name of the {} (escape keywords with '^', e.g. '^P')", what); }))
    return false;
  if (!expectWord("of", [&] { return fmt::format("'of' and the owner after '{} {}'", what, out.name.text); })) return false;
  if (!parseQualifiedName(out.owner, [&] { return fmt::format("the element that declares '{}'", out.name.text); })) return false;
  if (acceptWord("set")) {
    if (!expect(TK::KwTo, "'to' after 'set'")) return false;
    out.form = ast::SetToForm::SetTo;
  } else if (acceptWord("assigned")) {
    out.form = ast::SetToForm::Assigned;
  } else if (atWord("with") && atWord("value", 1)) {
    advance();
    advance();
    out.form = ast::SetToForm::WithValue;
  } else {
    expectedHere([&] { return fmt::format("'set to', 'assigned' or 'with value' after '{} {} of {}'", what,
                             out.name.text, out.owner.str()); });
    return false;
  }
  out.value = parseExpr();
  if (!out.value) return false;
  out.range = rangeFrom(begin);
  return true;
}

// `csp NAME (associated to X, Y)? csp-begin <raw> csp-end`.
ast::ItemPtr Parser::parseCspBlock(uint32_t begin, ast::Timing timing) {
  auto b = std::make_unique<ast::CspBlock>();
  b->timing = timing;
  advance();  // 'csp'
  if (!parseName(b->name, "a name after 'csp'")) return nullptr;
  if (acceptWord("associated")) {
    if (!expect(TK::KwTo, "'to' after 'associated'")) return nullptr;
    do {
      ast::QualifiedName qn;
      if (!parseQualifiedName(qn, "an element name after 'associated to'")) return nullptr;
      b->associated.push_back(std::move(qn));
    } while (accept(TK::Comma));
  }
  if (!expect(TK::CspBegin, [&] { return fmt::format("'csp-begin' to start the CSP text of block '{}'", b->name.text); }))
    return nullptr;
  if (at(TK::RawText)) {
    const Token& raw = advance();
    b->text = std::string(text(raw));
    b->textRange = rangeOf(raw);
  }
  // A missing csp-end was reported by the lexer, which ran to the end of the file.
  if (!accept(TK::CspEnd) && !atEof()) {
    expectedHere("'csp-end'");
    return nullptr;
  }
  b->range = rangeFrom(begin);
  return b;
}

ast::ItemPtr Parser::parseInstantiate() {
  auto item = std::make_unique<ast::InstantiateItem>();
  uint32_t begin = startOffset();
  advance();
  if (!parseQualifiedName(item->target, "a type name after 'instantiate'")) return nullptr;
  if (!expect(TK::KwAs, "'as' and a type after the instantiated name")) return nullptr;
  item->type = parseType();
  if (!item->type) return nullptr;
  item->range = rangeFrom(begin);
  return item;
}

// PRISM items are kept as raw text: the item runs to the next top-level item (for `rewards`, to
// its `endrewards`).
ast::ItemPtr Parser::parseProbabilisticItem() {
  auto item = std::make_unique<ast::ProbabilisticItem>();
  uint32_t begin = startOffset();
  item->keyword = std::string(text(advance()));
  if (item->keyword == "rewards") {
    while (!atEof() && !atWord("endrewards")) advance();
    if (!acceptWord("endrewards")) {
      expectedHere("'endrewards' to close 'rewards'");
    }
  } else {
    int depth = 0;
    while (!atEof()) {
      if (depth == 0) {
        bool withConstants = atWord("constants") && pos_ > 0 && toks_[pos_ - 1].kind == TK::Ident &&
                             text(toks_[pos_ - 1]) == "with";
        if (!withConstants && (atAssertionItemStart() || at(TK::KwImport) || at(TK::KwPackage))) break;
      }
      switch (kind()) {
        case TK::LParen: case TK::LParenBar: case TK::LBrack: case TK::LBrackBar: case TK::LBrace:
        case TK::LtLBrace: case TK::SetParen: case TK::SeqParen:
          ++depth;
          break;
        case TK::RParen: case TK::BarRParen: case TK::RBrack: case TK::BarRBrack: case TK::RBrace:
          if (depth > 0) --depth;
          break;
        default:
          break;
      }
      advance();
    }
  }
  item->range = rangeFrom(begin);
  item->text = std::string(src_.substr(item->range.begin, item->range.end - item->range.begin));
  rawRanges_.emplace_back(item->range.begin, item->range.end);
  return item;
}

}  // namespace rc::detail
