// Whether a name is a process is decided once per name: definitions that refer to the next
// through both branches of an `if` (as RoboTool's instantiations.csp does) took 2^depth steps.
#include <algorithm>
#include <sstream>

#include "csp/process_fixture.h"

namespace rc::csp::test {
namespace {

TEST(CspProcessNames, ChainsThroughBothBranchesAreDecidedOnce) {
  std::ostringstream script;
  script << "F0(x) = x\n";
  for (int k = 1; k <= 60; ++k)
    script << "F" << k << "(x) = if x > 0 then F" << k - 1 << "(x - 1) else F" << k - 1 << "(x + 1)\n";
  script << "P = a -> STOP\nchannel a\nQ(x) = if x > 0 then P else F60(x)\n";
  const std::string text = script.str();
  SourceManager sm;
  DiagnosticEngine diags;
  FileId f = sm.addBuffer("test.csp", text);
  Script s = parseScript(f, sm.text(f), 0, diags);
  Evaluator eval(diags);
  ProcessLibrary lib(eval, diags);
  lib.load(s);
  EXPECT_FALSE(lib.isProcessName("F60"));
  EXPECT_TRUE(lib.isProcessName("P"));
  const auto names = lib.processNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "P"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "F60"), names.end());
}

}  // namespace
}  // namespace rc::csp::test
