// A machine of 40,000 states (issue 18): node names are resolved and junction degrees checked
// through per-container indexes, not a scan per transition, and a mistake at the far end is
// still found and located.
#include <gtest/gtest.h>

#include <string>

#include "sema/driver.h"

namespace {

std::string chain(int states, const std::string& lastTarget) {
  std::string text = "interface I { event e }\nstm S { uses I initial i0 junction j\n";
  for (int k = 0; k < states; ++k) text += "  state s" + std::to_string(k) + " { }\n";
  text += "  transition t0 { from i0 to s0 }\n";
  for (int k = 0; k + 1 < states; ++k)
    text += "  transition t" + std::to_string(k + 1) + " { from s" + std::to_string(k) + " to s" +
            std::to_string(k + 1) + " trigger e }\n";
  text += "  transition tj { from j to s0 }\n";
  text += "  transition last { from s" + std::to_string(states - 1) + " to " + lastTarget + " trigger e }\n}\n";
  return text;
}

TEST(LargeMachine, FortyThousandStatesCheck) {
  auto ok = rc::sema::checkBuffers({{"big.rct", chain(40000, "j")}});
  EXPECT_FALSE(ok->diags.hasErrors());
  auto bad = rc::sema::checkBuffers({{"big.rct", chain(40000, "s40000")}});
  ASSERT_TRUE(bad->diags.hasErrors());
  bool located = false;
  for (const auto& d : bad->diags.all())
    located = located || (d.severity == rc::Severity::Error && d.message.find("s40000") != std::string::npos &&
                          bad->sources.lineCol(d.range.file, d.range.begin).line == 40000 + 40000 + 4);
  EXPECT_TRUE(located);
}

}  // namespace
