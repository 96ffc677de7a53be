// The case study's report in a real browser: headless Chromium loads index.html from disk, and
// the page must render — its script ran without a console error, the SVGs are in the DOM, the
// earlier design's R4 counter-example is highlighted on Movement, the simulation's pictures are
// there — and a screenshot is taken.
// Skips (with a message) only where Chromium is not installed or cannot start.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli/cli_test_support.h"

namespace fs = std::filesystem;

namespace {

using namespace rc::testing;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

std::string chromiumPath() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (access(candidate, X_OK) == 0) return candidate;
  return "";
}

struct Browser {
  std::string command;  // chromium and the flags every run needs
  bool ok = false;
  std::string why;      // when not ok
};

// Chromium headless with a profile of its own; as root it refuses to start without
// --no-sandbox (its sandbox needs an unprivileged user), so root gets that flag.
Browser startBrowser(const fs::path& profile) {
  Browser b;
  const std::string exe = chromiumPath();
  if (exe.empty()) {
    b.why = "chromium is not installed (scripts/install-deps.sh installs it)";
    return b;
  }
  b.command = exe + " --headless --disable-gpu --hide-scrollbars --no-first-run --user-data-dir=" + profile.string();
  if (geteuid() == 0) b.command += " --no-sandbox";
  auto probe = runShell(b.command + " --dump-dom about:blank 2>&1");
  if (probe.output.find("<html") == std::string::npos) {
    b.why = "chromium cannot run here: " + probe.output.substr(0, 400);
    return b;
  }
  b.ok = true;
  return b;
}

TEST(ReportBrowser, CaseStudyPageRendersWithTheR4CounterExampleHighlighted) {
  TempProject p(Files{{"unused.rct", "package unused\n"}});
  const fs::path profile = p.dir / "profile";
  Browser browser = startBrowser(profile);
  if (!browser.ok) GTEST_SKIP() << browser.why;

  const std::string examples = std::string(RC_SOURCE_DIR) + "/examples/";
  const fs::path out = p.dir / "report";
  // With the default scenario, as `make run` writes it: the simulation's pictures are in the page too.
  auto r = runRobochart("report " + examples + "exploration-robot " + examples + "exploration-robot-v1 -o " +
                        out.string() + " --scenario " + examples + "exploration-robot/scenarios/default.json");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string url = "file://" + (out / "index.html").string();

  // The DOM after the script ran, and the console on stderr (--enable-logging).
  auto dom = runShell(browser.command + " --enable-logging=stderr --v=0 --dump-dom " + url + " 2>" +
                      (p.dir / "console.txt").string());
  const std::string console = readFile(p.dir / "console.txt");
  EXPECT_EQ(console.find("CONSOLE"), std::string::npos) << "console messages:\n" << console;
  EXPECT_EQ(console.find("Uncaught"), std::string::npos) << console;
  const std::string& html = dom.output;
  EXPECT_NE(html.find("data-report-script=\"done\""), std::string::npos) << "the page's script did not finish";
  // Both designs' four diagrams, and the three counter-example diagrams (v1's R3, R4... drawn once each).
  EXPECT_GE(count(html, "<svg"), 12u);
  EXPECT_NE(html.find("id=\"p0-simulation\""), std::string::npos);
  EXPECT_NE(html.find("<span class=\"verdict-holds\">conforms</span>"), std::string::npos);
  EXPECT_NE(html.find("id=\"stm:ExplorationRobotV1::Movement\""), std::string::npos);
  const size_t r4 = html.find("id=\"p1-R4ReadOdometer-timed\"");
  ASSERT_NE(r4, std::string::npos) << "no R4 counter-example for the earlier design";
  const std::string section = html.substr(r4, html.find("<h4", r4 + 1) - r4);
  EXPECT_NE(section.find("id=\"state:ExplorationRobotV1::Movement::Searching::Avoiding::Watch\" class=\"state visited failing\""),
            std::string::npos);
  EXPECT_GE(count(section, "visited"), 5u);
  EXPECT_NE(section.find("class=\"step failing\""), std::string::npos);

  // A screenshot of the page: a PNG of the window's size with more than a blank page's bytes.
  const fs::path shot = p.dir / "report.png";
  auto s = runShell(browser.command + " --window-size=1300,1800 --screenshot=" + shot.string() + " " + url + " 2>&1");
  ASSERT_TRUE(fs::exists(shot)) << s.output;
  const std::string png = readFile(shot);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 1300u);
  EXPECT_EQ(be32(20), 1800u);
  EXPECT_GT(png.size(), 50000u) << "the screenshot looks blank";
}

}  // namespace
