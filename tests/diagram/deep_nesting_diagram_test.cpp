// States nested far deeper than anyone draws (the hostile-input suite's 60 levels took Graphviz
// minutes): the diagram draws kMaxDrawnNesting levels of composites and says that more is inside.
#include <gtest/gtest.h>

#include <chrono>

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

TEST(DeepNestingDiagram, CompositesBelowTheLimitAreDrawnAsPlainStates) {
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

}  // namespace
