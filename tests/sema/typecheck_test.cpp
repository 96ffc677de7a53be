// Type checking: declared types, expression types (language.md §3, §8) and every typing rule
// of wellformedness.md §F, each with a violating model and a correct one.
#include <gtest/gtest.h>

#include <functional>

#include "test_util.h"

namespace {

using rc::test::allDiags;
using rc::test::checkText;
using rc::test::findDiag;
using rc::test::hasDiag;
using rc::test::where;

// A machine with some declarations and one state whose entry action is `entry`.
std::string machine(const std::string& decls, const std::string& entry, const std::string& extra = "") {
  return extra + "\nstm S {\n" + decls + "\ninitial i\nstate A { entry " + entry + " }\ntransition t0 { from i to A }\n}\n";
}

size_t typeErrors(const rc::sema::Project& p) {
  size_t n = 0;
  for (const auto& d : p.diags.all())
    if (d.severity == rc::Severity::Error) ++n;
  return n;
}

// The type of the initialiser of interface constant `c` in `decls`.
std::string typeOfInit(const std::string& decls, const std::string& init) {
  auto p = checkText(decls + "\ninterface I { const c : nat = " + init + " }");
  for (const auto& [d, t] : p->model.declType)
    if (d->name.text == "c") {
      const auto* v = static_cast<const rc::ast::VarDecl*>(d);
      return rc::sema::typeToString(p->model.typeOf(*v->init));
    }
  return "?";
}

TEST(TypesOfExpressions, NumericTowerAndOperators) {
  EXPECT_EQ(typeOfInit("", "1"), "nat");
  EXPECT_EQ(typeOfInit("", "-1"), "int");
  EXPECT_EQ(typeOfInit("", "1 - 1"), "int");
  EXPECT_EQ(typeOfInit("", "1 + 2 * 3 % 2"), "nat");
  EXPECT_EQ(typeOfInit("", "4 / 2"), "real");
  EXPECT_EQ(typeOfInit("", "1.5 + 1"), "real");
  EXPECT_EQ(typeOfInit("", "1 < 2 /\\ true"), "boolean");
  EXPECT_EQ(typeOfInit("", "{1, 2}"), "Set(nat)");
  EXPECT_EQ(typeOfInit("", "<1, -2>"), "Seq(int)");
  EXPECT_EQ(typeOfInit("", "(| 1, true |)"), "nat * boolean");
  EXPECT_EQ(typeOfInit("", "[| 1, 2, 3 |]"), "vector(nat, 3)");
  EXPECT_EQ(typeOfInit("", "[| 1, 2 ; 3, 4 |]"), "matrix(nat, 2, 2)");
  EXPECT_EQ(typeOfInit("", "[0, 2.5]"), "Set(real)");
  EXPECT_EQ(typeOfInit("", "{1 to 3}"), "Set(nat)");
  EXPECT_EQ(typeOfInit("", "<1> cat <2>"), "Seq(nat)");
  EXPECT_EQ(typeOfInit("", "(lambda x : nat @ x + 1)"), "nat -> nat");
  EXPECT_EQ(typeOfInit("", "{ x : nat | x > 1 @ x * 2 }"), "Set(nat)");
  EXPECT_EQ(typeOfInit("", "if true then 1 else -1 end"), "int");
  EXPECT_EQ(typeOfInit("enumeration E { a b }", "E::a"), "E");
  EXPECT_EQ(typeOfInit("record R { x : real }", "R(| x = 1 |).x"), "real");
  EXPECT_EQ(typeOfInit("", "(| 1, true |)[2]"), "boolean");
}

TEST(TypesOfExpressions, GenericsAreUnifiedPerCall) {
  EXPECT_EQ(typeOfInit("import set_toolkit::*", "union({1}, {-1})"), "Set(int)");
  EXPECT_EQ(typeOfInit("import sequence_toolkit::*", "head(<true>)"), "boolean");
  EXPECT_EQ(typeOfInit("import sequence_toolkit::*", "size({1.5})"), "nat");
  EXPECT_EQ(typeOfInit("import relation_toolkit::*", "first((| 1.5, true |))"), "real");
  auto p = checkText("import set_toolkit::*\ninterface I { const c : boolean = subset({1}, {true}) }");
  const auto* d = findDiag(*p, "FunctionCall");
  ASSERT_NE(d, nullptr) << allDiags(*p);
  EXPECT_EQ(d->message, "Parameter 2 of the function subset expects type Set(nat), but argument has type Set(boolean)");
}

TEST(TypesOfExpressions, EveryExpressionHasAType) {
  auto p = checkText(machine("var x : nat\nvar s : Seq(nat)\nevent e : nat", "x = (s[1] + 2) * 3 ; e ! (x + 1) ; if x > 1 then x = 0 end"));
  ASSERT_EQ(typeErrors(*p), 0u) << allDiags(*p);
  EXPECT_GE(p->model.exprType.size(), 12u);
  for (const auto& [e, t] : p->model.exprType) {
    EXPECT_NE(t, nullptr);
  }
}

TEST(TypesOfDeclarations, VarsParamsEventsFieldsFunctions) {
  auto p = checkText("record R { f : Set(int) }\ninterface I { event ev  event n : real * nat  var v : vector(real, 3) }\n"
                     "function g(a : Seq(?X)) : ?X { }");
  std::map<std::string, std::string> types;  // by qualified name
  for (const auto& [d, t] : p->model.declType) types[p->model.qualifiedName.at(d)] = rc::sema::typeToString(t);
  EXPECT_EQ(types["R::f"], "Set(int)");
  EXPECT_EQ(types["I::ev"], "no value");
  EXPECT_EQ(types["I::n"], "real * nat");
  EXPECT_EQ(types["I::v"], "vector(real, 3)");
  EXPECT_EQ(types["g::a"], "Seq(?X)");
  EXPECT_EQ(types["g"], "?X");
}

TEST(TypeRules, VarInitType) {
  auto bad = checkText(machine("var x : nat = -1", "skip"));
  const auto* d = findDiag(*bad, "VarInitType");
  ASSERT_NE(d, nullptr) << allDiags(*bad);
  EXPECT_EQ(d->message, "Variable x in S expects type nat, but expression has type int");
  EXPECT_EQ(where(*bad, *d), "3:15");
  auto good = checkText(machine("var x : real = -1", "skip"));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, AssignmentTypeError) {
  auto bad = checkText(machine("var x : nat\nvar b : boolean", "x = b"));
  EXPECT_TRUE(hasDiag(*bad, "AssignmentTypeError", "Cannot assign a value of type boolean to x, which has type nat")) << allDiags(*bad);
  auto good = checkText(machine("var x : int\nvar y : nat\nvar r : R", "x = y ; r.f = 1", "record R { f : real }"));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, IfStmtTypeError) {
  auto bad = checkText(machine("var x : nat", "if x then skip end"));
  EXPECT_TRUE(hasDiag(*bad, "IfStmtTypeError", "must be of type boolean, but it has type nat")) << allDiags(*bad);
  auto good = checkText(machine("var x : nat", "if x == 1 then skip else x = 2 end"));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, TransitionConditionTypeError) {
  auto bad = checkText("stm S { var x : nat initial i state A { } transition t0 { from i to A condition x + 1 } }");
  EXPECT_TRUE(hasDiag(*bad, "TransitionConditionTypeError", "The condition of transition t0 must be of type boolean")) << allDiags(*bad);
  auto good = checkText("stm S { var x : nat initial i state A { } transition t0 { from i to A condition x + 1 > 2 } }");
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, WaitTypeError) {
  auto bad = checkText(machine("", "wait(1.5)"));
  EXPECT_TRUE(hasDiag(*bad, "WaitTypeError", "but it has type real")) << allDiags(*bad);
  auto good = checkText(machine("const b : nat", "wait(2) ; wait([0, b])"));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, CallArityAndArgumentTypes) {
  const std::string ops = "interface O { move(lv : real, n : nat) }";
  auto bad = checkText(machine("requires O", "move(1) ; move(1, -1)", ops));
  EXPECT_TRUE(hasDiag(*bad, "Call", "Incorrect number of parameters in operation call")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "Call", "Parameter 2 of the operation move expects type nat, but argument has type int")) << allDiags(*bad);
  auto good = checkText(machine("requires O", "move(1, 2) ; move(0.5, 0)", ops));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, CommunicationsTg2Tg5AndCommType) {
  const std::string decls = "event plain\nevent data : nat\nvar b : boolean\nvar x : int";
  auto bad = checkText(machine(decls, "data ; plain ! 1 ; data ! true ; data ? b"));
  EXPECT_TRUE(hasDiag(*bad, "Tg2", "A simple communication must refer to an untyped event")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "Tg5", "must refer to a typed event")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "CommType", "Event data expects type nat, but the value sent has type boolean")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "CommType", "Event data expects type nat, but input parameter has type boolean")) << allDiags(*bad);
  auto good = checkText(machine(decls, "plain ; data ! 1 ; data ? x ; data . 2"));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, Constructor) {
  const std::string en = "enumeration E { A(nat) B }";
  auto bad = checkText(machine("var e : E", "e = A ; e = A(true) ; e = A(1, 2)", en));
  EXPECT_TRUE(hasDiag(*bad, "Constructor", "Constant A expects 1 arguments, but call provides none")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "Constructor", "Parameter 1 of A expects type nat, but argument has type boolean")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "Constructor", "expects 1 arguments, but call provides 2")) << allDiags(*bad);
  auto warn = checkText(machine("var e : E", "e = B()", en));
  const auto* d = findDiag(*warn, "Constructor");
  ASSERT_NE(d, nullptr) << allDiags(*warn);
  EXPECT_EQ(d->severity, rc::Severity::Warning);
  auto good = checkText(machine("var e : E", "e = A(1) ; e = B ; e = E::B", en));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, FunctionCall) {
  const std::string fn = "function f(a : nat, b : boolean) : real { }";
  auto bad = checkText(machine("var r : real", "r = f(1) ; r = f(true, true)", fn));
  EXPECT_TRUE(hasDiag(*bad, "FunctionCall", "function f expects 2 arguments, but the call gives 1")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "FunctionCall", "Parameter 1 of the function f expects type nat, but argument has type boolean")) << allDiags(*bad);
  auto good = checkText(machine("var r : real", "r = f(1, false)", fn));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, Cast) {
  auto bad = checkText(machine("var r : real", "r = (true as nat)"));
  EXPECT_TRUE(hasDiag(*bad, "Cast", "Cannot cast an expression of type boolean to nat")) << allDiags(*bad);
  auto good = checkText(machine("var r : real\nvar n : nat", "n = (r as nat) ; r = (n as real)"));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, TupleIndex) {
  auto bad = checkText(machine("var p : nat * real\nvar k : nat\nvar r : real", "r = p[3] ; r = p[k]"));
  EXPECT_TRUE(hasDiag(*bad, "Tuple", "index 3 is out of range: the tuple has 2 components")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "Tuple", "a single integer literal")) << allDiags(*bad);
  auto good = checkText(machine("var p : nat * real\nvar r : real", "r = p[2] ; r = p[1]"));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, RecordFieldValues) {
  const std::string rec = "record P { x : nat y : boolean }";
  auto bad = checkText(machine("var p : P", "p = P(| x = true, y = true |)", rec));
  EXPECT_TRUE(hasDiag(*bad, "Record", "Field x of P expects type nat, but expression has type boolean")) << allDiags(*bad);
  auto good = checkText(machine("var p : P", "p = P(| x = 1, y = false |)", rec));
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
}

TEST(TypeRules, VectorDimensions) {
  auto bad = checkText("interface I { const r : real = 1.0  var v : vector(real, r)  var k : nat  var w : vector(nat, k) }");
  EXPECT_TRUE(hasDiag(*bad, "VectorDim", "constant 'r' has type real")) << allDiags(*bad);
  EXPECT_TRUE(hasDiag(*bad, "VectorDim", "integer literal or an integer constant")) << allDiags(*bad);
  auto good = checkText("interface I { const n : nat = 2  var v : vector(real, n)  var m : matrix(int, 2, 3) }");
  EXPECT_EQ(typeErrors(*good), 0u) << allDiags(*good);
  for (const auto& [d, t] : good->model.declType) {
    if (d->name.text == "v") {
      EXPECT_EQ(rc::sema::typeToString(t), "vector(real, 2)");
    }
  }
}

TEST(TypeRules, AVectorSizeTooLargeFor64BitsIsALocatedError) {
  // Not an unknown size (which would pass the checker and fail later, far from its cause).
  auto p = checkText("interface I {\n  var v : vector(real, 99999999999999999999999)\n}");
  const auto* d = findDiag(*p, "VectorDim");
  ASSERT_NE(d, nullptr) << allDiags(*p);
  EXPECT_EQ(d->severity, rc::Severity::Error);
  EXPECT_NE(d->message.find("the size 99999999999999999999999 of a vector or matrix is too large"), std::string::npos)
      << d->message;
  EXPECT_NE(d->message.find("give a smaller size"), std::string::npos) << d->message;
  EXPECT_EQ(where(*p, *d), "2:24");
  // Through a constant: reported where the constant is used as a size, naming it; a matrix's
  // second size too.
  auto c = checkText("interface I {\n  const n : nat = 18446744073709551616\n  var m : matrix(int, 2, n)\n}");
  const auto* e = findDiag(*c, "VectorDim");
  ASSERT_NE(e, nullptr) << allDiags(*c);
  EXPECT_NE(e->message.find("(the value of constant 'n')"), std::string::npos) << e->message;
  EXPECT_EQ(where(*c, *e), "3:26");
  // The largest size that fits is not reported here.
  auto ok = checkText("interface I { var v : vector(real, 9223372036854775807) }");
  EXPECT_FALSE(hasDiag(*ok, "VectorDim", "too large")) << allDiags(*ok);
}

TEST(TypeRules, AVectorSizeFromAConstantExpressionIsKnown) {
  // `const n : nat = 1 + 1` is 2: a 3-vector does not initialise a vector(nat, n), as with a
  // literal 2 (before, n was an unknown size, which matched any size).
  auto bad = checkText("interface I {\n  const n : nat = 1 + 1\n  var v : vector(nat, n) = [| 1, 2, 3 |]\n}");
  EXPECT_TRUE(hasDiag(*bad, "VarInitType", "")) << allDiags(*bad);
  auto good = checkText("interface I {\n  const n : nat = (2 + 4) % 4\n  var v : vector(nat, n) = [| 1, 2 |]\n}");
  EXPECT_FALSE(hasDiag(*good, "VarInitType", "")) << allDiags(*good);
  // Through another constant.
  auto chain = checkText("interface I {\n  const k : nat = 2\n  const n : nat = k + 1\n  var v : vector(nat, n) = [| 1, 2 |]\n}");
  EXPECT_TRUE(hasDiag(*chain, "VarInitType", "")) << allDiags(*chain);
  // A value that leaves 64 bits is reported, not taken as an unknown size.
  auto huge = checkText("interface I {\n  const n : nat = 99999999999999999999 * 2\n  var v : vector(nat, n)\n}");
  EXPECT_TRUE(hasDiag(*huge, "VectorDim", "is too large")) << allDiags(*huge);
  auto product = checkText("interface I {\n  const n : nat = 9223372036854775807 * 2\n  var v : vector(nat, n)\n}");
  EXPECT_TRUE(hasDiag(*product, "VectorDim", "is too large")) << allDiags(*product);
}

TEST(TypeRules, VectorAndMatrixProductsNeedMatchingSizes) {
  // Types of the products (language.md §8) and the sizes that must agree: a 2×3 matrix times a
  // 3-vector is a 2-vector; times a 2-vector it is an error; inverse needs a square matrix.
  EXPECT_EQ(typeOfInit("", "[| 1, 2 |] * [| 3, 4 |]"), "nat");
  EXPECT_EQ(typeOfInit("", "[| 1, 2, 3 ; 4, 5, 6 |] * [| 1, 1, 1 |]"), "vector(nat, 2)");
  EXPECT_EQ(typeOfInit("", "[| 1, 2, 3 ; 4, 5, 6 |] * [| 1, 0 ; 0, 1 ; 1, 1 |]"), "matrix(nat, 2, 2)");
  EXPECT_EQ(typeOfInit("", "transpose([| 1, 2, 3 ; 4, 5, 6 |])"), "matrix(nat, 3, 2)");
  EXPECT_EQ(typeOfInit("", "inverse([| 2, 1 ; 1, 1 |])"), "matrix(real, 2, 2)");  // fractions in general
  EXPECT_EQ(typeOfInit("", "2 * [| 1, 2 |] + [| 1, 1 |]"), "vector(nat, 2)");
  EXPECT_EQ(typeOfInit("", "[| 1, 2 |] - [| 1, 1 |]"), "vector(int, 2)");  // as nat - nat is int
  auto check = [](const std::string& init, const std::string& message) {
    auto p = checkText("interface I { var c : real = " + init + " }");
    EXPECT_TRUE(hasDiag(*p, "Operand", message)) << init << "\n" << allDiags(*p);
  };
  check("[| 1, 2 |] * [| 3, 4, 5 |]", "two vectors of the same size");
  check("[| 1, 2, 3 ; 4, 5, 6 |] * [| 1, 1 |]", "as many columns as the vector has elements");
  check("[| 1, 2, 3 ; 4, 5, 6 |] * [| 1, 0 ; 0, 1 |]", "as many columns as the other has rows");
  check("inverse([| 1, 2, 3 ; 4, 5, 6 |])", "inverse needs a square matrix");
}

TEST(TypeRules, ErrorTypeDoesNotCascade) {
  // One unresolved name gives one diagnostic, not a type error for every use around it.
  auto p = checkText(machine("var x : nat", "x = (nope + 1) * 2 ; if nope then skip end"));
  EXPECT_EQ(typeErrors(*p), 2u) << allDiags(*p);
  EXPECT_FALSE(hasDiag(*p, "AssignmentTypeError"));
  EXPECT_FALSE(hasDiag(*p, "IfStmtTypeError"));
}

TEST(TypeRules, SinceIsNatAndSequencesCompareWithSets) {
  auto p = checkText("import sequence_toolkit::*\nstm S { clock C var s : Seq(int) initial i state A { }\n"
                     "transition t0 { from i to A condition since(C) > 1 /\\ s == {1, 2} } }");
  EXPECT_EQ(typeErrors(*p), 0u) << allDiags(*p);
}

}  // namespace
