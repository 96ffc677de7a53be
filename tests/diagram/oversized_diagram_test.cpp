// Machines beyond what Graphviz can lay out, found by the hostile-input suite: states nested 60
// deep took minutes (the diagram draws kMaxDrawnNesting levels and says that more is inside), and
// 40,000 states ran out of memory and crashed (more than kMaxDrawnItems is not drawn, and said).
#include <gtest/gtest.h>

#include <chrono>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "cli/run_command.h"
#include "diagram/diagram.h"
#include "sema/driver.h"

namespace {

// A machine whose state N0 holds N1, which holds N2, … down to N`depth`.
std::string nestedMachine(int depth) {
  std::string open, close;
  for (int i = 0; i < depth; ++i) {
    const std::string k = std::to_string(i);
    open += "state N" + k + " {\ninitial j" + k + "\n";
    close = "transition u" + k + " { from j" + k + " to N" + std::to_string(i + 1) + " }\n}\n" + close;
  }
  return "package P\nstm S {\ninitial i\n" + open + "state N" + std::to_string(depth) + " { }\n" + close +
         "transition t { from i to N0 }\n}\n";
}

TEST(OversizedDiagram, CompositesBelowTheLimitAreDrawnAsPlainStates) {
  auto p = rc::sema::checkBuffers({{"m.rct", nestedMachine(60)}});
  ASSERT_FALSE(p->diags.hasErrors());
  auto elements = rc::diagram::listElements(p->model);
  ASSERT_EQ(elements.size(), 1u);
  const auto start = std::chrono::steady_clock::now();
  rc::diagram::Graph g = rc::diagram::buildGraph(p->model, elements[0]);
  rc::diagram::Layout layout = rc::diagram::layoutGraph(g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(layout.error.empty()) << layout.error;
  size_t composites = 0;
  const rc::diagram::Node* deepest = nullptr;
  for (const auto& n : g.nodes) {
    if (n.composite) ++composites;
    if (n.kind == rc::diagram::NodeKind::State) deepest = &n;
  }
  EXPECT_EQ(composites, static_cast<size_t>(rc::diagram::kMaxDrawnNesting));
  ASSERT_TRUE(deepest);
  EXPECT_EQ(deepest->id, "state:P::S::" + [] {
    std::string path;
    for (int i = 0; i <= rc::diagram::kMaxDrawnNesting; ++i) path += (i ? "::N" : "N") + std::to_string(i);
    return path;
  }());
  ASSERT_FALSE(deepest->lines.empty());
  EXPECT_NE(deepest->lines.back().find("states inside not drawn"), std::string::npos) << deepest->lines.back();
  std::printf("[ info ] a 60-level machine drawn in %.2f s\n", seconds);
}

// A ring of `n` states, and a small machine beside it.
std::string ringAndSmallMachine(int n) {
  std::string s = "package P\nstm Ring {\ninitial i\n";
  for (int k = 0; k < n; ++k) s += "state s" + std::to_string(k) + " { }\n";
  s += "transition t { from i to s0 }\n";
  for (int k = 0; k < n; ++k)
    s += "transition t" + std::to_string(k) + " { from s" + std::to_string(k) + " to s" + std::to_string((k + 1) % n) +
         " }\n";
  return s + "}\nstm Small { initial i state A { } transition t { from i to A } }\n";
}

TEST(OversizedDiagram, AMachineTooLargeToLayOutIsNamedNotDrawn) {
  const int n = static_cast<int>(rc::diagram::kMaxDrawnItems) / 2 + 10;
  auto p = rc::sema::checkBuffers({{"m.rct", ringAndSmallMachine(n)}});
  ASSERT_FALSE(p->diags.hasErrors());
  auto elements = rc::diagram::listElements(p->model);
  ASSERT_EQ(elements.size(), 2u);
  rc::diagram::Layout layout = rc::diagram::layoutGraph(rc::diagram::buildGraph(p->model, elements[0]));
  EXPECT_TRUE(layout.tooLarge);
  EXPECT_EQ(layout.error, "too large to draw: " + std::to_string(n + 1) + " states, junctions or blocks and " +
                              std::to_string(n + 1) + " transitions or connections, more than 10000 in all");

  // The command draws the small machine, names the large one and exits 1.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rc-oversized-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "m.rct") << ringAndSmallMachine(n);
  auto r = rc::testing::runRobochart("diagram " + (dir / "m.rct").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("P::Ring: too large to draw"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("drew 1 diagram in"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out/P.Small.svg"));
  EXPECT_FALSE(fs::exists(dir / "out/P.Ring.svg"));
  fs::remove_all(dir);
}

}  // namespace
