// Timed sections (FDR's tock translation) and model elements embedded through ModelResolver.
#include "check/explicit_lts.h"
#include "csp/process_fixture.h"

namespace rc::csp::test {
namespace {

std::string timedTraces(const std::string& script, const std::string& name, size_t len) {
  ProcessFixture f("channel a, b\n" + script);
  EXPECT_FALSE(f.diags.hasErrors()) << f.messages();
  return f.traces(name, len);
}

TEST(CspProcessTimed, PrefixAndStopLetTimePass) {
  EXPECT_EQ(timedTraces("Timed(OneStep) {\n  P = a -> STOP\n}\n", "P", 2), "<> | a | a,tock | tock | tock,a | tock,tock");
  // Outside a section STOP and prefixes do not offer tock.
  EXPECT_EQ(timedTraces("channel tock\nP = a -> STOP\n", "P", 2), "<> | a");
  EXPECT_EQ(timedTraces("P = TSTOP\n", "P", 2), "<> | tock | tock,tock");
}

TEST(CspProcessTimed, TockIsATimedSystemsEvent) {
  ProcessFixture f("channel a\nTimed(OneStep) {\n  P = a -> STOP\n}\n");
  auto sys = f.compile("P");
  ASSERT_TRUE(sys);
  ASSERT_TRUE(sys->tockEvent());
  EXPECT_EQ(sys->eventName(*sys->tockEvent()), "tock");
}

TEST(CspProcessTimed, ChoiceSynchronisesTock) {
  // tock does not resolve the choice: after tock both a and b remain.
  EXPECT_EQ(timedTraces("Timed(OneStep) {\n  P = a -> STOP [] b -> STOP\n}\n", "P", 2),
            "<> | a | a,tock | b | b,tock | tock | tock,a | tock,b | tock,tock");
}

TEST(CspProcessTimed, WaitAndTimedPriority) {
  EXPECT_EQ(timedTraces("Timed(OneStep) {\n  P = timed_priority(WAIT(2) ; a -> STOP)\n}\n", "P", 3),
            "<> | tock | tock,tock | tock,tock,a | tock,tock,tock");
  // a deadline of 0 after b: no tock between b and a
  EXPECT_EQ(timedTraces("Timed(OneStep) {\n  D = timed_priority(b -> Deadline(a -> SKIP, 0))\n}\n", "D", 3),
            "<> | b | b,a | b,a,✓ | tock | tock,b | tock,b,a | tock,tock | tock,tock,b | tock,tock,tock");
}

TEST(CspProcessTimed, InterleavingSynchronisesTock) {
  ProcessFixture f("channel a, b\nTimed(OneStep) {\n  P = a -> STOP ||| b -> STOP\n}\n");
  auto sys = f.compile("P");
  ASSERT_TRUE(sys);
  // One tock passes for both sides: a tock never leads to a state where only one side moved on.
  EXPECT_EQ(reachable(*sys).size(), 5u);  // P, then the four pairs of (waiting, done)
  EXPECT_EQ(traces(*sys, 2), "<> | a | a,b | a,tock | b | b,a | b,tock | tock | tock,a | tock,b | tock,tock");
}

// A model with one machine: `M::e.in` then `M::e.out`, repeatedly, and channel M::f : {in}.{0,1}.
struct FakeModel : ModelResolver {
  int built = 0;
  std::vector<std::string> channelNames() override { return {"M::e", "M::f"}; }
  bool channelEvents(std::string_view name, std::vector<std::vector<Value>>& out) override {
    if (name == "M::e") {
      out = {{Value::name("in")}, {Value::name("out")}};
      return true;
    }
    if (name == "M::f") {
      out = {{Value::name("in"), Value::integer(0)}, {Value::name("in"), Value::integer(1)}};
      return true;
    }
    return false;
  }
  std::optional<Value> value(std::string_view name) override {
    if (name == "in" || name == "out") return Value::name(std::string(name));
    return std::nullopt;
  }
  bool isProcess(std::string_view name) override { return name == "M::O__"; }
  std::unique_ptr<check::TransitionSystem> process(std::string_view name, const std::vector<Value>& args,
                                                   std::string* error) override {
    if (name != "M::O__" || args.size() != 1) {
      *error = "M::O__ takes one argument";
      return nullptr;
    }
    ++built;
    auto lts = std::make_unique<check::ExplicitLts>();
    auto in = lts->addEvent("M::e.in"), out = lts->addEvent("M::e.out");
    auto s0 = lts->addState(), s1 = lts->addState();
    lts->addTransition(s0, in, s1);
    lts->addTransition(s1, out, s0);
    return lts;
  }
  bool eventSet(std::string_view name, std::vector<std::string>& names) override {
    if (name != "M::sem__events") return false;
    names = {"M::e.in", "M::e.out"};
    return true;
  }
};

TEST(CspProcessModel, EmbeddedElementHiddenAndComposed) {
  FakeModel model;
  ProcessFixture f(
      "Impl = M::O__(0) \\ {| M::e.out |}\n"
      "Spec = M::e.in -> M::e.out -> Spec\n"
      "Both = M::O__(0) [| {| M::e |} |] Spec\n"
      "Inputs = M::f.in?x -> M::e.out -> STOP\n"
      "Alpha = RUN(M::sem__events)\n"
      "All = RUN(Events)\n",
      &model);
  ASSERT_FALSE(f.diags.hasErrors()) << f.messages();
  EXPECT_EQ(f.traces("Impl", 2), "<> | M::e.in | M::e.in,M::e.in");
  EXPECT_EQ(f.traces("Both", 3), "<> | M::e.in | M::e.in,M::e.out | M::e.in,M::e.out,M::e.in");
  EXPECT_EQ(f.traces("Inputs", 2), "<> | M::f.in.0 | M::f.in.0,M::e.out | M::f.in.1 | M::f.in.1,M::e.out");
  EXPECT_EQ(f.traces("Alpha", 1), "<> | M::e.in | M::e.out");
  EXPECT_EQ(f.traces("All", 1), "<> | M::e.in | M::e.out | M::f.in.0 | M::f.in.1");
  auto both = f.compile("Both");
  ASSERT_TRUE(both);
  EXPECT_EQ(reachable(*both).size(), 3u);  // Both, then the two states of the machine
}

TEST(CspProcessModel, LetValuesAsModelArguments) {
  // As the AlphaAlgorithm assertions write it: constants bound by `let`, the element hidden.
  FakeModel model;
  ProcessFixture f(
      "Impl = let\n  id__ = 0\n  k = id__ + 1\nwithin\n  M::O__(k)\n  \\diff(Events, {|M::e.in|})\n", &model);
  ASSERT_FALSE(f.diags.hasErrors()) << f.messages();
  EXPECT_EQ(f.traces("Impl", 2), "<> | M::e.in | M::e.in,M::e.in");
  EXPECT_EQ(model.built, 1);
}

TEST(CspProcessModel, RenamingAModelElement) {
  FakeModel model;
  ProcessFixture f("channel x : {in, out}\nR = M::O__(1)[[ M::e <- x ]]\n", &model);
  ASSERT_FALSE(f.diags.hasErrors()) << f.messages();
  EXPECT_EQ(f.traces("R", 2), "<> | x.in | x.in,x.out");
}

TEST(CspProcessModel, UnknownModelElementIsReported) {
  ProcessFixture f("P = N::O__(0)\n");
  EXPECT_FALSE(f.lib->compile("P"));
  EXPECT_NE(f.messages().find("'N::O__' is not a process"), std::string::npos) << f.messages();
}

}  // namespace
}  // namespace rc::csp::test
