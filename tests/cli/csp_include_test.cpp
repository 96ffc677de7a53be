// issue 18 (3): a definition in an included file decides an assertion exactly as the same text
// inline does; an include that cannot be read makes the assertion `error`, never a verdict.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;

// S offers only a: the specification allowing only b is refined by no S, in traces.
const char* kModel = R"(package p
interface I { event a event b }
stm S { uses I initial i0 state s0 { } transition t0 { from i0 to s0 } transition t1 { from s0 to s0 trigger a } }
)";

std::string assertions(const std::string& blockBody) {
  return "csp Spec csp-begin\n" + blockBody + "\ncsp-end\nassertion A: p::S refines Spec in the traces model\n";
}

std::string verdictOf(const Files& files) {
  TempProject p(files);
  auto j = verifyJson(p.path());
  const auto* a = findAssertion(j, "A");
  return a ? (*a)["verdict"].get<std::string>() + " " + (*a)["message"].get<std::string>() : "missing: " + j.dump();
}

TEST(CspInclude, AnIncludedDefinitionGivesTheSameVerdictAsInline) {
  const std::string inlined = verdictOf({{"m.rct", kModel}, {"m.assertions", assertions("Spec = p::S::b.in -> STOP")}});
  const std::string included = verdictOf({{"m.rct", kModel},
                                          {"m.assertions", assertions("include \"defs/spec.csp\"")},
                                          {"defs/spec.csp", "Spec = p::S::b.in -> STOP\n"}});
  EXPECT_EQ(inlined.substr(0, 5), "fails") << inlined;
  EXPECT_EQ(included.substr(0, 5), "fails") << included;
}

TEST(CspInclude, AnUnreadableIncludeIsAnError) {
  for (const char* include : {"include \"/etc/hostname\"", "include \"../../../../etc/hostname\"", "include \"missing.csp\"",
                              "include \"defs/missing.csp\""}) {
    const std::string v = verdictOf({{"m.rct", kModel}, {"m.assertions", assertions(include)}});
    EXPECT_EQ(v.substr(0, 5), "error") << include << ": " << v;
  }
}

}  // namespace
