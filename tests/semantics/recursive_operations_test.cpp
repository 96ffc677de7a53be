// Operations that call themselves or each other (semantics/system_build.cpp, compileDef): a
// call must run the operation it names. The engine once numbered an operation's definition only
// after compiling its body, so a call back to it from an operation compiled inside that body ran
// the wrong operation (Odd's call of Even ran Odd). Traces derived by hand from the model text.
#include <gtest/gtest.h>

#include "semantics_util.h"

namespace rc::semantics::testing {
namespace {

using Set = std::set<std::string>;

// Even(n) outputs down.n and calls Odd(n − 1); Odd(n) outputs up.n and calls Even(n − 1); both
// stop at 0. alt.3 gives down.3, up.2, down.1, up.0.
const char* kMutual = R"(package Q
interface Ev { event alt : int event down : int event up : int }
interface EvenI { Even(n : int) }
interface OddI { Odd(n : int) }
operation Even(n : int) {
  uses Ev
  requires OddI
  initial i0
  final f0
  transition t0 { from i0 to f0 action down ! n ; if n > 0 then Odd(n - 1) end }
}
operation Odd(n : int) {
  uses Ev
  requires EvenI
  initial i0
  final f0
  transition t0 { from i0 to f0 action up ! n ; if n > 0 then Even(n - 1) end }
}
stm S {
  uses Ev
  requires EvenI
  var k : int
  initial i0
  state A { }
  transition t0 { from i0 to A }
  transition t1 { from A to A trigger alt ? k action Even(k) }
}
controller C { uses Ev opref e = Even opref o = Odd sref s = S
  connection C on alt to s on alt connection s on down to C on down connection s on up to C on up }
)";

TEST(RecursiveOperations, OperationsThatCallEachOtherRunTheOneTheyCall) {
  auto b = build(kMutual, "Q::C", false, {{"core_int", "{0..3}"}});
  ASSERT_TRUE(b.system) << b.errors;
  const Set t = traces(*b.system, 5);
  EXPECT_TRUE(t.count("Q::C::alt.in.3, Q::C::down.out.3, Q::C::up.out.2, Q::C::down.out.1, Q::C::up.out.0"));
  EXPECT_TRUE(t.count("Q::C::alt.in.1, Q::C::down.out.1, Q::C::up.out.0"));
  EXPECT_FALSE(t.count("Q::C::alt.in.3, Q::C::down.out.3, Q::C::down.out.2")) << "Odd's call ran Even, not Odd";
  EXPECT_FALSE(t.count("Q::C::alt.in.1, Q::C::down.out.1, Q::C::down.out.0"));
}

// A calls B, then itself: A(2) outputs a.2, B's b, then A(1): a.1, b, then A(0): a.0, b.
const char* kCallsAnotherThenItself = R"(package Q
interface Ev { event go : int event a : int event b }
interface AI { A(n : int) }
interface BI { B() }
operation B() {
  uses Ev
  initial i0
  final f0
  transition t0 { from i0 to f0 action b }
}
operation A(n : int) {
  uses Ev
  requires AI
  requires BI
  initial i0
  final f0
  transition t0 { from i0 to f0 action a ! n ; B() ; if n > 0 then A(n - 1) end }
}
stm S {
  uses Ev
  requires AI
  var k : int
  initial i0
  state W { }
  transition t0 { from i0 to W }
  transition t1 { from W to W trigger go ? k action A(k) }
}
controller C { uses Ev opref x = A opref y = B sref s = S
  connection C on go to s on go connection s on a to C on a connection s on b to C on b }
)";

TEST(RecursiveOperations, AnOperationThatCallsAnotherThenItselfRunsItself) {
  auto b = build(kCallsAnotherThenItself, "Q::C", false, {{"core_int", "{0..2}"}});
  ASSERT_TRUE(b.system) << b.errors;
  const Set t = traces(*b.system, 7);
  EXPECT_TRUE(t.count("Q::C::go.in.2, Q::C::a.out.2, Q::C::b.out, Q::C::a.out.1, Q::C::b.out, Q::C::a.out.0, Q::C::b.out"));
  EXPECT_FALSE(t.count("Q::C::go.in.2, Q::C::a.out.2, Q::C::b.out, Q::C::b.out")) << "A's call of itself ran B";
}

}  // namespace
}  // namespace rc::semantics::testing
