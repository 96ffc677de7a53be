// `core_string` bounds the `string` type exactly, as RoboTool's instantiations.csp declares it
// (`nametype core_string = LSeq({'a'}, 1)`: the strings of at most one 'a', {"a", ""}).
// Derived by hand: S takes any string on w, so its traces are every sequence of w.in.s for s in
// the carrier; with the bound that is exactly {"a", ""}; without it (the default: at most
// seqMaxLength = 2 of 'a' and 'b') "b" is a value too.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sema/driver.h"
#include "verify/assertions.h"
#include "verify/checks.h"

namespace {

using namespace rc::verify;

const char* kModel = R"(package s
interface I { event w : string }
stm S { uses I var t : string initial i0 state A { } transition t0 { from i0 to A } transition t1 { from A to A trigger w ? t } }
)";

std::map<std::string, AssertionResult> verifyAll(const char* assertions) {
  auto project = rc::sema::checkBuffers({{"m.rct", kModel}, {"m.assertions", assertions}});
  EXPECT_TRUE(project);
  std::map<std::string, AssertionResult> out;
  if (!project) return out;
  VerifySettings settings;
  for (const auto& e : collectAssertions(project->model, {})) out.emplace(e.name, verifyAssertion(*project, e, settings));
  return out;
}

TEST(StringBound, CoreStringIsTheCarrierOfString) {
  auto r = verifyAll(R"(import s::*
untimed csp C csp-begin
nametype core_string = LSeq({'a'}, 1)
Two = RUN({s::S::w.in."a", s::S::w.in.""})
assert s::S::O__(0) [T= Two
assert Two [T= s::S::O__(0)
csp-end
)");
  ASSERT_EQ(r.size(), 2u);
  for (const auto& [name, result] : r) EXPECT_EQ(result.verdict, AssertionVerdict::Holds) << name << ": " << result.message;
}

TEST(StringBound, WithoutItTheDefaultCarrierHasMoreStrings) {
  auto r = verifyAll(R"(import s::*
untimed csp C csp-begin
Two = RUN({s::S::w.in."a", s::S::w.in.""})
assert not Two [T= s::S::O__(0)
assert s::S::O__(0) :[has trace]: <s::S::w.in."b", s::S::w.in."ab">
csp-end
)");
  ASSERT_EQ(r.size(), 2u);
  for (const auto& [name, result] : r) EXPECT_EQ(result.verdict, AssertionVerdict::Holds) << name << ": " << result.message;
}

}  // namespace
