// Expression evaluation: saturating arithmetic through the static types, logic, sets,
// sequences, records, quantifiers, lambdas and every toolkit function on small values.
#include "helpers.h"

namespace rc::semantics::test {
namespace {

TEST(Evaluate, SaturationIsNotAssociativeAndNotCommutative) {
  Fixture f(machineModel(
      "const a : nat = 2\nconst b : nat = 1\n"
      "const ab : nat = a + b\nconst ba : nat = b + a\n"
      "const left : int = (a + b) - b\nconst right : int = a + (b - b)\n"
      "const m : nat = a * a\nconst neg : int = -a\nconst sub : int = b - a\n"),
            "", boundsRequest({{"core_nat", "{0..2}"}, {"core_int", "{ -2..2}"}}));
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_NE(f.inst, nullptr);
  EXPECT_EQ(f.value("ab"), "2");    // 3 is outside {0..2}: the left operand stays
  EXPECT_EQ(f.value("ba"), "1");
  EXPECT_EQ(f.value("left"), "1");  // (2 + 1) - 1 = 2 - 1
  EXPECT_EQ(f.value("right"), "2");
  EXPECT_EQ(f.value("m"), "2");
  EXPECT_EQ(f.value("neg"), "-2");
  EXPECT_EQ(f.value("sub"), "-1");
}

TEST(Evaluate, DefaultBoundsHoldWhatConstantExpressionsCompute) {
  // With no bound given, the defaults widen to the values constant expressions compute with
  // ordinary arithmetic (2 + 1, 2 * 2 and -(2 * 3)), so none of these saturates.
  Fixture f(machineModel("const a : nat = 2\nconst b : nat = 1\nconst ab : nat = a + b\n"
                         "const m : nat = a * a\nconst neg : int = -(a * 3)\n"));
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("ab"), "3");
  EXPECT_EQ(f.value("m"), "4");
  EXPECT_EQ(f.value("neg"), "-6");
  EXPECT_EQ(f.inst->bounds().natMax, 6);
  EXPECT_EQ(f.inst->bounds().intMin, -6);
}

TEST(Evaluate, ModulusTakesTheSignOfTheDivisor) {
  // RoboTool's CSP computes `%` as FDR does: -3 % 2 = 1, 7 % -3 = -2, -7 % -3 = -1; `/`
  // truncates: 7 / -2 = -3.
  Fixture f(machineModel("const p : int = -3 % 2\nconst q : int = 7 % -3\nconst r : int = -7 % -3\n"
                         "const s : real = 7 / -2\nconst t : int = 7 % 3\n"),
            "", boundsRequest({{"core_int", "{ -9..9}"}}));
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("p"), "1");
  EXPECT_EQ(f.value("q"), "-2");
  EXPECT_EQ(f.value("r"), "-1");
  EXPECT_EQ(f.value("s"), "-3");
  EXPECT_EQ(f.value("t"), "1");
}

// FDR stops on RoboTool's `Div(e1, 0, T)` (it computes e1/0): an error, not a value
// (decisions.md 41). It used to divide by 1.
TEST(Evaluate, DivisionByZeroIsAnError) {
  Fixture f(machineModel("const z : nat = 0\nconst two : nat = 2\nconst d : real = two / z\n"
                         "const r : nat = two % z\nconst q : real = two / two\n"));
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("d"), "<error: division by zero (2, 0)>");
  EXPECT_EQ(f.value("r"), "<error: modulus by zero (2, 0)>");
  EXPECT_EQ(f.value("q"), "1");
}

TEST(Evaluate, ConcreteDomainHasNoSaturationAndRejectsDivisionByZero) {
  InstantiationRequest req;
  req.domain = DomainKind::Concrete;
  Fixture f(machineModel("const a : nat = 2\nconst b : nat = a + a * a\nconst z : nat = 0\n"
                         "const d : real = a / z\nconst h : real = 1.5 + a\n"),
            "", req);
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("b"), "6");
  EXPECT_EQ(f.value("h"), "3.5");
  Value v;
  std::string why;
  EXPECT_EQ(f.eval("d", v, &why), EvalStatus::Error);
  EXPECT_NE(why.find("division by zero"), std::string::npos) << why;
}

TEST(Evaluate, LogicComparisonsAndConditionals) {
  Fixture f(machineModel(
      "const t : boolean = 1 < 2 /\\ not (2 <= 1) \\/ false\n"
      "const i : boolean = false => (1 / 0 == 1)\n"
      "const e : boolean = (true <=> false)\n"
      "const c : nat = if 1 == 2 then 1 else 2 end\n"
      "const l : nat = let x == 1, y == x + 1 @ y\n"));
  EXPECT_EQ(f.value("t"), "true");
  EXPECT_EQ(f.value("i"), "true");
  EXPECT_EQ(f.value("c"), "2");
  EXPECT_EQ(f.value("l"), "2");
}

TEST(Evaluate, SetsSequencesTuplesRecordsEnums) {
  Fixture f(machineModel(
      "const s : Set(nat) = {2, 1, 2}\nconst in1 : boolean = 1 in {1, 2}\n"
      "const r : Set(int) = {0 to 2}\n"
      "const q : Seq(nat) = <1, 2> cat <0>\nconst q2 : Seq(nat) = <1> ^ <2>\n"
      "const ix : nat = <2, 1>[2]\nconst bad : nat = <2, 1>[3]\n"
      "const tp : nat = (| 1, 2 |)[2]\n"
      "const rec : R = R(| y = 1 |)\nconst fx : nat = R(| x = 2, y = 1 |).x\n"
      "const el : Loc = Loc::right\nconst el2 : Loc = left\n",
      "enumeration Loc { left right }\nrecord R { x : nat y : nat }\n"));
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("s"), "{1, 2}");
  EXPECT_EQ(f.value("in1"), "true");
  EXPECT_EQ(f.value("r"), "{0, 1, 2}");
  EXPECT_EQ(f.value("q"), "<1, 2, 0>");
  EXPECT_EQ(f.value("q2"), "<1, 2>");
  EXPECT_EQ(f.value("ix"), "1");  // 1-based
  EXPECT_EQ(f.value("bad").rfind("<blocked", 0), 0u) << f.value("bad");
  EXPECT_EQ(f.value("tp"), "2");
  EXPECT_EQ(f.value("rec"), "R(| x = 0, y = 1 |)");
  EXPECT_EQ(f.value("fx"), "2");
  EXPECT_EQ(f.value("el"), "Loc::right");
  EXPECT_EQ(f.value("el2"), "Loc::left");
}

TEST(Evaluate, QuantifiersComprehensionsAndDefiniteDescription) {
  Fixture f(machineModel(
      "const all : boolean = forall x : nat @ x <= 2\n"
      "const some : boolean = exists x : nat | x > 0 @ x == 2\n"
      "const one : boolean = exists1 x : nat @ x > 1\n"
      "const none : boolean = exists1 x : nat @ x > 0\n"
      "const pairs : boolean = forall x : boolean, y : boolean @ (x /\\ y) == (y /\\ x)\n"
      "const comp : Set(nat) = { x : nat | x > 0 @ x * x }\n"
      "const the1 : nat = the x : nat | x > 1 @ x\n"
      "const the2 : nat = the x : nat | x > 0 @ x\n"));
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("all"), "true");
  EXPECT_EQ(f.value("some"), "true");
  EXPECT_EQ(f.value("one"), "true");
  EXPECT_EQ(f.value("none"), "false");
  EXPECT_EQ(f.value("pairs"), "true");
  EXPECT_EQ(f.value("comp"), "{1, 2}");  // 1 * 1 = 1; Mult(2, 2, core_nat) = 2 (4 is outside)
  EXPECT_EQ(f.value("the1"), "2");
  EXPECT_EQ(f.value("the2").rfind("<blocked", 0), 0u);
}

TEST(Evaluate, LambdasAppliedLetBoundAndAsGraphs) {
  Fixture f(machineModel(
      "const a : nat = (lambda x : nat @ x + 1)(1)\n"
      "const b : nat = (lambda x : nat, y : nat @ x + y)(1, 1)\n"
      "const c : nat = let g == lambda x : nat @ x + 1 @ g(1)\n"
      "const d : nat = (override(lambda x : nat @ x + 1, {(| 1, 0 |)}) as nat -> nat)(1)\n"
      "const e : nat -> nat = lambda x : nat @ x + 1\n"
      "const g : nat = (lambda x : nat | x > 0 @ x)(0)\n"));
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("a"), "2");
  EXPECT_EQ(f.value("b"), "2");
  EXPECT_EQ(f.value("c"), "2");
  EXPECT_EQ(f.value("d"), "0");
  EXPECT_EQ(f.value("e"), "{(| 0, 1 |), (| 1, 2 |), (| 2, 2 |)}");  // 2 + 1 saturates
  EXPECT_EQ(f.value("g").rfind("<blocked", 0), 0u);
}

TEST(Evaluate, SetToolkit) {
  Fixture f(machineModel(
      "const a : boolean = notin(3, {1, 2})\nconst b : boolean = subseteq({1}, {1, 2})\n"
      "const c : boolean = subset({1, 2}, {1, 2})\nconst d : Set(nat) = union({1}, {2})\n"
      "const e : Set(nat) = inter({1, 2}, {2})\nconst g : Set(nat) = diff({1, 2}, {2})\n"
      "const h : Set(nat) = symetric_diff({0, 1}, {1, 2})\n"
      "const i : Set(nat) = Union({{1}, {2}})\nconst j : Set(nat) = Inter({{1, 2}, {2}})\n"));
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("a"), "true");
  EXPECT_EQ(f.value("b"), "true");
  EXPECT_EQ(f.value("c"), "false");
  EXPECT_EQ(f.value("d"), "{1, 2}");
  EXPECT_EQ(f.value("e"), "{2}");
  EXPECT_EQ(f.value("g"), "{1}");
  EXPECT_EQ(f.value("h"), "{0, 2}");
  EXPECT_EQ(f.value("i"), "{1, 2}");
  EXPECT_EQ(f.value("j"), "{2}");
}

TEST(Evaluate, RelationToolkit) {
  Fixture f(machineModel(
      "const r : nat <-> nat = {(| 0, 1 |), (| 1, 2 |)}\n"
      "const a : nat = first((| 1, 2 |))\nconst b : nat = second((| 1, 2 |))\n"
      "const c : nat * nat = maplet(1, 2)\nconst d : Set(nat) = dom(r)\nconst e : Set(nat) = ran(r)\n"
      "const g : nat <-> nat = relcomp(r, r)\nconst h : nat <-> nat = dres({0}, r)\n"
      "const i : nat <-> nat = rres(r, {1})\nconst j : nat <-> nat = dsub({0}, r)\n"
      "const k : nat <-> nat = rsub(r, {1})\nconst l : nat <-> nat = rinv(r)\n"
      "const m : Set(nat) = rimage(r, {0, 1})\nconst n : nat <-> nat = override(r, {(| 0, 0 |)})\n"
      "const o : nat <-> nat = tr_closure(r)\nconst p : nat <-> nat = id()\n"
      "const q : nat <-> nat = funcomp(r, r)\n"
      "const s : boolean = (1, 2) in tr_closure(r)\n"));
  EXPECT_EQ(f.value("a"), "1");
  EXPECT_EQ(f.value("b"), "2");
  EXPECT_EQ(f.value("c"), "(| 1, 2 |)");
  EXPECT_EQ(f.value("d"), "{0, 1}");
  EXPECT_EQ(f.value("e"), "{1, 2}");
  EXPECT_EQ(f.value("g"), "{(| 0, 2 |)}");
  EXPECT_EQ(f.value("h"), "{(| 0, 1 |)}");
  EXPECT_EQ(f.value("i"), "{(| 0, 1 |)}");
  EXPECT_EQ(f.value("j"), "{(| 1, 2 |)}");
  EXPECT_EQ(f.value("k"), "{(| 1, 2 |)}");
  EXPECT_EQ(f.value("l"), "{(| 1, 0 |), (| 2, 1 |)}");
  EXPECT_EQ(f.value("m"), "{1, 2}");
  EXPECT_EQ(f.value("n"), "{(| 0, 0 |), (| 1, 2 |)}");
  EXPECT_EQ(f.value("o"), "{(| 0, 1 |), (| 0, 2 |), (| 1, 2 |)}");
  EXPECT_EQ(f.value("p"), "{(| 0, 0 |), (| 1, 1 |), (| 2, 2 |)}");
  EXPECT_EQ(f.value("q"), "{(| 0, 2 |)}");
}

TEST(Evaluate, FunctionToolkit) {
  Fixture f(machineModel(
      "const t : boolean = isTotal(lambda x : nat @ x)\n"
      "const u : boolean = isTotal({(| 0, 1 |)} as nat -> nat)\n"
      "const inj : boolean = isInjection({(| 0, 1 |), (| 1, 1 |)} as nat -> nat)\n"
      "const ti : boolean = isTotalInjection(lambda x : nat @ 2 - x)\n"
      "const s : boolean = isSurjection(lambda x : boolean @ not x)\n"
      "const ts : boolean = isTotalSurjection(lambda x : boolean @ x)\n"
      "const bij : boolean = isBijection(lambda x : boolean @ not x)\n"
      "const fin : boolean = isFinite({1})\n"
      "const ff : boolean = isFiniteFunction({(| 0, 1 |)} as nat -> nat)\n"
      "const fi : boolean = isFiniteInjection({(| 0, 1 |)} as nat -> nat)\n"
      "const dj : boolean = disjoint({(| 0, {1} |), (| 1, {2} |)})\n"
      "const pt : boolean = partitions({(| 0, {1} |), (| 1, {2} |)}, {1, 2})\n"));
  EXPECT_EQ(f.value("t"), "true");
  EXPECT_EQ(f.value("u"), "false");
  EXPECT_EQ(f.value("inj"), "false");
  EXPECT_EQ(f.value("ti"), "true");
  EXPECT_EQ(f.value("s"), "true");
  EXPECT_EQ(f.value("ts"), "true");
  EXPECT_EQ(f.value("bij"), "true");
  EXPECT_EQ(f.value("fin"), "true");
  EXPECT_EQ(f.value("ff"), "true");
  EXPECT_EQ(f.value("fi"), "true");
  EXPECT_EQ(f.value("dj"), "true");
  EXPECT_EQ(f.value("pt"), "true");
}

TEST(Evaluate, SequenceToolkit) {
  Fixture f(machineModel(
      "const a : Seq(int) = range(0, 2)\nconst b : nat = size({1, 2})\n"
      "const c : boolean = hasMin({})\nconst d : int = min({2, 1})\nconst e : int = max({2, 1})\n"
      "const g : int = min({})\n"
      "const h : boolean = isNonEmpty(<1>)\nconst i : boolean = isInjectiveSequence(<1, 1>)\n"
      "const j : Seq(nat) = concat(<1>, <2>)\nconst k : Seq(nat) = reverse(<1, 2>)\n"
      "const l : nat = head(<1, 2>)\nconst m : nat = last(<1, 2>)\nconst n : nat = head(<>)\n"
      "const o : Seq(nat) = tail(<1, 2>)\nconst p : Seq(nat) = front(<1, 2>)\n"
      "const q : Seq(nat) = squash({(| 2, 1 |), (| 1, 2 |)} as int -> nat)\n"
      "const r : Seq(nat) = extract({1}, <1, 2>)\nconst s : Seq(nat) = filter(<1, 2, 1>, {1})\n"
      "const t : boolean = prefix(<1>, <1, 2>)\nconst u : boolean = suffix(<1>, <1, 2>)\n"
      "const v : boolean = infix(<2>, <1, 2>)\nconst w : Seq(nat) = dconcat(<<1>, <2>>)\n"
      "const x : nat <-> nat = iter(2, {(| 0, 1 |), (| 1, 2 |)})\n"
      "const y : Seq(nat) = tail(<>)\n"
      "const z : boolean = hasMax({3})\nconst z0 : boolean = hasMax({})\n"));
  EXPECT_EQ(f.value("a"), "<0, 1, 2>");
  EXPECT_EQ(f.value("b"), "2");
  EXPECT_EQ(f.value("c"), "false");
  EXPECT_EQ(f.value("d"), "1");
  EXPECT_EQ(f.value("e"), "2");
  EXPECT_EQ(f.value("g").rfind("<blocked", 0), 0u);
  EXPECT_EQ(f.value("h"), "true");
  EXPECT_EQ(f.value("i"), "false");
  EXPECT_EQ(f.value("j"), "<1, 2>");
  EXPECT_EQ(f.value("k"), "<2, 1>");
  EXPECT_EQ(f.value("l"), "1");
  EXPECT_EQ(f.value("m"), "2");
  EXPECT_EQ(f.value("n").rfind("<blocked", 0), 0u);
  EXPECT_EQ(f.value("o"), "<2>");
  EXPECT_EQ(f.value("p"), "<1>");
  EXPECT_EQ(f.value("q"), "<2, 1>");
  EXPECT_EQ(f.value("r"), "<1>");
  EXPECT_EQ(f.value("s"), "<1, 1>");
  EXPECT_EQ(f.value("t"), "true");
  EXPECT_EQ(f.value("u"), "false");
  EXPECT_EQ(f.value("v"), "true");
  EXPECT_EQ(f.value("w"), "<1, 2>");
  EXPECT_EQ(f.value("x"), "{(| 0, 2 |)}");
  EXPECT_EQ(f.value("y").rfind("<blocked", 0), 0u);
  EXPECT_EQ(f.value("z"), "true");
  EXPECT_EQ(f.value("z0"), "false");
}

TEST(Evaluate, UnsupportedConstructsAreErrorsWithARange) {
  Fixture f(machineModel("const h : real = 1.5\n"));
  Value v;
  std::string why;
  EXPECT_EQ(f.eval("h", v, &why), EvalStatus::Error);
  EXPECT_NE(why.find("1.5"), std::string::npos);
}

TEST(Evaluate, MentionsClock) {
  Fixture f(machineModel("clock C\nvar x : nat\n"));
  auto p = sema::checkBuffers({{"m.rct", machineModel("clock C\nvar x : boolean = let y == since(C) @ y > 1\nvar z : nat = 1 + 1\n")}});
  DiagnosticEngine d;
  auto inst = instantiate(p->model, {}, d);
  ExpressionEvaluator ev(*inst);
  const ast::VarDecl *x = nullptr, *z = nullptr;
  for (const auto& [decl, q] : p->model.qualifiedName) {
    if (q == "P::S::x") x = ast::as<ast::VarDecl>(decl);
    if (q == "P::S::z") z = ast::as<ast::VarDecl>(decl);
  }
  ASSERT_TRUE(x && z && x->init && z->init);
  EXPECT_TRUE(ev.mentionsClock(*x->init));
  EXPECT_FALSE(ev.mentionsClock(*z->init));
}

}  // namespace
}  // namespace rc::semantics::test
