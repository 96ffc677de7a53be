// Vectors and matrices in generated code (robochart/linear.h: std::array values): a module
// whose machine reads a vector, and outputs vector and matrix expressions. The expected values
// are derived by hand in each test; every recorded trace is also replayed on the semantics
// (concretely for native code, on the finite instantiation for exact code).
#include <gtest/gtest.h>

#include <algorithm>

#include "codegen/generated_project.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

// On pos?x: sum = x + <1, 1>; dot = x · x; then m = [[1, 2], [0, 1]] with m[2, 1] = x[1],
// rows = m · x, tr = transpose(m), inv = inverse([[2, 1], [1, 1]]) = [[1, -1], [-1, 2]] (a
// matrix of reals: an inverse has fractions in general).
const char* kVectors = R"(package V
interface Ev {
	event pos : vector(int, 2)
	event sum : vector(int, 2)
	event dot : int
	event rows : vector(int, 2)
	event tr : matrix(int, 2, 2)
	event inv : matrix(real, 2, 2)
}
robotic platform P { uses Ev }
stm S {
	uses Ev
	var x : vector(int, 2), m : matrix(int, 2, 2) = [| 1, 2 ; 0, 1 |]
	initial i0
	state W { }
	transition t0 { from i0 to W }
	transition t1 { from W to W trigger pos ? x action sum ! (x + [| 1, 1 |]) ; dot ! (x * x) ; m[2, 1] = x[1] ;
		rows ! (m * x) ; tr ! transpose(m) ; inv ! inverse([| 2, 1 ; 1, 1 |]) }
}
controller C {
	uses Ev
	sref s = S
	connection C on pos to s on pos
	connection s on sum to C on sum
	connection s on dot to C on dot
	connection s on rows to C on rows
	connection s on tr to C on tr
	connection s on inv to C on inv
}
module M {
	rref p = P
	cref c = C
	connection p on pos to c on pos ( _async )
	connection c on sum to p on sum ( _async )
	connection c on dot to p on dot ( _async )
	connection c on rows to p on rows ( _async )
	connection c on tr to p on tr ( _async )
	connection c on inv to p on inv ( _async )
}
)";

bool has(const std::vector<std::string>& trace, const std::string& event) {
  return std::find(trace.begin(), trace.end(), event) != trace.end();
}

std::string joined(const std::vector<std::string>& trace) {
  std::string out;
  for (const auto& e : trace) out += e + "\n";
  return out;
}

TEST(GeneratedVectors, NativeValuesAsTheModelComputesThem) {
  static const std::string folder = modelFolder("vectors", kVectors);
  const BuiltProject& p = builtModel(folder, "M", {});
  ASSERT_TRUE(p.error.empty()) << p.error;
  // x = <3, -2>: sum <4, -1>; dot 9 + 4 = 13; m = [[1, 2], [3, 1]]; m · x = <3 - 4, 9 - 2> =
  // <-1, 7>; transpose(m) = [[1, 3], [2, 1]].
  auto r = p.run("native", "pos.<3,-2>\n", "--cycles 2");
  EXPECT_EQ(r.status, 0) << r.messages;
  EXPECT_TRUE(has(r.trace, "V::M::pos.in.<3, -2>")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::sum.out.<4, -1>")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::dot.out.13")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::rows.out.<-1, 7>")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::tr.out.<<1, 3>, <2, 1>>")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::inv.out.<<1, -1>, <-1, 2>>")) << joined(r.trace);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, {}, r.trace, semantics::DomainKind::Concrete), "");
}

TEST(GeneratedVectors, ExactValuesSaturateAsTheChecker) {
  static const std::string folder = modelFolder("vectors", kVectors);
  const std::vector<std::pair<std::string, std::string>> sets = {{"core_int", "{ -3..3}"}};
  const BuiltProject& p = builtModel(folder, "M", sets, true);
  ASSERT_TRUE(p.error.empty()) << p.error;
  // core_int = {-3..3}, x = <2, 1>: sum <3, 2>; dot: Mult(2, 2) = 4 stays 2, then Plus(2, 1) = 3;
  // m = [[1, 2], [2, 1]]; m · x = <2 + 2, 4 + 1>: row 1 Plus(2, 2) = 4 stays 2; row 2
  // Mult(2, 2) = 4 stays 2, Plus(2, 1) = 3 → <2, 3>; transpose [[1, 2], [2, 1]].
  auto r = p.run("exact", "pos.<2,1>\n", "--cycles 2");
  EXPECT_EQ(r.status, 0) << r.messages;
  EXPECT_TRUE(has(r.trace, "V::M::sum.out.<3, 2>")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::dot.out.3")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::rows.out.<2, 3>")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::tr.out.<<1, 2>, <2, 1>>")) << joined(r.trace);
  EXPECT_TRUE(has(r.trace, "V::M::inv.out.<<1, -1>, <-1, 2>>")) << joined(r.trace);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, sets, r.trace), "");
}

}  // namespace
}  // namespace rc::testing
