// Relation and function values in traces: the engine prints them as the sets of pairs they are
// (`{(1, P_Col_red)}`), and replay (`conform`, `animate`) reads exactly that text back.
#include "helpers.h"

namespace rc::semantics::test {
namespace {

const char* kMembers =
    "var r : nat <-> Col\n"
    "var f : nat -> Col\n"
    "var n : (nat * int) <-> (nat * boolean)\n"
    "var g : nat -> (nat -> nat)\n"
    "const c : nat <-> nat = {(| 1, 2 |), (| 1, 3 |), (| 0, 2 |)}\n";

struct RelationValues : ::testing::Test {
  Fixture fx{machineModel(kMembers, "enumeration Col { red blue }")};
  const sema::Type* type(const char* name) { return fx.project->model.typeOf(*fx.var(name)); }
  const ast::Decl* col() { return fx.find("P::Col"); }
  Value red() { return Value::enumLiteral(col(), 0); }
  Value blue() { return Value::enumLiteral(col(), 1); }
  static Value pair(Value a, Value b) { return Value::tuple({std::move(a), std::move(b)}); }
  // print → parse → the same value
  void roundTrip(const Value& v, const char* var, const std::string& text) {
    const std::string printed = toEventString(v, fx.project->model);
    EXPECT_EQ(printed, text);
    auto back = parseEventValue(printed, type(var), fx.project->model, true);
    ASSERT_TRUE(back) << printed;
    EXPECT_EQ(*back, v) << printed;
  }
};

TEST_F(RelationValues, ARelationReadsBackAsPrinted) {
  ASSERT_EQ(errorsOf(*fx.project), "");
  roundTrip(Value::set({pair(Value::integer(2), red()), pair(Value::integer(1), blue()), pair(Value::integer(1), red())}),
            "r", "{(1, P_Col_red), (1, P_Col_blue), (2, P_Col_red)}");
  roundTrip(Value::set({}), "r", "{}");
  // Nested pairs on both sides.
  roundTrip(Value::set({pair(Value::tuple({Value::integer(0), Value::integer(-3)}),
                             Value::tuple({Value::integer(4), Value::boolean(true)}))}),
            "n", "{((0, -3), (4, true))}");
}

TEST_F(RelationValues, AFunctionReadsBackAsPrintedAndMustBeAFunction) {
  ASSERT_EQ(errorsOf(*fx.project), "");
  roundTrip(Value::set({pair(Value::integer(3), blue()), pair(Value::integer(0), red())}), "f",
            "{(0, P_Col_red), (3, P_Col_blue)}");
  roundTrip(Value::set({}), "f", "{}");
  // A function whose values are functions.
  roundTrip(Value::set({pair(Value::integer(1), Value::set({pair(Value::integer(2), Value::integer(3))})),
                        pair(Value::integer(2), Value::set({}))}),
            "g", "{(1, {(2, 3)}), (2, {})}");
  const auto& m = fx.project->model;
  EXPECT_FALSE(parseEventValue("{(1, P_Col_red), (1, P_Col_blue)}", type("f"), m, true)) << "two images of 1";
  EXPECT_TRUE(parseEventValue("{(1, P_Col_red), (1, P_Col_blue)}", type("r"), m, true)) << "a relation may";
  EXPECT_TRUE(parseEventValue("{(1, P_Col_red), (1, P_Col_red)}", type("f"), m, true)) << "one pair, twice";
  EXPECT_FALSE(parseEventValue("{(1, P_Col_green)}", type("f"), m, true));
  EXPECT_FALSE(parseEventValue("{1, 2}", type("r"), m, true)) << "not pairs";
  EXPECT_FALSE(parseEventValue("{(1, P_Col_red, 2)}", type("r"), m, true)) << "a triple";
  EXPECT_FALSE(parseEventValue("(1, P_Col_red)", type("r"), m, true)) << "a pair, not a set";
  EXPECT_FALSE(parseEventValue("{(-1, P_Col_red)}", type("r"), m, true)) << "-1 is no nat";
}

TEST_F(RelationValues, TheEnginesOwnValueReadsBack) {
  ASSERT_EQ(errorsOf(*fx.project), "");
  ASSERT_NE(fx.inst, nullptr);
  Value v;
  ASSERT_EQ(fx.eval("c", v), EvalStatus::Ok);
  const std::string printed = toEventString(v, fx.project->model);
  EXPECT_EQ(printed, "{(0, 2), (1, 2), (1, 3)}");
  auto back = parseEventValue(printed, fx.project->model.typeOf(*fx.var("c")), fx.project->model, false);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, v);
}

}  // namespace
}  // namespace rc::semantics::test
