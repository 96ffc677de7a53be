// The canonical printer: exact layout of every expression, statement and declaration form, and
// print → parse gives back the same tree (equal dumps), and printing twice gives the same text.
#include <gtest/gtest.h>

#include "syntax/ast_dump.h"
#include "syntax/parser.h"
#include "syntax/printer.h"

namespace {

using namespace rc;

struct Parsed {
  SourceManager sm;
  DiagnosticEngine diags;
  std::unique_ptr<ast::File> file;
  std::string errors;  // rendered, for failure messages
};

std::unique_ptr<Parsed> parseText(const std::string& text, bool assertions) {
  auto p = std::make_unique<Parsed>();
  FileId id = p->sm.addBuffer(assertions ? "test.assertions" : "test.rct", text);
  p->file = parse(p->sm, id, p->diags, ParseOptions{assertions});
  for (const auto& d : p->diags.all())
    if (d.severity == Severity::Error) p->errors += renderText(p->sm, d);
  return p;
}

// Prints `text` and checks the round trip; returns the printed text ("" on a parse error).
std::string format(const std::string& text, bool assertions = false) {
  auto first = parseText(text, assertions);
  EXPECT_EQ(first->errors, "") << "input:\n" << text;
  if (!first->file || !first->errors.empty()) return "";
  std::string printed = printFile(*first->file);
  auto second = parseText(printed, assertions);
  EXPECT_EQ(second->errors, "") << "printed:\n" << printed;
  if (!second->file) return printed;
  EXPECT_EQ(dumpAst(*second->file), dumpAst(*first->file)) << "printed:\n" << printed;
  EXPECT_EQ(printFile(*second->file), printed) << "printing is not idempotent";
  return printed;
}

std::string formatAssertions(const std::string& text) { return format(text, true); }

// The printed form of one expression, placed in a precondition.
std::string expr(const std::string& e) {
  std::string out = format("function f(x : int) : int { precondition " + e + " }");
  const std::string head = "function f(x : int) : int {\n    precondition ";
  if (out.rfind(head, 0) != 0) return "<unexpected layout>\n" + out;
  return out.substr(head.size(), out.size() - head.size() - std::string("\n}\n").size());
}

// The printed form of one statement, placed in an entry action.
std::string stmt(const std::string& s) {
  std::string out = format("stm S { state A { entry " + s + " } }");
  const std::string head = "stm S {\n    state A {\n        entry ";
  if (out.rfind(head, 0) != 0) return "<unexpected layout>\n" + out;
  return out.substr(head.size(), out.size() - head.size() - std::string("\n    }\n}\n").size());
}

// The printed form of one type, as a variable's type.
std::string type(const std::string& t) {
  std::string out = format("stm S { var v : " + t + " }");
  const std::string head = "stm S {\n    var v : ";
  if (out.rfind(head, 0) != 0) return "<unexpected layout>\n" + out;
  return out.substr(head.size(), out.size() - head.size() - std::string("\n}\n").size());
}

TEST(PrintExpr, Literals) {
  EXPECT_EQ(expr("42"), "42");
  EXPECT_EQ(expr("1.50"), "1.50");
  EXPECT_EQ(expr("true"), "true");
  EXPECT_EQ(expr("false"), "false");
  EXPECT_EQ(expr("\"a\\\"b\""), "\"a\\\"b\"");
  EXPECT_EQ(expr("'single'"), "'single'");
}

TEST(PrintExpr, NamesAndEnumLiterals) {
  EXPECT_EQ(expr("x"), "x");
  EXPECT_EQ(expr("a :: b"), "a::b");
  EXPECT_EQ(expr("Dir :: left"), "Dir::left");
  EXPECT_EQ(expr("^state"), "^state");
  EXPECT_EQ(expr("^P"), "^P");
}

TEST(PrintExpr, UnaryAndBinary) {
  EXPECT_EQ(expr("- 1"), "-1");
  EXPECT_EQ(expr("- - 1"), "- -1");
  EXPECT_EQ(expr("-(a+b)"), "-(a + b)");
  EXPECT_EQ(expr("not x==1"), "not x == 1");
  EXPECT_EQ(expr("a iff b"), "a iff b");
  EXPECT_EQ(expr("a=>b"), "a => b");
  EXPECT_EQ(expr("a\\/b/\\c"), "a \\/ b /\\ c");
  EXPECT_EQ(expr("a!=b"), "a != b");
  EXPECT_EQ(expr("a<b"), "a < b");
  EXPECT_EQ(expr("a<=b"), "a <= b");
  EXPECT_EQ(expr("a>b"), "a > b");
  EXPECT_EQ(expr("a>=b"), "a >= b");
  EXPECT_EQ(expr("a in s"), "a in s");
  EXPECT_EQ(expr("a-b+c"), "a - b + c");
  EXPECT_EQ(expr("a*b/c%d"), "a * b / c % d");
  EXPECT_EQ(expr("a cat b"), "a cat b");
  EXPECT_EQ(expr("a ^ b"), "a ^ b");  // `a^b` would lex `^b` as an escaped name
  EXPECT_EQ(expr("(a+b)*c"), "(a + b) * c");
}

TEST(PrintExpr, BinderForms) {
  EXPECT_EQ(expr("forall y:nat, z:int @ y > z"), "forall y : nat, z : int @ y > z");
  EXPECT_EQ(expr("exists y:nat | y > 1 @ y < 3"), "exists y : nat | y > 1 @ y < 3");
  EXPECT_EQ(expr("exists1 y:nat @ true"), "exists1 y : nat @ true");
  EXPECT_EQ(expr("(lambda y:nat @ y + 1)(2) == 3"), "(lambda y : nat @ y + 1)(2) == 3");
  EXPECT_EQ(expr("(the y:nat | y > 1 @ y) == 2"), "(the y : nat | y > 1 @ y) == 2");
  EXPECT_EQ(expr("let a == 1, b == 2 @ a + b"), "let a == 1, b == 2 @ a + b");
  EXPECT_EQ(expr("(if a then 1 else 2 end) + 1"), "(if a then 1 else 2 end) + 1");
}

TEST(PrintExpr, PostfixForms) {
  EXPECT_EQ(expr("x as real"), "x as real");
  EXPECT_EQ(expr("x is nat"), "x is nat");
  EXPECT_EQ(expr("p . x"), "p.x");
  EXPECT_EQ(expr("a[1].x"), "a[1].x");
  EXPECT_EQ(expr("m[1 , 2]"), "m[1, 2]");
  EXPECT_EQ(expr("f(x).y"), "f(x).y");
  EXPECT_EQ(expr("f()"), "f()");
  EXPECT_EQ(expr("(a.x)[1]"), "(a.x)[1]");
}

TEST(PrintExpr, BracketForms) {
  EXPECT_EQ(expr("R(|x=1,y=2|)"), "R(| x = 1, y = 2 |)");
  EXPECT_EQ(expr("(|1,2|)"), "(| 1, 2 |)");
  EXPECT_EQ(expr("[0,1]"), "[0, 1]");
  EXPECT_EQ(expr("[0,1)"), "[0, 1)");
  EXPECT_EQ(expr("(0,1]"), "(0, 1]");
  EXPECT_EQ(expr("(0,1)"), "(0, 1)");
  EXPECT_EQ(expr("< >"), "<>");
  EXPECT_EQ(expr("<1, a+b>"), "<1, a + b>");
  EXPECT_EQ(expr("<(a<b)>"), "<(a < b)>");
  EXPECT_EQ(expr("< {1}>"), "< {1}>");  // `<{` is the deadline token
  EXPECT_EQ(expr("{ }"), "{}");
  EXPECT_EQ(expr("{1,2}"), "{1, 2}");
  EXPECT_EQ(expr("{1 to 3}"), "{1 to 3}");
  EXPECT_EQ(expr("{y:nat | y > 1 @ y * 2}"), "{y : nat | y > 1 @ y * 2}");
  EXPECT_EQ(expr("[|1,2,3|]"), "[| 1, 2, 3 |]");
  EXPECT_EQ(expr("[|1,2;3,4|]"), "[| 1, 2; 3, 4 |]");
  EXPECT_EQ(expr("inverse(m)"), "inverse(m)");
  EXPECT_EQ(expr("transpose(m)"), "transpose(m)");
}

TEST(PrintExpr, TimeAndSpecialNames) {
  EXPECT_EQ(expr("since(C) > 1"), "since(C) > 1");
  EXPECT_EQ(expr("sinceEntry(S :: A) >= 2"), "sinceEntry(S::A) >= 2");
  std::string out = format("function f(x : int) : int { postcondition result == x }");
  EXPECT_EQ(out, "function f(x : int) : int {\n    postcondition result == x\n}\n");
}

TEST(PrintType, EveryForm) {
  EXPECT_EQ(type("nat"), "nat");
  EXPECT_EQ(type("p :: T"), "p::T");
  EXPECT_EQ(type("Set(nat)"), "Set(nat)");
  EXPECT_EQ(type("Seq( Seq(real) )"), "Seq(Seq(real))");
  EXPECT_EQ(type("nat*real*int"), "nat * real * int");
  EXPECT_EQ(type("nat->real->int"), "nat -> real -> int");
  EXPECT_EQ(type("nat<->real"), "nat <-> real");
  EXPECT_EQ(type("(nat->real)*int"), "(nat -> real) * int");
  EXPECT_EQ(type("vector(real,3)"), "vector(real, 3)");
  EXPECT_EQ(type("matrix(real,2,N)"), "matrix(real, 2, N)");
  std::string out = format("function card(A : Set(?X)) : nat { }");
  EXPECT_EQ(out, "function card(A : Set(?X)) : nat { }\n");
}

TEST(PrintStmt, EveryForm) {
  EXPECT_EQ(stmt("skip"), "skip");
  EXPECT_EQ(stmt("a ; b;c"), "a; b; c");
  EXPECT_EQ(stmt("send e"), "send e");
  EXPECT_EQ(stmt("e?x"), "e ? x");
  EXPECT_EQ(stmt("e!1"), "e ! 1");
  EXPECT_EQ(stmt("e!(a+b)"), "e ! (a + b)");
  EXPECT_EQ(stmt("e!f(x)"), "e ! f(x)");
  EXPECT_EQ(stmt("e.1"), "e . 1");
  EXPECT_EQ(stmt("send e ! Dir::left"), "send e ! Dir::left");
  EXPECT_EQ(stmt("op(1 , x)"), "op(1, x)");
  EXPECT_EQ(stmt("I::op()"), "I::op()");
  EXPECT_EQ(stmt("x=1"), "x = 1");
  EXPECT_EQ(stmt("i.p[3].q = 1"), "i.p[3].q = 1");
  EXPECT_EQ(stmt("m[1,2] = 0"), "m[1, 2] = 0");
  EXPECT_EQ(stmt("(a;b)"), "(a; b)");
  EXPECT_EQ(stmt("wait(3)"), "wait(3)");
  EXPECT_EQ(stmt("wait([0,b])"), "wait([0, b])");
  EXPECT_EQ(stmt("#C"), "# C");
  EXPECT_EQ(stmt("e!1 <{0}"), "e ! 1 <{ 0 }");
  EXPECT_EQ(stmt("a; b <{ 1 }"), "a; b <{ 1 }");
  EXPECT_EQ(stmt("if x > 0 then a else b ; c end"), "if x > 0 then a else b; c end");
  EXPECT_EQ(stmt("if x then a end"), "if x then a end");
  EXPECT_EQ(stmt("x = if a then 1 else 2 end"), "x = if a then 1 else 2 end");
}

TEST(PrintDecl, PackageImportsAndTypes) {
  EXPECT_EQ(format("package a :: b import x::* import y::Z type T type U "
                   "datatype P { x : real y : real } record Q { z : nat } "
                   "enumeration Dir { left right EM(real, nat) Empty() }"),
            "package a::b\n"
            "\n"
            "import x::*\n"
            "import y::Z\n"
            "\n"
            "type T\n"
            "type U\n"
            "\n"
            "datatype P {\n"
            "    x : real\n"
            "    y : real\n"
            "}\n"
            "\n"
            "record Q {\n"
            "    z : nat\n"
            "}\n"
            "\n"
            "enumeration Dir {\n"
            "    left\n"
            "    right\n"
            "    EM(real, nat)\n"
            "    Empty()\n"
            "}\n");
}

TEST(PrintDecl, DiagramHeaderKept) {
  EXPECT_EQ(format("diagram D stm S { initial i }"),
            "diagram D\n\nstm S {\n    initial i\n}\n");
}

TEST(PrintDecl, InterfacesAndPlatforms) {
  EXPECT_EQ(format("interface I { event e : nat event f _broadcast event g var x : nat, y : real = 1 "
                   "const c : nat clock C } interface O { move(lv : real, av : real) stop() [terminates] }"
                   " robotic platform Bot { uses I provides O requires R }"),
            "interface I {\n"
            "    event e : nat\n"
            "    event f\n"
            "    _broadcast event g\n"
            "    var x : nat, y : real = 1\n"
            "    const c : nat\n"
            "    clock C\n"
            "}\n"
            "\n"
            "interface O {\n"
            "    move(lv : real, av : real)\n"
            "    stop() [terminates]\n"
            "}\n"
            "\n"
            "robotic platform Bot {\n"
            "    uses I\n"
            "    provides O\n"
            "    requires R\n"
            "}\n");
}

TEST(PrintDecl, ControllersAndModules) {
  EXPECT_EQ(format("controller C { uses I sref s = p::S opref o = Op "
                   "connection C on e to s on e connection s on f to C on f (_async) [ mult ] "
                   "operation Op(a : nat) { terminates precondition a > 0 initial i final f "
                   "transition t { from i to f } } } "
                   "module M { rref rp = Bot cref c = C connection rp on e to c on e ( _async ) }"),
            "controller C {\n"
            "    uses I\n"
            "    sref s = p::S\n"
            "    opref o = Op\n"
            "    connection C on e to s on e\n"
            "    connection s on f to C on f (_async) [mult]\n"
            "    operation Op(a : nat) {\n"
            "        terminates\n"
            "        precondition a > 0\n"
            "        initial i\n"
            "        final f\n"
            "        transition t {\n"
            "            from i to f\n"
            "        }\n"
            "    }\n"
            "}\n"
            "\n"
            "module M {\n"
            "    rref rp = Bot\n"
            "    cref c = C\n"
            "    connection rp on e to c on e (_async)\n"
            "}\n");
}

TEST(PrintDecl, StateMachineBodies) {
  EXPECT_EQ(format("stm S { initial i junction j probabilistic p final f "
                   "state A { entry a during b exit c initial k state B { } transition u { from k to B } } "
                   "transition t { from A to B trigger e ? x # C # D <{ 1 } condition x > 0 action y = x } "
                   "transition t2 { from p to A probability 0.5 } "
                   "transition t3 { from j to A condition else } "
                   "transition t4 { from A to f # C condition since(C) > 1 } }"),
            "stm S {\n"
            "    initial i\n"
            "    junction j\n"
            "    probabilistic p\n"
            "    final f\n"
            "    state A {\n"
            "        entry a\n"
            "        during b\n"
            "        exit c\n"
            "        initial k\n"
            "        state B { }\n"
            "        transition u {\n"
            "            from k to B\n"
            "        }\n"
            "    }\n"
            "    transition t {\n"
            "        from A to B\n"
            "        trigger e ? x\n"
            "        # C\n"
            "        # D\n"
            "        <{ 1 }\n"
            "        condition x > 0\n"
            "        action y = x\n"
            "    }\n"
            "    transition t2 {\n"
            "        from p to A\n"
            "        probability 0.5\n"
            "    }\n"
            "    transition t3 {\n"
            "        from j to A\n"
            "        condition else\n"
            "    }\n"
            "    transition t4 {\n"
            "        from A to f\n"
            "        # C\n"
            "        condition since(C) > 1\n"
            "    }\n"
            "}\n");
}

TEST(PrintDecl, EmptyTriggerKept) {
  EXPECT_EQ(format("stm S { transition t { from a to b trigger condition x } "
                   "transition u { from a to b trigger } }"),
            "stm S {\n"
            "    transition t {\n"
            "        from a to b\n"
            "        trigger\n"
            "        condition x\n"
            "    }\n"
            "    transition u {\n"
            "        from a to b\n"
            "        trigger\n"
            "    }\n"
            "}\n");
}

TEST(PrintDecl, TriggerFilters) {
  EXPECT_EQ(format("stm S { transition t { from a to b trigger e[| x = from | x > 1 |] } "
                   "transition u { from a to b trigger e[| to == 1 |] ? v } }"),
            "stm S {\n"
            "    transition t {\n"
            "        from a to b\n"
            "        trigger e[| x = from | x > 1 |]\n"
            "    }\n"
            "    transition u {\n"
            "        from a to b\n"
            "        trigger e[| to == 1 |] ? v\n"
            "    }\n"
            "}\n");
}

TEST(PrintDecl, FunctionsWithConditions) {
  EXPECT_EQ(format("function f(a : nat, b : Seq(nat)) : nat { precondition a > 0 postcondition result == a }"),
            "function f(a : nat, b : Seq(nat)) : nat {\n"
            "    precondition a > 0\n"
            "    postcondition result == a\n"
            "}\n");
}

TEST(PrintDecl, KeywordNamesAreEscaped) {
  EXPECT_EQ(format("stm ^stm { var ^state : nat state ^end { entry ^state = 1 } }"),
            "stm ^stm {\n"
            "    var ^state : nat\n"
            "    state ^end {\n"
            "        entry ^state = 1\n"
            "    }\n"
            "}\n");
}

TEST(PrintDecl, CommentsAreDropped) {
  EXPECT_EQ(format("// header\nstm S { /* body */ initial i // end\n }"), "stm S {\n    initial i\n}\n");
}

TEST(PrintAssertions, UnaryForms) {
  EXPECT_EQ(formatAssertions("import p::* timed assertion a : M is deadlock-free "
                             "untimed assertion b : M is not divergence-free "
                             "assertion c : M is deterministic assertion d : M is timelock-free "
                             "assertion e : M terminates assertion f : M does not terminate."),
            "import p::*\n"
            "\n"
            "timed assertion a : M is deadlock-free\n"
            "untimed assertion b : M is not divergence-free\n"
            "assertion c : M is deterministic\n"
            "assertion d : M is timelock-free\n"
            "assertion e : M terminates\n"
            "assertion f : M does not terminate.\n");
}

TEST(PrintAssertions, BinaryForms) {
  EXPECT_EQ(formatAssertions("assertion a : M refines N in the traces model "
                             "assertion b : M does not refine N in the failures model "
                             "assertion c : M equals N in the failures divergences model "
                             "assertion d : M is not equal to N in the tick-tock model "
                             "assertion e : S :: A is reachable in M "
                             "assertion f : S::B is not reachable in M "
                             "assertion g : clock S::C is initialised "
                             "assertion h : clock C is not initialised"),
            "assertion a : M refines N in the traces model\n"
            "assertion b : M does not refine N in the failures model\n"
            "assertion c : M equals N in the failures divergences model\n"
            "assertion d : M is not equal to N in the tick-tock model\n"
            "assertion e : S::A is reachable in M\n"
            "assertion f : S::B is not reachable in M\n"
            "assertion g : clock S::C is initialised\n"
            "assertion h : clock C is not initialised\n");
}

TEST(PrintAssertions, WithClauses) {
  EXPECT_EQ(formatAssertions("assertion a : M is deadlock-free with constant ^P of C set to 0 "
                             "assertion b : M is deadlock-free with constant x of C assigned 1 and "
                             "parameter y of Op with value 2. "
                             "assertion c : M is deadlock-free with constant x of C set to 1, "
                             "constant y of C set to 2, and constant z of C set to -3"),
            "assertion a : M is deadlock-free with constant ^P of C set to 0\n"
            "assertion b : M is deadlock-free with constant x of C assigned 1 and parameter y of Op "
            "with value 2.\n"
            "assertion c : M is deadlock-free with constant x of C set to 1, constant y of C set to 2 "
            "and constant z of C set to -3\n");
}

TEST(PrintAssertions, CspBlocksVerbatim) {
  EXPECT_EQ(formatAssertions("timed csp Spec associated to M, N csp-begin\nSpec = STOP -- c\n  csp-end\n"
                             "csp Other csp-begin P = SKIP csp-end\n"
                             "untimed assertion a : M refines Spec"),
            "timed csp Spec associated to M, N csp-begin\nSpec = STOP -- c\n  csp-end\n"
            "\n"
            "csp Other csp-begin P = SKIP csp-end\n"
            "\n"
            "untimed assertion a : M refines Spec\n");
}

TEST(PrintAssertions, Instantiate) {
  EXPECT_EQ(formatAssertions("instantiate p::T as nat"), "instantiate p::T as nat\n");
}

TEST(PrintFile, IdempotentOnCanonicalText) {
  const std::string canonical =
      "package demo\n"
      "\n"
      "import sequence_toolkit::*\n"
      "\n"
      "stm Avoid {\n"
      "    var side : nat\n"
      "    initial i0\n"
      "    state Driving {\n"
      "        entry move(speed, 0); wait(1)\n"
      "    }\n"
      "    transition t0 {\n"
      "        from i0 to Driving\n"
      "    }\n"
      "}\n";
  EXPECT_EQ(format(canonical), canonical);
}

}  // namespace
