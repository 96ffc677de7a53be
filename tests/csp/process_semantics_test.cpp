// The operational semantics of every operator, against hand-derived trace sets.
#include "check/explicit_lts.h"
#include "csp/process_fixture.h"

namespace rc::csp::test {
namespace {

constexpr const char* kChannels = "channel a, b, c, d\nchannel n, m : {0..2}\nchannel e : {0,1}.{0,1}\n";

std::string tracesOf(const std::string& defs, const std::string& name, size_t len) {
  ProcessFixture f(std::string(kChannels) + defs);
  EXPECT_FALSE(f.diags.hasErrors()) << f.messages();
  return f.traces(name, len);
}

TEST(CspProcessSemantics, StopSkipPrefix) {
  EXPECT_EQ(tracesOf("P = STOP\n", "P", 3), "<>");
  EXPECT_EQ(tracesOf("P = SKIP\n", "P", 3), "<> | ✓");
  EXPECT_EQ(tracesOf("P = a -> b -> STOP\n", "P", 3), "<> | a | a,b");
  EXPECT_EQ(tracesOf("P = a -> b -> SKIP\n", "P", 5), "<> | a | a,b | a,b,✓");
}

TEST(CspProcessSemantics, InputsOutputsAndFields) {
  EXPECT_EQ(tracesOf("P = n?x -> m!x -> STOP\n", "P", 2), "<> | n.0 | n.0,m.0 | n.1 | n.1,m.1 | n.2 | n.2,m.2");
  EXPECT_EQ(tracesOf("P = n?x:{1,2} -> STOP\n", "P", 2), "<> | n.1 | n.2");
  EXPECT_EQ(tracesOf("P = e?x!x -> STOP\n", "P", 2), "<> | e.0.0 | e.1.1");
  EXPECT_EQ(tracesOf("P = e.1?x -> STOP\n", "P", 2), "<> | e.1.0 | e.1.1");
  EXPECT_EQ(tracesOf("P = e!0.1 -> STOP\n", "P", 2), "<> | e.0.1");
  EXPECT_EQ(tracesOf("P = n!(1+1) -> STOP\n", "P", 2), "<> | n.2");
}

TEST(CspProcessSemantics, GuardsIfLetAndRecursionWithArguments) {
  ProcessFixture f(std::string(kChannels) + "P(k) = k > 0 & a -> P(k-1) [] k == 0 & b -> STOP\n");
  auto sys = f.compile("P", {Value::integer(2)});
  ASSERT_TRUE(sys);
  EXPECT_EQ(traces(*sys, 4), "<> | a | a,a | a,a,b");
  EXPECT_EQ(tracesOf("P = if 1 < 2 then a -> STOP else b -> STOP\n", "P", 2), "<> | a");
  EXPECT_EQ(tracesOf("P = let\n  Q = a -> Q\n  k = 2\nwithin if k == 2 then Q else STOP\n", "P", 3), "<> | a | a,a | a,a,a");
  EXPECT_EQ(tracesOf("P = R\nR = b -> STOP\n", "P", 2), "<> | b");
}

TEST(CspProcessSemantics, ChoicesAndStability) {
  EXPECT_EQ(tracesOf("P = a -> STOP [] b -> STOP\n", "P", 2), "<> | a | b");
  EXPECT_EQ(tracesOf("P = a -> STOP |~| b -> STOP\n", "P", 2), "<> | a | b");
  ProcessFixture f(std::string(kChannels) + "E = a -> STOP [] b -> STOP\nI = a -> STOP |~| b -> STOP\n");
  auto ext = f.compile("E");
  auto in = f.compile("I");
  ASSERT_TRUE(ext && in);
  std::string s;
  ext->initialState(s);
  EXPECT_TRUE(stable(*ext, s));
  in->initialState(s);
  EXPECT_FALSE(stable(*in, s));
  EXPECT_EQ(reachable(*in).size(), 4u);  // I, a -> STOP, b -> STOP, STOP
}

// `{e.0.1}` and `{| e |}` spell events two ways; set operations must see one event.
TEST(CspProcessSemantics, DottedEventsAndEnumeratedSetsAgree) {
  EXPECT_EQ(tracesOf("P = [] x : diff({| n |}, {n.1}) @ x -> STOP\n", "P", 2), "<> | n.0 | n.2");
  EXPECT_EQ(tracesOf("P = [] x : diff({| e |}, {e.0.1, e.1.0, e.1.1}) @ x -> STOP\n", "P", 2), "<> | e.0.0");
  EXPECT_EQ(tracesOf("P = if member(n.2, {| n |}) and card(union({| a |}, {a})) == 1 then a -> STOP else STOP\n", "P", 2),
            "<> | a");
  EXPECT_EQ(tracesOf("P = [] x : {| n |} @ (if x == n.1 then x -> STOP else STOP)\n", "P", 2), "<> | n.1");
  // A prefix of the events of a channel stays a prefix: `{| e.1 |}` is e.1.0 and e.1.1.
  EXPECT_EQ(tracesOf("P = [] x : {| e.1 |} @ x -> STOP\n", "P", 2), "<> | e.1.0 | e.1.1");
}

TEST(CspProcessSemantics, ReplicatedOperators) {
  EXPECT_EQ(tracesOf("P = [] x:{0,1} @ n.x -> STOP\n", "P", 2), "<> | n.0 | n.1");
  EXPECT_EQ(tracesOf("P = |~| x:{0,2} @ n!x -> STOP\n", "P", 2), "<> | n.0 | n.2");
  EXPECT_EQ(tracesOf("P = ||| x:{0,1} @ n.x -> SKIP\n", "P", 3), "<> | n.0 | n.0,n.1 | n.0,n.1,✓ | n.1 | n.1,n.0 | n.1,n.0,✓");
  EXPECT_EQ(tracesOf("P = [] x:{} @ n.x -> STOP\n", "P", 2), "<>");
}

TEST(CspProcessSemantics, SequenceInterruptTimeout) {
  EXPECT_EQ(tracesOf("P = (a -> SKIP) ; b -> STOP\n", "P", 3), "<> | a | a,b");
  EXPECT_EQ(tracesOf("P = SKIP ; SKIP\n", "P", 3), "<> | ✓");
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) /\\ (c -> STOP)\n", "P", 3), "<> | a | a,b | a,b,c | a,c | c");
  EXPECT_EQ(tracesOf("P = (a -> SKIP) /\\ (c -> STOP)\n", "P", 3), "<> | a | a,c | a,✓ | c");
  EXPECT_EQ(tracesOf("P = (a -> STOP) [> (b -> STOP)\n", "P", 3), "<> | a | b");
}

TEST(CspProcessSemantics, HidingAndDivergence) {
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) \\ {a}\n", "P", 3), "<> | b");
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) \\ {| a, b |}\n", "P", 3), "<>");
  ProcessFixture f(std::string(kChannels) + "L = a -> L\nP = L \\ {a}\nQ = (a -> STOP) \\ {a}\n");
  auto p = f.compile("P");
  auto q = f.compile("Q");
  ASSERT_TRUE(p && q);
  EXPECT_TRUE(divergent(*p));
  EXPECT_FALSE(divergent(*q));
  EXPECT_EQ(reachable(*p).size(), 2u);  // finite state: P, then L \ {a}, its own successor
}

TEST(CspProcessSemantics, Parallels) {
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) [| {a} |] (a -> c -> STOP)\n", "P", 3),
            "<> | a | a,b | a,b,c | a,c | a,c,b");
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) [| {a} |] (c -> STOP)\n", "P", 2), "<> | c");
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) [ {a,b} || {a,c} ] (a -> c -> b -> STOP)\n", "P", 3), "<> | a | a,b | a,b,c | a,c | a,c,b");  // the right b is outside {a,c}
  // b is outside the left alphabet: the left process may not do it
  EXPECT_EQ(tracesOf("P = (b -> STOP) [ {a} || {a} ] STOP\n", "P", 2), "<>");
  EXPECT_EQ(tracesOf("P = (a -> SKIP) ||| (b -> SKIP)\n", "P", 3), "<> | a | a,b | a,b,✓ | b | b,a | b,a,✓");
  EXPECT_EQ(tracesOf("P = SKIP [| {a} |] (b -> SKIP)\n", "P", 3), "<> | b | b,✓");  // distributed termination
  EXPECT_EQ(tracesOf("P = SKIP [| {a} |] (a -> SKIP)\n", "P", 3), "<>");           // SKIP refuses a
}

TEST(CspProcessSemantics, Renaming) {
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP)[[a <- c]]\n", "P", 3), "<> | c | c,b");
  EXPECT_EQ(tracesOf("P = (a -> STOP)[[a <- b, a <- c]]\n", "P", 2), "<> | b | c");
  EXPECT_EQ(tracesOf("P = (n.1 -> STOP)[[n <- m]]\n", "P", 2), "<> | m.1");
  EXPECT_EQ(tracesOf("P = (n.1 -> STOP)[[n.x <- m.(x+1) | x <- {0..1}]]\n", "P", 2), "<> | m.2");
}

TEST(CspProcessSemantics, RunChaosEvents) {
  EXPECT_EQ(tracesOf("P = RUN({a, b})\n", "P", 2), "<> | a | a,a | a,b | b | b,a | b,b");
  EXPECT_EQ(tracesOf("P = CHAOS({a})\n", "P", 2), "<> | a | a,a");
  EXPECT_EQ(tracesOf("channel t\nP = RUN(diff(Events, {|a, b, c, d, n, m|}))\n", "P", 1),
            "<> | e.0.0 | e.0.1 | e.1.0 | e.1.1 | t");
  ProcessFixture f(std::string(kChannels) + "P = CHAOS({a})\n");
  auto sys = f.compile("P");
  ASSERT_TRUE(sys);
  std::string s;
  sys->initialState(s);
  EXPECT_FALSE(stable(*sys, s));  // CHAOS chooses internally between STOP and offering a
}

TEST(CspProcessSemantics, Prioritise) {
  EXPECT_EQ(tracesOf("P = prioritise(a -> STOP [] b -> STOP, <{a}, {b}>)\n", "P", 2), "<> | a");
  EXPECT_EQ(tracesOf("P = prioritise(a -> STOP [] c -> STOP, <{a}, {b}>)\n", "P", 2), "<> | a | c");  // c in no group
  // τ ranks with the first group, so it pre-empts b
  EXPECT_EQ(tracesOf("P = prioritise((b -> STOP [] c -> STOP) \\ {c}, <{}, {b}>)\n", "P", 2), "<>");
}

TEST(CspProcessSemantics, FiniteStateRecursion) {
  ProcessFixture f(std::string(kChannels) + "P(k) = n!k -> P((k+1)%3)\nQ = a -> Q [] b -> Q\n");
  auto p = f.compile("P", {Value::integer(0)});
  auto q = f.compile("Q");
  ASSERT_TRUE(p && q);
  EXPECT_EQ(traces(*p, 4), "<> | n.0 | n.0,n.1 | n.0,n.1,n.2 | n.0,n.1,n.2,n.0");
  EXPECT_LE(reachable(*p).size(), 4u);
  EXPECT_LE(reachable(*q).size(), 2u);
  EXPECT_EQ(p->stateWidth(), 4u);
}

TEST(CspProcessSemantics, ProcessArgumentsAndLocalProcesses) {
  EXPECT_EQ(tracesOf("Twice(X) = X ; X\nP = Twice(a -> SKIP)\n", "P", 3), "<> | a | a,a | a,a,✓");
  EXPECT_EQ(tracesOf("Twice(X) = X ; X\nA = a -> SKIP\nP = Twice(A)\n", "P", 3), "<> | a | a,a | a,a,✓");
  EXPECT_EQ(tracesOf("P(k) = let Q(j) = n!j -> STOP within Q(k)\nR = P(1)\n", "R", 2), "<> | n.1");
}

TEST(CspProcessSemantics, UnguardedRecursionIsAnError) {
  ProcessFixture f(std::string(kChannels) + "P = P [] a -> STOP\n");
  auto sys = f.compile("P");
  ASSERT_TRUE(sys);
  traces(*sys, 2);
  EXPECT_GT(sys->errors(), 0u);
}

}  // namespace
}  // namespace rc::csp::test

namespace rc::csp::test {
namespace {

TEST(CspProcessSemantics, ReplicatedSequenceAndSharing) {
  EXPECT_EQ(tracesOf("P = ; x:<2, 0> @ n.x -> SKIP\n", "P", 3), "<> | n.2 | n.2,n.0 | n.2,n.0,✓");
  EXPECT_EQ(tracesOf("P = [| {a} |] x:{0, 1} @ a -> n.x -> SKIP\n", "P", 4),
            "<> | a | a,n.0 | a,n.0,n.1 | a,n.0,n.1,✓ | a,n.1 | a,n.1,n.0 | a,n.1,n.0,✓");
  EXPECT_EQ(tracesOf("S(s) = if null(s) then SKIP else n.head(s) -> S(tail(s))\nP = S(<1, 2>)\n", "P", 3),
            "<> | n.1 | n.1,n.2 | n.1,n.2,✓");
}

TEST(CspProcessSemantics, WorksWithTheCheckerAndDescribesStates) {
  ProcessFixture f(std::string(kChannels) + "P = a -> (b -> P [] c -> STOP)\n");
  auto sys = f.compile("P");
  ASSERT_TRUE(sys);
  auto ex = check::explicate(*sys);
  EXPECT_EQ(ex.result.verdict, check::Verdict::Holds);
  EXPECT_EQ(ex.lts.stateCount(), 3u);  // P (also after b: the call is one node), the choice, STOP
  std::string s;
  sys->initialState(s);
  EXPECT_EQ(sys->describeState(s), "P");
}

}  // namespace
}  // namespace rc::csp::test
