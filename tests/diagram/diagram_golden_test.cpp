// Golden SVGs of the examples: every element of every folder under examples/ is drawn and
// compared byte for byte with tests/diagram/golden/<example>/<file>.svg, so any change to what a
// user sees (layout, labels, ids, styling) shows up as a diff to review. After an intended
// change, `RC_UPDATE_GOLDEN=1 ./tests/test_diagram --gtest_filter=DiagramGolden.*` rewrites
// the files; look at them before committing (Graphviz is Debian 12's, as in CI).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "diagram/diagram.h"
#include "sema/driver.h"

namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DiagramGolden, EveryExampleElementIsDrawnAsItsGoldenSvg) {
  const fs::path examples = fs::path(RC_SOURCE_DIR) / "examples";
  const fs::path golden = fs::path(RC_SOURCE_DIR) / "tests" / "diagram" / "golden";
  const bool update = std::getenv("RC_UPDATE_GOLDEN") != nullptr;
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(examples)) {
    if (!entry.is_directory()) continue;
    const std::string example = entry.path().filename().string();
    auto project = rc::sema::checkPaths({entry.path().string()});
    ASSERT_FALSE(project->diags.hasErrors()) << example;
    for (const auto& element : rc::diagram::listElements(project->model)) {
      SCOPED_TRACE(example + "/" + element.fileName);
      const auto graph = rc::diagram::buildGraph(project->model, element);
      const auto layout = rc::diagram::layoutGraph(graph);
      ASSERT_EQ(layout.error, "");
      const std::string svg = rc::diagram::renderSvg(graph, layout);
      const fs::path file = golden / example / element.fileName;
      if (update) {
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << svg;
      }
      ASSERT_TRUE(fs::exists(file)) << file << " is missing: run with RC_UPDATE_GOLDEN=1 and look at it";
      EXPECT_TRUE(readFile(file) == svg) << file << " differs from what is drawn now";
      ++compared;
    }
  }
  EXPECT_GT(compared, 10u);
}

}  // namespace
