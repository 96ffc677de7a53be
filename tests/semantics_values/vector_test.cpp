// Vectors and matrices as values: literals, indexing and the arithmetic of language.md §8,
// each expected value worked out by hand below. Vectors are sequences and matrices sequences of
// rows (src/semantics/vector_values.h), so they print as `<…>`.
#include "helpers.h"

namespace rc::semantics::test {
namespace {

// Wide enough that nothing below saturates: the largest magnitude is 22 (m * m).
InstantiationRequest wide() { return boundsRequest({{"core_int", "{ -30..30}"}, {"core_nat", "{0..30}"}}); }

TEST(Vectors, LiteralsIndexingAndArithmetic) {
  Fixture f(machineModel("const v : vector(int, 3) = [| 1, 2, 3 |]\n"
                         "const w : vector(int, 3) = [| 1, 0, -1 |]\n"
                         "const sum : vector(int, 3) = v + w\n"     // <1+1, 2+0, 3-1>
                         "const diff : vector(int, 3) = v - w\n"    // <1-1, 2-0, 3+1>
                         "const scaled : vector(int, 3) = 2 * w\n"  // <2, 0, -2>
                         "const scaledR : vector(int, 3) = w * 2\n"
                         "const dot : int = v * w\n"                // 1·1 + 2·0 + 3·(-1) = -2
                         "const neg : vector(int, 3) = -v\n"
                         "const second : int = v[2]\n"),
            "", wide());
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_NE(f.inst, nullptr);
  EXPECT_EQ(f.value("v"), "<1, 2, 3>");
  EXPECT_EQ(f.value("sum"), "<2, 2, 2>");
  EXPECT_EQ(f.value("diff"), "<0, 2, 4>");
  EXPECT_EQ(f.value("scaled"), "<2, 0, -2>");
  EXPECT_EQ(f.value("scaledR"), "<2, 0, -2>");
  EXPECT_EQ(f.value("dot"), "-2");
  EXPECT_EQ(f.value("neg"), "<-1, -2, -3>");
  EXPECT_EQ(f.value("second"), "2");
}

TEST(Matrices, LiteralsProductsTransposeAndInverse) {
  Fixture f(machineModel("const m : matrix(int, 2, 2) = [| 1, 2 ; 3, 4 |]\n"
                         "const r : matrix(int, 2, 3) = [| 1, 0, 2 ; 0, 1, 1 |]\n"
                         "const mv : vector(int, 2) = m * [| 1, 1 |]\n"  // <1+2, 3+4>
                         // [[1·1+2·3, 1·2+2·4], [3·1+4·3, 3·2+4·4]]
                         "const mm : matrix(int, 2, 2) = m * m\n"
                         // [[1·1+2·0, 1·0+2·1, 1·2+2·1], [3·1+4·0, 3·0+4·1, 3·2+4·1]]
                         "const mr : matrix(int, 2, 3) = m * r\n"
                         "const t : matrix(int, 2, 2) = transpose(m)\n"
                         "const tr : matrix(int, 3, 2) = transpose(r)\n"
                         "const plus : matrix(int, 2, 2) = m + m\n"
                         "const k : matrix(int, 2, 2) = 3 * m\n"
                         "const e : int = m[2, 1]\n"
                         // det = 2·1 - 1·1 = 1: the inverse [[1, -1], [-1, 2]] is integral
                         "const inv : matrix(real, 2, 2) = inverse([| 2, 1 ; 1, 1 |])\n"),
            "", wide());
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_NE(f.inst, nullptr);
  EXPECT_EQ(f.value("m"), "<<1, 2>, <3, 4>>");
  EXPECT_EQ(f.value("mv"), "<3, 7>");
  EXPECT_EQ(f.value("mm"), "<<7, 10>, <15, 22>>");
  EXPECT_EQ(f.value("mr"), "<<1, 2, 4>, <3, 4, 10>>");
  EXPECT_EQ(f.value("t"), "<<1, 3>, <2, 4>>");
  EXPECT_EQ(f.value("tr"), "<<1, 0>, <0, 1>, <2, 1>>");
  EXPECT_EQ(f.value("plus"), "<<2, 4>, <6, 8>>");
  EXPECT_EQ(f.value("k"), "<<3, 6>, <9, 12>>");
  EXPECT_EQ(f.value("e"), "3");
  EXPECT_EQ(f.value("inv"), "<<1, -1>, <-1, 2>>");
}

TEST(Vectors, ElementsSaturateAsScalarsDo) {
  // core_int = {-2..2}. a + a: 2+2 = 4 leaves the type, so that element stays 2 (the left
  // operand); 1+1 = 2 fits. a · a: Mult(2, 2) = 4 stays 2, Mult(1, 1) = 1, Plus(2, 1) = 3 stays
  // 2. inverse of 2·I would have 1/2 on its diagonal, which the finite real type (integers) does
  // not hold: the whole result stays the operand.
  Fixture f(machineModel("const a : vector(int, 2) = [| 2, 1 |]\n"
                         "const s : vector(int, 2) = a + a\n"
                         "const d : int = a * a\n"
                         "const i : matrix(real, 2, 2) = inverse([| 2, 0 ; 0, 2 |])\n"),
            "", boundsRequest({{"core_int", "{ -2..2}"}, {"core_real", "{ -2..2}"}}));
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_NE(f.inst, nullptr);
  EXPECT_EQ(f.value("s"), "<2, 2>");
  EXPECT_EQ(f.value("d"), "2");
  EXPECT_EQ(f.value("i"), "<<2, 0>, <0, 2>>");
  bool noted = false;
  for (const auto& n : f.inst->domain().outOfBoundsNotes()) noted = noted || n.what.find("outside") != std::string::npos;
  EXPECT_TRUE(noted) << "a saturated element is a warning on the verdict (decisions.md 15)";
}

TEST(Vectors, ConcreteDomainComputesReals) {
  // conform's domain: 0.5 · <1, 3> = <0.5, 1.5>; inverse of diag(2, 4) = diag(0.5, 0.25).
  InstantiationRequest req;
  req.domain = DomainKind::Concrete;
  Fixture f(machineModel("const h : vector(real, 2) = 0.5 * [| 1, 3 |]\n"
                         "const i : matrix(real, 2, 2) = inverse([| 2, 0 ; 0, 4 |])\n"
                         "const z : matrix(real, 2, 2) = inverse([| 1, 2 ; 2, 4 |])\n"
                         "const k : matrix(real, 2, 2) = inverse([| 2, 1 ; 1, 1 |])\n"),
            "", req);
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_NE(f.inst, nullptr);
  EXPECT_EQ(f.value("h"), "<0.5, 1.5>");
  EXPECT_EQ(f.value("i"), "<<0.5, 0.0>, <0.0, 0.25>>");
  EXPECT_NE(f.value("z").find("singular"), std::string::npos) << f.value("z");  // det = 1·4 - 2·2 = 0
  EXPECT_EQ(f.value("k"), "<<1.0, -1.0>, <-1.0, 2.0>>");
}

TEST(Vectors, CarriersHaveExactlyTheShape) {
  // vector(boolean, 2): 2^2 = 4 values; matrix(boolean, 2, 1): 2 rows of 1 → also 4;
  // vector(nat, 2) over {0..1}: 4. A sequence of another length is not a member.
  Fixture f(machineModel("var a : vector(boolean, 2)\nvar b : matrix(boolean, 2, 1)\nvar c : vector(nat, 2)\n"),
            "", boundsRequest({{"core_nat", "{0..1}"}}));
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_NE(f.inst, nullptr);
  const auto& dom = f.inst->domain();
  const auto* ta = f.project->model.typeOf(*f.var("a"));
  const auto* tb = f.project->model.typeOf(*f.var("b"));
  const auto* tc = f.project->model.typeOf(*f.var("c"));
  const auto* ca = dom.carrier(ta, nullptr);
  const auto* cb = dom.carrier(tb, nullptr);
  const auto* cc = dom.carrier(tc, nullptr);
  ASSERT_TRUE(ca && cb && cc);
  ASSERT_EQ(ca->size(), 4u);
  EXPECT_EQ(toSourceString((*ca)[0]), "<false, false>");
  EXPECT_EQ(toSourceString((*ca)[3]), "<true, true>");
  ASSERT_EQ(cb->size(), 4u);
  EXPECT_EQ(toSourceString((*cb)[1]), "<<false>, <true>>");
  EXPECT_EQ(cc->size(), 4u);
  EXPECT_EQ(toSourceString(dom.defaultValue(tb)), "<<true>, <true>>");  // booleans default to true
  EXPECT_FALSE(dom.contains(tc, Value::seq({Value::integer(0)})));
  EXPECT_TRUE(dom.contains(tc, Value::seq({Value::integer(0), Value::integer(1)})));
  EXPECT_FALSE(dom.contains(tc, Value::seq({Value::integer(0), Value::integer(2)})));  // 2 ∉ {0..1}
}

TEST(Vectors, EncodeDecodeAndEventSpelling) {
  Fixture f(machineModel("var c : vector(int, 2)\nvar m : matrix(int, 2, 2)\n"), "", wide());
  ASSERT_EQ(errorsOf(*f.project), "");
  const auto* tc = f.project->model.typeOf(*f.var("c"));
  const auto* tm = f.project->model.typeOf(*f.var("m"));
  Value m = Value::seq({Value::seq({Value::integer(1), Value::integer(-2)}),
                        Value::seq({Value::integer(3), Value::integer(4)})});
  std::string bytes;
  encodeValue(m, bytes);
  std::string_view view = bytes;
  bool ok = false;
  Value back = decodeValue(tm, view, false, f.project->model, &ok);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(view.empty());
  EXPECT_EQ(back, m);
  EXPECT_EQ(toEventString(m, f.project->model), "<<1, -2>, <3, 4>>");
  auto parsed = parseEventValue("<<1, -2>, <3, 4>>", tm, f.project->model, false);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(*parsed, m);
  EXPECT_FALSE(parseEventValue("<<1, -2>, <3>>", tm, f.project->model, false)) << "a short row";
  EXPECT_FALSE(parseEventValue("<1, 2, 3>", tc, f.project->model, false)) << "a vector of 3 for 2";
  auto v = parseEventValue("<0.5, 2>", tc, f.project->model, true);
  EXPECT_FALSE(v) << "int elements are integers even in the concrete domain";
}

}  // namespace
}  // namespace rc::semantics::test
