// `robochart verify --format junit`: the JUnit XML structure CI servers read (testsuites >
// testsuite > testcase, with failure / error / skipped inside a test case), on a project whose
// assertions hold, fail and cannot be checked, with the counter-example as the failure.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_test_support.h"
#include "diagram/xml_check.h"

namespace {

using namespace rc::testing;

const char* kModel = kLoopEndsModel;

// L1 holds in both semantics, E2 fails (Ends terminates), N1 names nothing (an error), X1 is a
// refinement stopped by --max-states in the test that sets it.
const char* kAssertions = R"(import p::*
assertion L1: p::Loop is deadlock-free.
untimed assertion E2: p::Ends is deadlock-free.
untimed assertion N1: p::Nowhere is deadlock-free.
)";

std::vector<const XmlElement*> named(const XmlCheck& doc, const std::string& name) {
  std::vector<const XmlElement*> out;
  for (const auto& e : doc.elements)
    if (e.name == name) out.push_back(&e);
  return out;
}

TEST(VerifyJUnit, StructureOfHoldingFailingAndErrorAssertions) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", kAssertions}});
  auto r = runStdout("verify --format junit --no-warnings " + p.path());
  EXPECT_EQ(r.status, 1) << r.output;  // not every assertion holds
  const XmlCheck doc = checkXml(r.output);
  ASSERT_TRUE(doc.ok) << doc.error << "\n" << r.output;
  ASSERT_FALSE(doc.elements.empty());
  EXPECT_EQ(doc.elements.front().name, "testsuites");
  EXPECT_EQ(doc.elements.front().attrs.at("tests"), "4");
  EXPECT_EQ(doc.elements.front().attrs.at("failures"), "1");
  EXPECT_EQ(doc.elements.front().attrs.at("errors"), "1");

  auto suites = named(doc, "testsuite");
  ASSERT_EQ(suites.size(), 1u);
  EXPECT_EQ(suites[0]->parent, "testsuites");
  EXPECT_NE(suites[0]->attrs.at("name").find("m.assertions"), std::string::npos);
  EXPECT_EQ(suites[0]->attrs.at("tests"), "4");

  // One test case per assertion and semantics, in source order.
  std::vector<std::string> cases;
  for (const auto* c : named(doc, "testcase")) {
    EXPECT_EQ(c->parent, "testsuite");
    EXPECT_TRUE(c->attrs.count("classname") && c->attrs.count("time"));
    cases.push_back(c->attrs.at("name"));
  }
  EXPECT_EQ(cases, (std::vector<std::string>{"L1 (untimed)", "L1 (timed)", "E2 (untimed)", "N1"}));

  auto failures = named(doc, "failure");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0]->parent, "testcase");
  // The counter-example's trace, escaped: `<` of the trace as &lt;.
  EXPECT_NE(failures[0]->attrs.at("message").find("trace: &lt;p::Ends::e.in"), std::string::npos)
      << failures[0]->attrs.at("message");
  // The initial transition is chased (verify.md, "Reductions"): e.in is the first step.
  EXPECT_NE(r.output.find("1. p::Ends::e.in"), std::string::npos) << "the steps are the failure's text:\n" << r.output;

  auto errors = named(doc, "error");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->parent, "testcase");
  EXPECT_NE(errors[0]->attrs.at("message").find("&apos;p::Nowhere&apos;"), std::string::npos)
      << errors[0]->attrs.at("message");
}

TEST(VerifyJUnit, StoppedChecksAreErrorsOfEachSemantics) {
  TempProject p(Files{{"m.rct", kModel}, {"m.assertions", "import p::*\nassertion L1: p::Loop is deadlock-free.\n"}});
  // Without the reduction Loop has two states, more than --max-states allows.
  auto r = runStdout("verify --format junit --max-states 1 --no-reduction " + p.path());
  const XmlCheck doc = checkXml(r.output);
  ASSERT_TRUE(doc.ok) << doc.error << "\n" << r.output;
  EXPECT_EQ(named(doc, "testcase").size(), 2u);
  EXPECT_EQ(named(doc, "error").size(), 2u) << r.output;
  EXPECT_EQ(doc.elements.front().attrs.at("errors"), "2");
}

}  // namespace
