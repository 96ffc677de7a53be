#include "csp/parser.h"

#include <algorithm>
#include <array>
#include <utility>

#include "csp/lexer.h"

namespace rc::csp {
namespace {

struct ParseError {};  // unwinds the declaration being parsed; the diagnostic is already reported

bool opensBracket(const Token& t) {
  return t.kind == Tok::Op && (t.text == "(" || t.text == "[" || t.text == "{" || t.text == "{|" ||
                               t.text == "[|" || t.text == "[[" || t.text == ":[");
}
bool closesBracket(const Token& t) {
  return t.kind == Tok::Op && (t.text == ")" || t.text == "]" || t.text == "}" || t.text == "|}" ||
                               t.text == "|]" || t.text == "]]");
}
bool canStartDecl(const Token& t) {
  if (t.kind == Tok::Ident) return true;
  return t.isKw("nametype") || t.isKw("datatype") || t.isKw("channel") || t.isKw("include") ||
         t.isKw("assert") || t.isKw("transparent");
}

constexpr std::array<std::string_view, 15> kProcessOps = {
    "->", "[]", "|~|", "|||", "||", "[|", "|]", "[>", "/\\", ";", "[[", "?", "!", "&", "[T="};
constexpr std::array<std::string_view, 9> kProcessNames = {
    "STOP", "SKIP", "TSTOP", "TSKIP", "RUN", "CHAOS", "WAIT", "prioritise", "timed_priority"};

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string_view text, uint32_t base, DiagnosticEngine& diags)
      : t_(std::move(tokens)), text_(text), base_(base), diags_(diags) {
    end_ = t_.size() - 1;  // the final Tok::End
  }

  std::vector<Decl> declarations(size_t b, size_t e) {
    auto savedPos = pos_, savedEnd = end_;
    std::vector<Decl> out;
    while (b < e) {
      size_t s = segmentEnd(b, e);
      pos_ = b;
      end_ = s;
      int savedNoGreater = std::exchange(noGreater_, 0);  // an error may have left it raised
      try {
        out.push_back(declaration());
      } catch (const ParseError&) {
      }
      noGreater_ = savedNoGreater;
      b = s;
    }
    pos_ = savedPos;
    end_ = savedEnd;
    return out;
  }

  size_t tokenCount() const { return t_.size() - 1; }

  ExprPtr wholeExpression() {
    try {
      auto e = expr();
      expectEnd("expression");
      return e;
    } catch (const ParseError&) {
      return nullptr;
    }
  }

 private:
  // ---- token access -------------------------------------------------------------------------
  const Token& peek(size_t k = 0) const {
    size_t i = pos_ + k;
    if (i < end_) return t_[i];
    endTok_ = t_[end_];
    endTok_.kind = Tok::End;
    endTok_.text.clear();
    if (end_ > 0) endTok_.range = {t_[end_ - 1].range.file, t_[end_ - 1].range.end, t_[end_ - 1].range.end};
    else endTok_.range.end = endTok_.range.begin;
    return endTok_;
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < end_) ++pos_;
    return t;
  }
  bool acceptOp(std::string_view op) {
    if (!peek().isOp(op)) return false;
    ++pos_;
    return true;
  }
  SourceRange prevRange() const { return t_[pos_ == 0 ? 0 : pos_ - 1].range; }
  [[noreturn]] void fail(SourceRange r, std::string msg) {
    diags_.error("CSPPARSE", r, std::move(msg));
    throw ParseError{};
  }
  std::string describe(const Token& t) const {
    return t.kind == Tok::End ? std::string("the end of the declaration") : "'" + t.text + "'";
  }
  void expectOp(std::string_view op, std::string_view what) {
    if (!acceptOp(op))
      fail(peek().range, "expected '" + std::string(op) + "' " + std::string(what) + ", found " + describe(peek()));
  }
  void expectEnd(std::string_view what) {
    if (peek().kind != Tok::End)
      fail(peek().range, "unexpected " + describe(peek()) + " after the " + std::string(what) +
                             " (a new declaration must start on its own line)");
  }
  std::string expectIdent(std::string_view what) {
    if (peek().kind != Tok::Ident) fail(peek().range, "expected " + std::string(what) + ", found " + describe(peek()));
    return next().text;
  }
  std::string rawText(SourceRange r) const { return std::string(text_.substr(r.begin - base_, r.end - r.begin)); }
  SourceRange rangeOf(size_t b, size_t e) const {  // tokens [b, e)
    if (b >= e) return {t_[b].range.file, t_[b].range.begin, t_[b].range.begin};
    return SourceRange::cover(t_[b].range, t_[e - 1].range);
  }

  // ---- layout -------------------------------------------------------------------------------
  size_t segmentEnd(size_t b, size_t limit) const {
    if (t_[b].is(Tok::Ident, "Timed") && b + 1 < limit && t_[b + 1].isOp("(")) return timedSectionEnd(b, limit);
    uint32_t col = t_[b].column;
    int lets = 0;
    for (size_t i = b; i < limit; ++i) {
      const Token& k = t_[i];
      if (i > b && lets == 0 && k.firstOnLine && k.column <= col &&
          (startsDefinition(i, limit) || (canStartDecl(k) && canEndExpression(t_[i - 1]))))
        return i;
      if (k.isKw("let")) ++lets;
      if (k.isKw("within") && lets > 0) --lets;
    }
    return limit;
  }

  // `name =` or `name(...) =`: the start of a definition wherever it appears.
  bool startsDefinition(size_t i, size_t limit) const {
    if (t_[i].kind != Tok::Ident) return canStartDecl(t_[i]);
    if (i + 1 < limit && t_[i + 1].isOp("=")) return true;
    if (i + 1 >= limit || !t_[i + 1].isOp("(")) return false;
    int depth = 0;
    for (size_t j = i + 1; j < limit; ++j) {
      if (opensBracket(t_[j])) ++depth;
      if (closesBracket(t_[j]) && --depth == 0) return j + 1 < limit && t_[j + 1].isOp("=");
    }
    return false;
  }

  static bool canEndExpression(const Token& t) {
    if (t.kind == Tok::Ident || t.kind == Tok::Number || t.kind == Tok::String || t.kind == Tok::Char) return true;
    if (t.isKw("true") || t.isKw("false")) return true;
    return closesBracket(t) || t.isOp(">");
  }

  // `Timed(...) { ... }` extends to its closing brace.
  size_t timedSectionEnd(size_t b, size_t limit) const {
    int depth = 0;
    bool inBody = false;
    for (size_t i = b + 1; i < limit; ++i) {
      if (opensBracket(t_[i])) {
        ++depth;
        if (t_[i].isOp("{") && depth == 1) inBody = true;
      }
      if (closesBracket(t_[i]) && --depth == 0 && inBody) return i + 1;
    }
    return limit;
  }

  bool looksLikeProcess(size_t b, size_t e) const {
    for (size_t i = b; i < e; ++i) {
      const Token& k = t_[i];
      if (k.kind == Tok::Op) {
        for (auto op : kProcessOps)
          if (k.text == op) return true;
        if (k.text == "\\") {  // a lambda has an '@' later on; hiding has none
          bool lambda = false;
          for (size_t j = i + 1; j < e && !lambda; ++j) lambda = t_[j].isOp("@");
          if (!lambda) return true;
        }
      } else if (k.kind == Tok::Ident) {
        for (auto n : kProcessNames)
          if (k.text == n) return true;
      }
    }
    return false;
  }

  // ---- declarations -------------------------------------------------------------------------
  Decl declaration() {
    size_t first = pos_;
    const Token& t = peek();
    Decl d{};
    d.range = rangeOf(pos_, end_);
    if (t.isKw("nametype")) {
      next();
      d.kind = Decl::Kind::Nametype;
      d.nameRange = peek().range;
      d.name = expectIdent("the name of the type after 'nametype'");
      expectOp("=", "after the name of the type");
      d.body = expr();
      expectEnd("nametype declaration");
      return d;
    }
    if (t.isKw("datatype")) {
      next();
      d.kind = Decl::Kind::Datatype;
      d.nameRange = peek().range;
      d.name = expectIdent("the name of the datatype after 'datatype'");
      expectOp("=", "after the name of the datatype");
      do {
        Constructor c;
        c.range = peek().range;
        auto e = expr();
        std::vector<ExprPtr> parts;
        if (e->kind == Expr::Kind::Dot) parts = std::move(e->kids);
        else parts.push_back(std::move(e));
        if (parts[0]->kind != Expr::Kind::Name)
          fail(parts[0]->range, "a datatype constructor must start with a name");
        c.name = parts[0]->name;
        c.range = parts[0]->range;
        for (size_t i = 1; i < parts.size(); ++i) c.fields.push_back(std::move(parts[i]));
        d.constructors.push_back(std::move(c));
      } while (acceptOp("|"));
      expectEnd("datatype declaration");
      return d;
    }
    if (t.isKw("channel")) {
      next();
      d.kind = Decl::Kind::Channel;
      d.nameRange = peek().range;
      do d.names.push_back(expectIdent("a channel name"));
      while (acceptOp(","));
      d.name = d.names.front();
      if (acceptOp(":")) {
        auto e = expr();
        if (e->kind == Expr::Kind::Dot) d.fields = std::move(e->kids);
        else d.fields.push_back(std::move(e));
      }
      expectEnd("channel declaration");
      return d;
    }
    if (t.isKw("include")) {
      next();
      d.kind = Decl::Kind::Include;
      if (peek().kind != Tok::String) fail(peek().range, "expected a file name in quotes after 'include'");
      d.nameRange = peek().range;
      d.name = next().text;
      expectEnd("include declaration");
      return d;
    }
    if (t.isKw("assert") || t.isKw("transparent") || t.is(Tok::Ident, "external")) {
      d.kind = Decl::Kind::Other;
      d.name = t.text;
      d.nameRange = t.range;
      d.rawRange = d.range;
      d.rawText = rawText(d.range);
      pos_ = end_;
      return d;
    }
    if (t.is(Tok::Ident, "Timed") && peek(1).isOp("(")) {
      next();
      next();
      d.kind = Decl::Kind::Timed;
      d.name = "Timed";
      d.nameRange = t_[first].range;
      d.params = argumentList(")");
      if (!peek().isOp("{")) fail(peek().range, "expected '{' after 'Timed(...)'");
      size_t open = pos_, close = matching(open);
      d.nested = declarations(open + 1, close);
      pos_ = close + 1;
      expectEnd("Timed section");
      return d;
    }
    if (t.kind != Tok::Ident)
      fail(t.range, "expected a declaration (a definition 'name = ...', nametype, datatype, channel or include), found " +
                        describe(t));
    d.nameRange = t.range;
    d.name = next().text;
    if (acceptOp("(")) {
      d.hasParams = true;
      d.params = argumentList(")");
    }
    expectOp("=", "in the definition of '" + d.name + "'");
    if (looksLikeProcess(pos_, end_)) {
      d.kind = Decl::Kind::UnparsedProcess;
      d.rawRange = rangeOf(pos_, end_);
      d.rawText = rawText(d.rawRange);
      pos_ = end_;
      return d;
    }
    d.kind = Decl::Kind::Definition;
    d.body = expr();
    expectEnd("definition of '" + d.name + "'");
    return d;
  }

  // Index of the bracket closing the one at `open`.
  size_t matching(size_t open) {
    int depth = 0;
    for (size_t i = open; i < end_; ++i) {
      if (opensBracket(t_[i])) ++depth;
      if (closesBracket(t_[i]) && --depth == 0) return i;
    }
    fail(t_[open].range, "'" + t_[open].text + "' is never closed");
  }

  // Comma-separated expressions up to `close` (consumed); the opening bracket is already consumed.
  std::vector<ExprPtr> argumentList(std::string_view close) {
    std::vector<ExprPtr> out;
    int savedNoGreater = std::exchange(noGreater_, 0);
    if (!acceptOp(close)) {
      do out.push_back(expr());
      while (acceptOp(","));
      expectOp(close, "to close the list");
    }
    noGreater_ = savedNoGreater;
    return out;
  }

  // ---- expressions --------------------------------------------------------------------------
  ExprPtr make(Expr::Kind k, SourceRange r) { return std::make_unique<Expr>(k, r); }
  ExprPtr binary(std::string op, ExprPtr a, ExprPtr b) {
    auto e = make(Expr::Kind::Binary, SourceRange::cover(a->range, b->range));
    SourceRange at = b->range;
    e->name = std::move(op);
    e->kids.push_back(std::move(a));
    e->kids.push_back(std::move(b));
    return checkHeight(std::move(e), at);
  }

  // Fails when `e`, just built by a loop over its first operand, is higher than kMaxHeight.
  ExprPtr checkHeight(ExprPtr e, SourceRange at) {
    if (treeHeight(*e) > kMaxHeight) fail(at, tooDeepMessage("expression", kMaxHeight));
    return e;
  }
  void enterLevel(const NestingLevel& level) {
    if (level.tooDeep()) fail(peek().range, tooDeepMessage("expression", static_cast<uint32_t>(kMaxNesting)));
  }

  ExprPtr expr() {
    NestingLevel level;
    enterLevel(level);
    if (peek().isKw("if")) return ifExpr();
    if (peek().isKw("let")) return letExpr();
    if (peek().isOp("\\")) return lambda();
    return orExpr();
  }

  ExprPtr ifExpr() {
    SourceRange start = next().range;
    auto e = make(Expr::Kind::If, start);
    e->kids.push_back(expr());
    if (!peek().isKw("then")) fail(peek().range, "expected 'then' after the condition of 'if', found " + describe(peek()));
    next();
    e->kids.push_back(expr());
    if (!peek().isKw("else")) fail(peek().range, "expected 'else' in 'if ... then ...', found " + describe(peek()));
    next();
    e->kids.push_back(expr());
    e->range = SourceRange::cover(start, e->kids.back()->range);
    return e;
  }

  ExprPtr letExpr() {
    size_t letIdx = pos_;
    next();
    int nest = 0;
    size_t within = end_;
    for (size_t i = pos_; i < end_; ++i) {
      if (t_[i].isKw("let")) ++nest;
      if (t_[i].isKw("within") && nest-- == 0) {
        within = i;
        break;
      }
    }
    if (within == end_) fail(t_[letIdx].range, "'let' has no matching 'within'");
    auto e = make(Expr::Kind::Let, t_[letIdx].range);
    size_t errorsBefore = diags_.errorCount();
    e->decls = declarations(pos_, within);
    if (diags_.errorCount() != errorsBefore) throw ParseError{};
    pos_ = within + 1;
    e->kids.push_back(expr());
    e->range = SourceRange::cover(e->range, e->kids.back()->range);
    return e;
  }

  ExprPtr lambda() {
    SourceRange start = next().range;
    auto e = make(Expr::Kind::Lambda, start);
    do e->kids.push_back(postfix());
    while (acceptOp(","));
    expectOp("@", "after the parameters of the lambda");
    e->kids.push_back(expr());
    e->range = SourceRange::cover(start, e->kids.back()->range);
    return e;
  }

  ExprPtr orExpr() {
    auto a = andExpr();
    while (peek().isKw("or")) {
      next();
      a = binary("or", std::move(a), andExpr());
    }
    return a;
  }
  ExprPtr andExpr() {
    auto a = notExpr();
    while (peek().isKw("and")) {
      next();
      a = binary("and", std::move(a), notExpr());
    }
    return a;
  }
  ExprPtr notExpr() {
    if (!peek().isKw("not")) return comparison();
    NestingLevel level;
    enterLevel(level);
    SourceRange start = next().range;
    auto e = make(Expr::Kind::Unary, start);
    e->name = "not";
    e->kids.push_back(notExpr());
    e->range = SourceRange::cover(start, e->kids[0]->range);
    return e;
  }
  ExprPtr comparison() {
    auto a = dotExpr();
    const Token& t = peek();
    if (t.kind == Tok::Op && (t.text == "==" || t.text == "!=" || t.text == "<" || t.text == "<=" ||
                              ((t.text == ">" || t.text == ">=") && (noGreater_ == 0 || operandFollows())))) {
      std::string op = next().text;
      a = binary(op, std::move(a), dotExpr());
    }
    return a;
  }
  // Inside <...>, a '>' is a comparison only when an operand follows it (x > 3 in
  // <x | x <- s, x > 3>); before ',', '^', ')' or the end it closes the sequence.
  bool operandFollows() const {
    const Token& t = peek(1);
    return t.kind == Tok::Number || t.kind == Tok::Ident || t.kind == Tok::String || t.kind == Tok::Char || t.isOp("(") || t.isOp("{") ||
           t.isOp("#") || t.isKw("true") || t.isKw("false");
  }

  ExprPtr dotExpr() {
    auto a = concat();
    if (!peek().isOp(".")) return a;
    auto e = make(Expr::Kind::Dot, a->range);
    e->kids.push_back(std::move(a));
    while (acceptOp(".")) e->kids.push_back(concat());
    e->range = SourceRange::cover(e->range, e->kids.back()->range);
    return e;
  }
  ExprPtr concat() {
    auto a = additive();
    while (peek().isOp("^")) {
      next();
      a = binary("^", std::move(a), additive());
    }
    return a;
  }
  ExprPtr additive() {
    auto a = multiplicative();
    while (peek().isOp("+") || peek().isOp("-")) {
      std::string op = next().text;
      a = binary(op, std::move(a), multiplicative());
    }
    return a;
  }
  ExprPtr multiplicative() {
    auto a = unary();
    while (peek().isOp("*") || peek().isOp("/") || peek().isOp("%")) {
      std::string op = next().text;
      a = binary(op, std::move(a), unary());
    }
    return a;
  }
  ExprPtr unary() {
    if (peek().isOp("-") || peek().isOp("#")) {
      NestingLevel level;
      enterLevel(level);
      SourceRange start = peek().range;
      std::string op = next().text;
      auto operand = unary();
      if (op == "-" && operand->kind == Expr::Kind::Int) {  // a negative literal
        operand->num = -operand->num;
        operand->range = SourceRange::cover(start, operand->range);
        return operand;
      }
      auto e = make(Expr::Kind::Unary, SourceRange::cover(start, operand->range));
      e->name = op;
      e->kids.push_back(std::move(operand));
      return e;
    }
    return postfix();
  }
  ExprPtr postfix() {
    auto a = primary();
    while (peek().isOp("(")) {
      next();
      auto e = make(Expr::Kind::Apply, a->range);
      e->kids.push_back(std::move(a));
      for (auto& arg : argumentList(")")) e->kids.push_back(std::move(arg));
      e->range = SourceRange::cover(e->range, prevRange());
      a = checkHeight(std::move(e), prevRange());
    }
    return a;
  }

  // After the first element of a set or sequence: a range, a comprehension or a literal.
  ExprPtr collection(SourceRange start, ExprPtr first, std::string_view close, Expr::Kind lit, Expr::Kind range,
                     Expr::Kind compr) {
    ExprPtr e;
    if (acceptOp("..")) {
      if (peek().isOp(close)) fail(peek().range, "infinite ranges 'a..' are not supported: give an upper bound");
      e = make(range, start);
      e->kids.push_back(std::move(first));
      e->kids.push_back(expr());
    } else if (acceptOp("|")) {
      e = make(compr, start);
      e->kids.push_back(std::move(first));
      do {
        auto stmt = expr();
        // `x <- S`, or the older `x : S` that RoboTool's core_timed_defs.csp writes.
        if (acceptOp("<-") || acceptOp(":")) {
          auto g = make(Expr::Kind::Generator, stmt->range);
          g->kids.push_back(std::move(stmt));
          g->kids.push_back(expr());
          g->range = SourceRange::cover(g->range, g->kids[1]->range);
          stmt = std::move(g);
        }
        e->kids.push_back(std::move(stmt));
      } while (acceptOp(","));
    } else {
      e = make(lit, start);
      e->kids.push_back(std::move(first));
      while (acceptOp(",")) e->kids.push_back(expr());
    }
    expectOp(close, "to close the " + std::string(close == "}" ? "set" : "sequence"));
    e->range = SourceRange::cover(start, prevRange());
    return e;
  }

  ExprPtr primary() {
    const Token& t = peek();
    SourceRange start = t.range;
    switch (t.kind) {
      case Tok::Number: {
        auto e = make(Expr::Kind::Int, start);
        try {
          e->num = std::stoll(t.text);
        } catch (...) {
          fail(start, "the number " + t.text + " is too large");
        }
        next();
        return e;
      }
      case Tok::String: {
        auto e = make(Expr::Kind::String, start);
        e->name = next().text;
        return e;
      }
      case Tok::Char: {
        auto e = make(Expr::Kind::Char, start);
        e->num = static_cast<unsigned char>(next().text[0]);
        return e;
      }
      case Tok::Ident: {
        auto e = make(Expr::Kind::Name, start);
        e->name = next().text;
        return e;
      }
      case Tok::Keyword:
        if (t.isKw("true") || t.isKw("false")) {
          auto e = make(Expr::Kind::Bool, start);
          e->num = t.isKw("true") ? 1 : 0;
          next();
          return e;
        }
        if (t.isKw("if") || t.isKw("let")) return expr();
        break;
      default:
        break;
    }
    if (t.isOp("\\")) return lambda();
    if (acceptOp("(")) {
      int saved = std::exchange(noGreater_, 0);
      auto first = expr();
      if (peek().isOp(",")) {
        auto e = make(Expr::Kind::Tuple, start);
        e->kids.push_back(std::move(first));
        while (acceptOp(",")) e->kids.push_back(expr());
        first = std::move(e);
      }
      expectOp(")", "to close the parenthesis");
      noGreater_ = saved;
      first->range = SourceRange::cover(start, prevRange());
      return first;
    }
    if (acceptOp("{")) {
      int saved = std::exchange(noGreater_, 0);
      ExprPtr e;
      if (acceptOp("}")) {
        e = make(Expr::Kind::SetLit, SourceRange::cover(start, prevRange()));
      } else {
        auto first = expr();
        e = collection(start, std::move(first), "}", Expr::Kind::SetLit, Expr::Kind::SetRange, Expr::Kind::SetCompr);
      }
      noGreater_ = saved;
      return e;
    }
    if (acceptOp("{|")) {
      auto e = make(Expr::Kind::EventSet, start);
      int saved = std::exchange(noGreater_, 0);
      // `{||}` (RoboTool writes it for a machine without variables) is the empty set.
      if (!peek().isOp("|}")) {
        do e->kids.push_back(expr());
        while (acceptOp(","));
      }
      expectOp("|}", "to close the enumerated set '{| ... |}'");
      noGreater_ = saved;
      e->range = SourceRange::cover(start, prevRange());
      return e;
    }
    if (acceptOp("<")) {
      if (acceptOp(">")) return make(Expr::Kind::SeqLit, SourceRange::cover(start, prevRange()));
      ++noGreater_;
      auto first = expr();
      auto e = collection(start, std::move(first), ">", Expr::Kind::SeqLit, Expr::Kind::SeqRange, Expr::Kind::SeqCompr);
      --noGreater_;
      return e;
    }
    fail(start, "expected an expression, found " + describe(t));
  }

  std::vector<Token> t_;
  std::string_view text_;
  uint32_t base_;
  DiagnosticEngine& diags_;
  size_t pos_ = 0;
  size_t end_ = 0;
  int noGreater_ = 0;  // > 0 inside <...>, where '>' closes the sequence
  mutable Token endTok_;
};

thread_local int parseNesting = 0;  // NestingLevel: the levels open on this thread

uint32_t declHeight(Decl& d) {
  uint32_t h = 0;
  for (auto& p : d.params)
    if (p) h = std::max(h, treeHeight(*p));
  if (d.body) h = std::max(h, treeHeight(*d.body));
  for (auto& n : d.nested) h = std::max(h, declHeight(n));
  return h;
}

}  // namespace

NestingLevel::NestingLevel() { ++parseNesting; }
NestingLevel::~NestingLevel() { --parseNesting; }
bool NestingLevel::tooDeep() const { return parseNesting > kMaxNesting; }

// Recursion only through uncached nodes, which the parsers built by recursion (bounded by
// kMaxNesting); the nodes their loops build are cached as they are built.
uint32_t treeHeight(Expr& e) {
  if (e.height != 0) return e.height;
  uint32_t h = 0;
  for (auto& k : e.kids)
    if (k) h = std::max(h, treeHeight(*k));
  for (auto& d : e.decls) h = std::max(h, declHeight(d));
  e.height = h + 1;
  return e.height;
}

std::string tooDeepMessage(std::string_view what, uint32_t limit) {
  return std::string(what) + " nested too deeply (more than " + std::to_string(limit) +
         " levels); split it into smaller definitions";
}

Script parseScript(FileId file, std::string_view text, uint32_t baseOffset, DiagnosticEngine& diags) {
  Parser p(lex(file, text, baseOffset, diags), text, baseOffset, diags);
  Script s;
  s.decls = p.declarations(0, p.tokenCount());
  return s;
}

ExprPtr parseExpression(FileId file, std::string_view text, uint32_t baseOffset, DiagnosticEngine& diags) {
  Parser p(lex(file, text, baseOffset, diags), text, baseOffset, diags);
  return p.wholeExpression();
}

}  // namespace rc::csp
