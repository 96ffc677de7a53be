// A function whose postcondition calls itself for ever is an error that says so once (found by
// the hostile suite: the message repeated "calling f (its postcondition): " at each of the 64
// levels, 2 KB on one line). A chain of different functions still names each.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"

namespace {

using namespace rc::testing;

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(RecursiveFunctionMessage, RecursionIsNamedOnce) {
  TempProject p(Files{{"m.rct", "function f(n : int) : int {\n  postcondition result == f(n + 1)\n}\n"
                                "function g(n : int) : int {\n  postcondition result == f(n)\n}\n"
                                "stm S {\n  var x : int\n  initial i\n  state A { entry x = g(0) }\n"
                                "  transition t { from i to A }\n}\n"}});
  auto r = runRobochart("explore " + p.path() + " --target S");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("m.rct:10:23: calling g (its postcondition): calling f: its postconditions recurse more "
                          "than 64 calls deep"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(count(r.output, "calling f"), 1u) << r.output;
}

}  // namespace
