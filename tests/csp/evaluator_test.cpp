#include "csp/helpers.h"
#include "csp/process_fixture.h"

namespace rc::csp::test {
namespace {

TEST(CspEvaluator, ArithmeticAndLogic) {
  Loaded l(
      "a = 7 / 2 + 7 % 3 * 2 - -1\n"
      "b = if a > 5 and not (a == 6) then 10 else 20\n"
      "c = true or (1 / 0 == 0)\n"
      "d = 2 <= 2 and 3 != 4\n");
  EXPECT_EQ(l.value("a"), "6");  // 3 + 1*2 + 1
  EXPECT_EQ(l.value("b"), "20");
  EXPECT_EQ(l.value("c"), "true");  // 'or' does not evaluate its right side
  EXPECT_EQ(l.value("d"), "true");
  EXPECT_FALSE(l.diags.hasErrors()) << l.firstMessage();
}

TEST(CspEvaluator, SetsAndSequences) {
  Loaded l(
      "s = union({0..2}, {5, 1})\n"
      "i = inter(s, {1, 2, 9})\n"
      "df = diff(s, {0})\n"
      "m = member(5, s) and not member(3, s)\n"
      "n = card(s)\n"
      "cp = { x * x | x <- {0..3}, x != 2 }\n"
      "q = <1, 2> ^ <x | x <- <3, 4>, x > 3>\n"
      "len = #q\n"
      "ss = Set({1, 2})\n"
      "U = Union({{1}, {2, 3}, {}})\n"
      "t = (1, true, {0})\n"
      "e = {}\n"
      "r = <2..4>\n"
      "hd = head(tail(<7, 8, 9>))\n");
  EXPECT_EQ(l.value("s"), "{0, 1, 2, 5}");
  EXPECT_EQ(l.value("i"), "{1, 2}");
  EXPECT_EQ(l.value("df"), "{1, 2, 5}");
  EXPECT_EQ(l.value("m"), "true");
  EXPECT_EQ(l.value("n"), "4");
  EXPECT_EQ(l.value("cp"), "{0, 1, 9}");
  EXPECT_EQ(l.value("q"), "<1, 2, 4>");
  EXPECT_EQ(l.value("len"), "3");
  EXPECT_EQ(l.value("ss"), "{{}, {1}, {1, 2}, {2}}");
  EXPECT_EQ(l.value("U"), "{1, 2, 3}");
  EXPECT_EQ(l.value("t"), "(1, true, {0})");
  EXPECT_EQ(l.value("e"), "{}");
  EXPECT_EQ(l.value("r"), "<2, 3, 4>");
  EXPECT_EQ(l.value("hd"), "8");
  EXPECT_FALSE(l.diags.hasErrors()) << l.firstMessage();
}

TEST(CspEvaluator, DatatypesAndDottedValues) {
  Loaded l(
      "datatype D = A | B.{0..1}\n"
      "all = D\n"
      "b1 = B.1\n"
      "isB(B.x) = x\n"
      "isB(A) = -1\n"
      "r = (isB(B.1), isB(A))\n");
  EXPECT_EQ(l.value("all"), "{A, B.0, B.1}");
  EXPECT_EQ(l.value("b1"), "B.1");
  EXPECT_EQ(l.value("r"), "(1, -1)");
  EXPECT_FALSE(l.diags.hasErrors()) << l.firstMessage();
}

TEST(CspEvaluator, FunctionsRecursionLetLambda) {
  Loaded l(
      "fact(0) = 1\n"
      "fact(n) = n * fact(n - 1)\n"
      "f5 = fact(5)\n"
      "rev(<>) = <>\n"
      "rev(<x> ^ xs) = rev(xs) ^ <x>\n"
      "r = rev(<1, 2, 3>)\n"
      "last(xs ^ <x>) = x\n"
      "l3 = last(<4, 5, 6>)\n"
      "minOf(<x> ^ xs) =\n"
      "  let m(<>, n) = n\n"
      "      m(<y> ^ ys, n) = if y < n then m(ys, y) else m(ys, n)\n"
      "  within m(xs, x)\n"
      "mn = minOf(<3, 1, 2>)\n"
      "sq = (\\ x @ x * x)(7)\n"
      "ap(g, x) = g(x)\n"
      "twice = ap(\\ y @ y + y, 4)\n");
  EXPECT_EQ(l.value("f5"), "120");
  EXPECT_EQ(l.value("r"), "<3, 2, 1>");
  EXPECT_EQ(l.value("l3"), "6");
  EXPECT_EQ(l.value("mn"), "1");
  EXPECT_EQ(l.value("sq"), "49");
  EXPECT_EQ(l.value("twice"), "8");
  EXPECT_FALSE(l.diags.hasErrors()) << l.firstMessage();
}

TEST(CspEvaluator, BoundedHelpersClipToTheFirstOperand) {
  Loaded l(
      "nametype core_nat = {0..2}\n"
      "p = (Plus(1, 1, core_nat), Plus(2, 1, core_nat))\n"
      "m = (Minus(2, 1, core_nat), Minus(0, 1, core_nat))\n"
      "x = (Mult(2, 2, core_nat), Div(2, 2, core_nat), Modulus(2, 2, core_nat), Neg(1, { -2..2}), Neg(1, core_nat))\n");
  EXPECT_EQ(l.value("p"), "(2, 2)");
  EXPECT_EQ(l.value("m"), "(1, 0)");
  EXPECT_EQ(l.value("x"), "(2, 1, 0, -1, 1)");
  EXPECT_FALSE(l.diags.hasErrors()) << l.firstMessage();
  auto v = l.eval.call("Plus", {Value::integer(1), Value::integer(5), Value::set({Value::integer(1)})});
  ASSERT_TRUE(v);
  EXPECT_EQ(toString(*v), "1");
}

TEST(CspEvaluator, LaterDefinitionsOverride) {
  Loaded l("nametype core_nat = {0..2}\nPlus(a, b, T) = 99\nv = Plus(1, 1, core_nat)\n");
  EXPECT_EQ(l.value("v"), "99");
  SourceManager sm;
  FileId f = sm.addBuffer("more.csp", "nametype core_nat = {0..3}\n");
  Script more = parseScript(f, sm.text(f), 0, l.diags);
  l.eval.load(more);
  EXPECT_EQ(l.value("core_nat"), "{0, 1, 2, 3}");
}

TEST(CspEvaluator, CallerDefinedNames) {
  Loaded l("nametype T = union(Pkg_T, {9})\n");
  l.eval.define("Pkg_T", Value::set({Value::integer(1), Value::integer(2)}));
  EXPECT_EQ(l.value("T"), "{1, 2, 9}");
  EXPECT_TRUE(l.eval.defines("Pkg_T"));
  EXPECT_FALSE(l.diags.hasErrors());
}

TEST(CspEvaluator, ErrorsAreDiagnosticsWithRanges) {
  Loaded l(
      "a = 1 + undefinedName\n"
      "b = 1 + true\n"
      "c = 4 / (2 - 2)\n"
      "d = d + 1\n"
      "f(<>) = 0\n"
      "g = f(<1>)\n");
  EXPECT_EQ(l.value("a"), "<error>");
  ASSERT_EQ(l.diags.all().size(), 1u);
  EXPECT_EQ(l.diags.all()[0].code, "CSPEVAL");
  EXPECT_EQ(l.firstMessage(), "'undefinedName' is not defined");
  EXPECT_EQ(l.firstPos().line, 1u);
  EXPECT_EQ(l.firstPos().column, 9u);
  EXPECT_EQ(l.value("b"), "<error>");
  EXPECT_NE(l.diags.all()[1].message.find("must be an integer, but it is a boolean"), std::string::npos);
  EXPECT_EQ(l.value("c"), "<error>");
  EXPECT_EQ(l.diags.all()[2].message, "division by zero (4/0)");
  EXPECT_EQ(l.sm.lineCol(l.file, l.diags.all()[2].range.begin).column, 5u);
  EXPECT_EQ(l.value("d"), "<error>");
  EXPECT_EQ(l.diags.all()[3].message, "the definition of 'd' depends on itself");
  EXPECT_EQ(l.value("g"), "<error>");
  EXPECT_NE(l.diags.all()[4].message.find("no definition of 'f' with 1 parameter(s) matches (<1>)"), std::string::npos);
}

TEST(CspEvaluator, UnboundedRecursionStopsWithADiagnostic) {
  Loaded l("loop(n) = loop(n + 1) + 1\nv = loop(0)\n");
  EXPECT_EQ(l.value("v"), "<error>");
  ASSERT_EQ(l.diags.all().size(), 1u);
  EXPECT_NE(l.firstMessage().find("evaluation nested too deeply"), std::string::npos);
  EXPECT_EQ(l.firstPos().line, 1u);
  // The evaluator stays usable afterwards.
  EXPECT_EQ(l.value("v"), "<error>");
}

TEST(CspEvaluator, ModeratelyDeepRecursionWorks) {
  Loaded l("sum(0) = 0\nsum(n) = n + sum(n - 1)\nv = sum(200)\n");
  EXPECT_EQ(l.value("v"), "20100");
  EXPECT_FALSE(l.diags.hasErrors()) << l.firstMessage();
}

TEST(CspEvaluator, ProcessesAreKeptUnparsed) {
  Loaded l("P = a -> STOP\nQ(x) = P \\ {a}\nk = card({1})\n");
  ASSERT_EQ(l.script.decls.size(), 3u);
  EXPECT_EQ(l.script.decls[0].kind, Decl::Kind::UnparsedProcess);
  EXPECT_EQ(l.script.decls[1].kind, Decl::Kind::UnparsedProcess);
  EXPECT_EQ(l.script.decls[1].rawText, "P \\ {a}");
  EXPECT_EQ(l.value("k"), "1");
}

}  // namespace
}  // namespace rc::csp::test

namespace rc::csp::test {
namespace {

// `{e | x : S}`: the generator form RoboTool's core_timed_defs.csp writes (`order = {(x,ref.x) |
// x:union(Sigma,{tock,tick})}`), the same as `x <- S`.
TEST(CspEvaluator, ColonGeneratorsAreGenerators) {
  Loaded l("A = {(x, x + 1) | x : {1, 2}}\nB = <x * 2 | x : <1, 2>, x > 1>\n");
  ASSERT_TRUE(l.diags.all().empty()) << l.firstMessage();
  EXPECT_EQ(l.value("A"), "{(1, 2), (2, 3)}");
  EXPECT_EQ(l.value("B"), "<4>");
}

}  // namespace
}  // namespace rc::csp::test

namespace rc::csp::test {
namespace {

// `{||}` and `{| |}`: RoboTool's generated CSP writes them for empty channel sets.
TEST(CspEvaluator, EmptyEnumeratedSetIsEmpty) {
  ProcessFixture f("channel a\nA = {||}\nB = {| |}\nP = (a -> STOP) \\ A\n");
  EXPECT_FALSE(f.diags.hasErrors()) << f.messages();
  EXPECT_EQ(f.traces("P", 1), "<> | a");
}

}  // namespace
}  // namespace rc::csp::test
