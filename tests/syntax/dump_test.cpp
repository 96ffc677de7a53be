// dumpAst / dumpExpr / dumpType / dumpStmt: exact shapes, no source ranges, and one differing
// field always gives a differing dump. Trees are built by hand so these tests need no parser.
#include <gtest/gtest.h>

#include "syntax/ast_dump.h"

namespace {

using namespace rc;
using namespace rc::ast;

Name name(std::string text, bool escaped = false) {
  Name n;
  n.text = std::move(text);
  n.escaped = escaped;
  return n;
}

QualifiedName qname(std::initializer_list<const char*> parts) {
  QualifiedName q;
  for (const char* p : parts) q.parts.push_back(name(p));
  return q;
}

ExprPtr intLit(std::string digits) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::IntLit;
  e->text = std::move(digits);
  return e;
}

ExprPtr nameRef(std::initializer_list<const char*> parts) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::NameRef;
  e->name = qname(parts);
  return e;
}

ExprPtr binary(BinaryOp op, ExprPtr a, ExprPtr b) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Binary;
  e->bop = op;
  e->ops.push_back(std::move(a));
  e->ops.push_back(std::move(b));
  return e;
}

ExprPtr paren(ExprPtr inner) {
  auto e = std::make_unique<Expr>();
  e->kind = ExprKind::Paren;
  e->ops.push_back(std::move(inner));
  return e;
}

TypeExprPtr namedType(const char* n) {
  auto t = std::make_unique<TypeExpr>();
  t->kind = TypeExprKind::Named;
  t->name = qname({n});
  return t;
}

TEST(DumpExpr, ShapesOfCommonExpressions) {
  EXPECT_EQ(dumpExpr(*intLit("42")), "(IntLit \"42\")");
  EXPECT_EQ(dumpExpr(*nameRef({"a", "b"})), "(NameRef a::b)");
  EXPECT_EQ(dumpExpr(*binary(BinaryOp::Plus, intLit("1"), nameRef({"x"}))),
            "(Binary + (IntLit \"1\") (NameRef x))");
  EXPECT_EQ(dumpExpr(*paren(intLit("1"))), "(Paren (IntLit \"1\"))");
}

TEST(DumpExpr, IgnoresSourceRanges) {
  auto a = binary(BinaryOp::Lt, intLit("1"), intLit("2"));
  auto b = binary(BinaryOp::Lt, intLit("1"), intLit("2"));
  b->range = SourceRange{3, 10, 20};
  b->ops[0]->range = SourceRange{3, 10, 11};
  EXPECT_EQ(dumpExpr(*a), dumpExpr(*b));
}

TEST(DumpExpr, ParenIsVisible) {
  EXPECT_NE(dumpExpr(*intLit("1")), dumpExpr(*paren(intLit("1"))));
}

TEST(DumpExpr, EscapedNameDiffers) {
  auto a = nameRef({"P"});
  auto b = nameRef({"P"});
  b->name.parts[0].escaped = true;
  EXPECT_EQ(dumpExpr(*b), "(NameRef ^P)");
  EXPECT_NE(dumpExpr(*a), dumpExpr(*b));
}

TEST(DumpExpr, EveryScalarFieldShowsUp) {
  // Changing any one field of an otherwise default Expr changes the dump, whatever the kind.
  const std::string base = dumpExpr(Expr{});
  auto differs = [&](auto mutate) {
    Expr e;
    mutate(e);
    return dumpExpr(e) != base;
  };
  EXPECT_TRUE(differs([](Expr& e) { e.kind = ExprKind::RealLit; }));
  EXPECT_TRUE(differs([](Expr& e) { e.uop = UnaryOp::Not; }));
  EXPECT_TRUE(differs([](Expr& e) { e.bop = BinaryOp::Caret; }));
  EXPECT_TRUE(differs([](Expr& e) { e.quant = QuantKind::Exists1; }));
  EXPECT_TRUE(differs([](Expr& e) { e.boolValue = true; }));
  EXPECT_TRUE(differs([](Expr& e) { e.leftClosed = false; }));
  EXPECT_TRUE(differs([](Expr& e) { e.rightClosed = false; }));
  EXPECT_TRUE(differs([](Expr& e) { e.text = "1"; }));
  EXPECT_TRUE(differs([](Expr& e) { e.raw = "'a'"; }));
  EXPECT_TRUE(differs([](Expr& e) { e.name = qname({"n"}); }));
  EXPECT_TRUE(differs([](Expr& e) { e.name.wildcard = true; }));
  EXPECT_TRUE(differs([](Expr& e) { e.field = name("f"); }));
  EXPECT_TRUE(differs([](Expr& e) { e.field.escaped = true; }));
  EXPECT_TRUE(differs([](Expr& e) { e.ops.push_back(nullptr); }));
  EXPECT_TRUE(differs([](Expr& e) { e.binders.push_back(Binder{name("x"), nullptr, {}}); }));
  EXPECT_TRUE(differs([](Expr& e) { e.lets.push_back(LetBinding{name("x"), nullptr, {}}); }));
  EXPECT_TRUE(differs([](Expr& e) { e.fields.push_back(name("f")); }));
  EXPECT_TRUE(differs([](Expr& e) { e.type = namedType("nat"); }));
  EXPECT_TRUE(differs([](Expr& e) { e.rows = 2; }));
  EXPECT_TRUE(differs([](Expr& e) { e.cols = 2; }));
}

TEST(DumpExpr, IntervalBoundsAndMatrixShape) {
  Expr iv;
  iv.kind = ExprKind::Interval;
  iv.leftClosed = false;
  iv.ops.push_back(intLit("0"));
  iv.ops.push_back(intLit("1"));
  EXPECT_EQ(dumpExpr(iv), "(Interval (] (IntLit \"0\") (IntLit \"1\"))");
  Expr m;
  m.kind = ExprKind::MatrixLit;
  m.rows = 1;
  m.cols = 2;
  m.ops.push_back(intLit("1"));
  m.ops.push_back(intLit("2"));
  EXPECT_EQ(dumpExpr(m), "(MatrixLit 1x2 (IntLit \"1\") (IntLit \"2\"))");
}

TEST(DumpExpr, StringLiteralsAreQuotedAndEscaped) {
  Expr s;
  s.kind = ExprKind::StringLit;
  s.text = "a\"b\n";
  s.raw = "\"a\\\"b\\n\"";  // the plain spelling: not dumped
  EXPECT_EQ(dumpExpr(s), R"((StringLit "a\"b\n"))");
  s.raw = "'a\"b\\n'";  // another spelling of the same value: dumped
  EXPECT_EQ(dumpExpr(s), R"((StringLit "a\"b\n" :raw "'a\"b\\n'"))");
}

TEST(DumpExpr, PostfixOperandFirst) {
  Expr f;
  f.kind = ExprKind::Field;
  f.field = name("x");
  f.ops.push_back(nameRef({"a"}));
  EXPECT_EQ(dumpExpr(f), "(Field (NameRef a) x)");
  Expr c;
  c.kind = ExprKind::Cast;
  c.type = namedType("real");
  c.ops.push_back(nameRef({"a"}));
  EXPECT_EQ(dumpExpr(c), "(Cast (NameRef a) (Named real))");
  Expr n;
  n.kind = ExprKind::Unary;
  n.ops.push_back(intLit("1"));
  EXPECT_EQ(dumpExpr(n), "(Unary - (IntLit \"1\"))");
}

TEST(DumpExpr, RecordAndLetPairs) {
  Expr r;
  r.kind = ExprKind::RecordLit;
  r.name = qname({"R"});
  r.fields = {name("f"), name("g")};
  r.ops.push_back(intLit("1"));
  r.ops.push_back(intLit("2"));
  EXPECT_EQ(dumpExpr(r), "(RecordLit R (f (IntLit \"1\")) (g (IntLit \"2\")))");
  r.ops.pop_back();  // an unpaired field stays visible
  EXPECT_EQ(dumpExpr(r), "(RecordLit R (f (IntLit \"1\")) :unpaired (g))");
  Expr l;
  l.kind = ExprKind::Let;
  l.lets.push_back(LetBinding{name("x"), intLit("1"), {}});
  l.ops.push_back(nameRef({"x"}));
  EXPECT_EQ(dumpExpr(l), "(Let (x (IntLit \"1\")) (NameRef x))");
}

TEST(DumpType, ShapesAndDifferences) {
  TypeExpr set;
  set.kind = TypeExprKind::Set;
  set.args.push_back(namedType("nat"));
  EXPECT_EQ(dumpType(set), "(Set (Named nat))");
  TypeExpr seq;
  seq.kind = TypeExprKind::Seq;
  seq.args.push_back(namedType("nat"));
  EXPECT_NE(dumpType(set), dumpType(seq));
  TypeExpr vec;
  vec.kind = TypeExprKind::Vector;
  vec.args.push_back(namedType("real"));
  vec.dims.push_back(intLit("3"));
  EXPECT_EQ(dumpType(vec), "(Vector (Named real) (IntLit \"3\"))");
}

TEST(DumpStmt, CommunicationForms) {
  Stmt s;
  s.kind = StmtKind::Comm;
  s.comm.event = name("e");
  EXPECT_EQ(dumpStmt(s), "(Comm (comm e))");
  s.send = true;
  EXPECT_EQ(dumpStmt(s), "(Comm send (comm e))");
  s.comm.kind = CommKind::Output;
  s.comm.value = intLit("1");
  EXPECT_EQ(dumpStmt(s), "(Comm send (comm e ! (IntLit \"1\")))");
  s.comm.kind = CommKind::Sync;
  EXPECT_EQ(dumpStmt(s), "(Comm send (comm e . (IntLit \"1\")))");
}

TEST(DumpStmt, EveryFieldShowsUp) {
  const std::string base = dumpStmt(Stmt{});
  auto differs = [&](auto mutate) {
    Stmt s;
    mutate(s);
    return dumpStmt(s) != base;
  };
  EXPECT_TRUE(differs([](Stmt& s) { s.kind = StmtKind::Reset; }));
  EXPECT_TRUE(differs([](Stmt& s) { s.children.push_back(std::make_unique<Stmt>()); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.expr = intLit("1"); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.comm.event = name("e"); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.comm.kind = CommKind::Input; }));
  EXPECT_TRUE(differs([](Stmt& s) { s.comm.inputVar = qname({"x"}); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.comm.filter = CommFilter{}; }));
  EXPECT_TRUE(differs([](Stmt& s) { s.send = true; }));
  EXPECT_TRUE(differs([](Stmt& s) { s.callee = qname({"op"}); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.args.push_back(intLit("1")); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.lhs.base = qname({"x"}); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.lhs.selectors.emplace_back(); }));
  EXPECT_TRUE(differs([](Stmt& s) { s.clock = name("C"); }));
}

TEST(DumpStmt, AssignmentSelectors) {
  Stmt s;
  s.kind = StmtKind::Assign;
  s.lhs.base = qname({"a"});
  LValueSelector f;
  f.field = name("x");
  s.lhs.selectors.push_back(std::move(f));
  LValueSelector i;
  i.isField = false;
  i.index.push_back(intLit("1"));
  s.lhs.selectors.push_back(std::move(i));
  s.expr = intLit("2");
  EXPECT_EQ(dumpStmt(s), "(Assign (lvalue a .x [ (IntLit \"1\") ]) (IntLit \"2\"))");
}

TEST(DumpStmt, CallArguments) {
  Stmt s;
  s.kind = StmtKind::Call;
  s.callee = qname({"p", "op"});
  EXPECT_EQ(dumpStmt(s), "(Call p::op)");
  s.args.push_back(intLit("1"));
  EXPECT_EQ(dumpStmt(s), "(Call p::op (IntLit \"1\"))");
}

TEST(DumpStmt, FilterBinderAndEmptyFilterDiffer) {
  Stmt a;
  a.kind = StmtKind::Comm;
  a.comm.event = name("e");
  a.comm.filter = CommFilter{};
  Stmt b;
  b.kind = StmtKind::Comm;
  b.comm.event = name("e");
  b.comm.filter = CommFilter{};
  b.comm.filter->hasBinder = true;
  b.comm.filter->binder = name("x");
  EXPECT_EQ(dumpStmt(a), "(Comm (comm e (filter _)))");
  EXPECT_EQ(dumpStmt(b), "(Comm (comm e (filter x = from _)))");
}

std::unique_ptr<File> fileWithTransition(std::unique_ptr<TransitionDecl> t) {
  auto stm = std::make_unique<StateMachineDecl>();
  stm->name = name("S");
  stm->items.push_back(std::move(t));
  auto f = std::make_unique<File>();
  f->items.push_back(std::move(stm));
  return f;
}

std::unique_ptr<TransitionDecl> transition() {
  auto t = std::make_unique<TransitionDecl>();
  t->name = name("t");
  t->from = name("a");
  t->to = name("b");
  return t;
}

TEST(DumpAst, FileLayout) {
  auto f = fileWithTransition(transition());
  f->package = qname({"p", "q"});
  EXPECT_EQ(dumpAst(*f), "(rct-file (package p::q)\n  (stm S\n    (transition t a -> b)))\n");
}

TEST(DumpAst, TransitionFlagsDiffer) {
  const std::string base = dumpAst(*fileWithTransition(transition()));
  auto differs = [&](auto mutate) {
    auto t = transition();
    mutate(*t);
    return dumpAst(*fileWithTransition(std::move(t))) != base;
  };
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.emptyTrigger = true; }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.trigger = Communication{}; }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.probability = intLit("1"); }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.resets.push_back(name("C")); }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.deadline = intLit("1"); }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.condition = intLit("1"); }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.conditionElse = true; }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.action = std::make_unique<Stmt>(); }));
  EXPECT_TRUE(differs([](TransitionDecl& t) { t.to.escaped = true; }));
}

std::string dumpAssertion(void (*mutate)(AssertionDecl&)) {
  auto a = std::make_unique<AssertionDecl>();
  a->name = name("a");
  a->lhs = qname({"M"});
  mutate(*a);
  File f;
  f.isAssertions = true;
  f.items.push_back(std::move(a));
  return dumpAst(f);
}

TEST(DumpAst, AssertionFieldsDiffer) {
  const std::string base = dumpAssertion([](AssertionDecl&) {});
  EXPECT_EQ(base, "(assertions-file\n  (assertion a default deadlock-free M -))\n");
  EXPECT_NE(base, dumpAssertion([](AssertionDecl& a) { a.trailingDot = true; }));
  EXPECT_NE(base, dumpAssertion([](AssertionDecl& a) { a.negated = true; }));
  EXPECT_NE(base, dumpAssertion([](AssertionDecl& a) { a.timing = Timing::Timed; }));
  EXPECT_NE(base, dumpAssertion([](AssertionDecl& a) { a.model = SemanticModel::Traces; }));
  EXPECT_NE(base, dumpAssertion([](AssertionDecl& a) { a.rhs = qname({"N"}); }));
  EXPECT_NE(base, dumpAssertion([](AssertionDecl& a) { a.with.emplace_back(); }));
  EXPECT_NE(dumpAssertion([](AssertionDecl& a) { a.with.emplace_back(); }),
            dumpAssertion([](AssertionDecl& a) {
              a.with.emplace_back();
              a.with.back().form = SetToForm::Assigned;
            }));
}

TEST(DumpAst, CspBlockTextIsVerbatim) {
  auto a = std::make_unique<CspBlock>();
  a->name = name("Spec");
  a->text = "\nP = STOP\n";
  File f;
  f.isAssertions = true;
  f.items.push_back(std::move(a));
  EXPECT_EQ(dumpAst(f), "(assertions-file\n  (csp default Spec (associated) \"\\nP = STOP\\n\"))\n");
}

TEST(DumpAst, GrammarFlagDiffers) {
  File a;
  File b;
  b.isAssertions = true;
  EXPECT_NE(dumpAst(a), dumpAst(b));
}

TEST(DumpAst, DeclarationFlagsDiffer) {
  auto dumpOne = [](ItemPtr item) {
    File f;
    f.items.push_back(std::move(item));
    return dumpAst(f);
  };
  auto event = [](bool broadcast) {
    auto e = std::make_unique<EventDecl>();
    e->name = name("e");
    e->broadcast = broadcast;
    return e;
  };
  EXPECT_NE(dumpOne(event(false)), dumpOne(event(true)));
  auto literal = [](bool parens) {
    auto en = std::make_unique<EnumDecl>();
    en->name = name("E");
    auto l = std::make_unique<EnumLiteralDecl>();
    l->name = name("L");
    l->hasParens = parens;
    en->literals.push_back(std::move(l));
    return en;
  };
  EXPECT_NE(dumpOne(literal(false)), dumpOne(literal(true)));
  auto record = [](bool datatype) {
    auto r = std::make_unique<RecordDecl>();
    r->name = name("R");
    r->isDatatype = datatype;
    return r;
  };
  EXPECT_NE(dumpOne(record(false)), dumpOne(record(true)));
  auto connection = [](bool async, bool mult) {
    auto c = std::make_unique<ConnectionDecl>();
    c->from = name("a");
    c->fromEvent = name("e");
    c->to = name("b");
    c->toEvent = name("f");
    c->async = async;
    c->mult = mult;
    return c;
  };
  EXPECT_EQ(dumpOne(connection(true, true)), "(rct-file\n  (connection \"\" a.e -> b.f async mult))\n");
  EXPECT_NE(dumpOne(connection(false, false)), dumpOne(connection(true, false)));
  EXPECT_NE(dumpOne(connection(false, false)), dumpOne(connection(false, true)));
}

}  // namespace
