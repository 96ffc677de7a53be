// FDR 4's synchronising operators and linked parallel: `P [+ A +] Q`, `P /+ A +\ Q`,
// `P [a <-> b] Q` (several links, comprehensions), and the toolkit's timeouts built on them
// (`TimeOut_1`, `TimedInterrupt`, …). Trace sets derived by hand from the FDR manual's rules:
//   [+ A +]: an event of A needs both sides and leaves the choice open; any other event (or ✓)
//            of either side resolves the choice to that side.
//   /+ A +\: an event of A needs both sides; P's other events go on; Q's other events interrupt.
//   [a <-> b]: P's a and Q's b happen together and are hidden; a linked event of either side
//            never happens alone; the other events are each side's own.
#include "csp/process_fixture.h"

namespace rc::csp::test {
namespace {

constexpr const char* kChannels = "channel a, b, c, tock\nchannel n : {0..2}\nchannel e : {0,1}.{0,1,2}\n";

std::string tracesOf(const std::string& defs, const std::string& name, size_t len) {
  ProcessFixture f(std::string(kChannels) + defs);
  EXPECT_FALSE(f.diags.hasErrors()) << f.messages();
  return f.traces(name, len);
}

TEST(CspSyncForms, SynchronisingExternalChoice) {
  // a is in A: both do it, and the choice stays open between b and c.
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) [+ {a} +] (a -> c -> STOP)\n", "P", 3), "<> | a | a,b | a,c");
  // The right side never offers a, so a cannot happen; b resolves.
  EXPECT_EQ(tracesOf("P = (a -> STOP) [+ {a} +] (b -> STOP)\n", "P", 2), "<> | b");
  // Over {} it is external choice: after a, b is gone.
  EXPECT_EQ(tracesOf("P = (a -> c -> STOP) [+ {} +] (b -> STOP)\n", "P", 2), "<> | a | a,c | b");
  // It binds as [] does: (a -> STOP [+ {a} +] a -> STOP) [] b -> STOP.
  EXPECT_EQ(tracesOf("P = a -> STOP [+ {a} +] a -> STOP [] b -> STOP\n", "P", 2), "<> | a | b");
}

TEST(CspSyncForms, SynchronisingInterrupt) {
  // a is P's own; b needs both; after b, Q's c interrupts.
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) /+ {b} +\\ (b -> c -> STOP)\n", "P", 3), "<> | a | a,b | a,b,c");
  // Over {} it is interrupt.
  EXPECT_EQ(tracesOf("P = (a -> STOP) /+ {} +\\ (c -> STOP)\n", "P", 2), "<> | a | a,c | c");
  // P's ✓ ends the whole.
  EXPECT_EQ(tracesOf("P = SKIP /+ {a} +\\ (c -> STOP)\n", "P", 2), "<> | c | ✓");
}

TEST(CspSyncForms, LinkedParallel) {
  // a (left) with c (right) is one hidden step; b and n.1 follow in either order.
  EXPECT_EQ(tracesOf("P = (a -> b -> STOP) [a <-> c] (c -> n!1 -> STOP)\n", "P", 2), "<> | b | b,n.1 | n.1 | n.1,b");
  // Channels: n.v with e.1.v for every v; the right's e.1.1 meets the left's n.1.
  EXPECT_EQ(tracesOf("P = (n?x -> a -> STOP) [n <-> e.1] (e.1.1 -> b -> STOP)\n", "P", 2), "<> | a | a,b | b | b,a");
  // A comprehension: n.x with e.x.x; the left's n.1 is linked (to e.1.1, which the right does
  // not offer), so it never happens alone; the right's e.0.1 is not linked and happens alone.
  EXPECT_EQ(tracesOf("P = (n.0 -> a -> STOP [] n.1 -> STOP) [n.x <-> e.x.x | x <- {0, 1}] "
                     "(e.0.0 -> b -> STOP [] e.0.1 -> STOP)\n",
                     "P", 2),
            "<> | a | a,b | b | b,a | e.0.1");
  // Several links; terminated sides end together.
  EXPECT_EQ(tracesOf("P = (a -> b -> SKIP) [a <-> c, b <-> n.0] (c -> n.0 -> SKIP)\n", "P", 1), "<> | ✓");
}

TEST(CspSyncForms, TimeoutsOfTheToolkit) {
  // TimeOut_1(P, Q): P within this time unit, else Q after one tock.
  EXPECT_EQ(tracesOf("Timed(OneStep) { P = TimeOut_1(a -> STOP, b -> STOP) }\n", "P", 2),
            "<> | a | a,tock | tock | tock,b | tock,tock");
  // TimedInterruptSeq(e, 2, Q): e (then SKIP, the toolkit's untimed ✓) in either of two time
  // units, else Q.
  EXPECT_EQ(tracesOf("Timed(OneStep) { P = TimedInterruptSeq(a, 2, c -> STOP) }\n", "P", 3),
            "<> | a | a,✓ | tock | tock,a | tock,a,✓ | tock,tock | tock,tock,c | tock,tock,tock");
}

}  // namespace
}  // namespace rc::csp::test
