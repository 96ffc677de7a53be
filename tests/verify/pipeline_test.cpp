// The verification pipeline on its own, without the command line: a project loaded from memory,
// its assertions collected, each verified into plain data (verify/result.h) that a front end
// reads without the transition system that produced it.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "sema/driver.h"
#include "verify/assertions.h"
#include "verify/checks.h"
#include "verify/progress.h"
#include "verify/target.h"

namespace {

using namespace rc::verify;

const char* kModel = R"(package p
interface I { event e }
stm Loop { uses I initial i0 state A { } transition t0 { from i0 to A } transition t1 { from A to A trigger e } }
stm Ends { uses I initial i0 state A { } final F transition t0 { from i0 to A } transition t1 { from A to F trigger e } }
)";

const char* kAssertions = R"(import p::*
assertion L1: p::Loop is deadlock-free.
untimed assertion E2: p::Ends is deadlock-free.
untimed assertion N1: p::Nowhere is deadlock-free.
)";

std::unique_ptr<rc::sema::Project> loadProject() {
  auto project = rc::sema::checkBuffers({{"m.rct", kModel}, {"m.assertions", kAssertions}});
  EXPECT_TRUE(project);
  return project;
}

const AssertionEntry& entryNamed(const std::vector<AssertionEntry>& entries, const std::string& name) {
  for (const auto& e : entries)
    if (e.name == name) return e;
  ADD_FAILURE() << "no assertion " << name;
  return entries.front();
}

// Counts what the pipeline reports, as a front end's progress display would receive it.
struct RecordingProgress final : CheckProgress {
  std::vector<std::string> begun;
  int ended = 0;
  void begin(std::string what) override { begun.push_back(std::move(what)); }
  void update(const rc::check::Statistics&) override {}
  void end() override { ++ended; }
};

TEST(VerifyPipeline, CollectsAssertionsInSourceOrder) {
  auto project = loadProject();
  auto entries = collectAssertions(project->model, {});
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "L1");
  EXPECT_EQ(entries[1].name, "E2");
  EXPECT_EQ(entries[2].name, "N1");
  EXPECT_EQ(entries[1].line, 3u);
}

TEST(VerifyPipeline, HoldingAssertionHasOneResultPerSemantics) {
  auto project = loadProject();
  auto entries = collectAssertions(project->model, {});
  RecordingProgress progress;
  VerifySettings settings;
  settings.progress = &progress;
  auto r = verifyAssertion(*project, entryNamed(entries, "L1"), settings);
  EXPECT_EQ(r.verdict, AssertionVerdict::Holds) << r.message;
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_EQ(r.results[0].semantics, "untimed");
  EXPECT_EQ(r.results[1].semantics, "timed");
  EXPECT_GT(r.states, 0u);
  EXPECT_EQ(progress.begun, (std::vector<std::string>{"L1 (untimed)", "L1 (timed)"}));
  EXPECT_EQ(progress.ended, 2);
}

TEST(VerifyPipeline, FailingAssertionCarriesItsCounterExampleAsData) {
  auto project = loadProject();
  auto entries = collectAssertions(project->model, {});
  auto r = verifyAssertion(*project, entryNamed(entries, "E2"), VerifySettings{});
  EXPECT_EQ(r.verdict, AssertionVerdict::Fails);
  ASSERT_EQ(r.results.size(), 1u);
  ASSERT_TRUE(r.results[0].counterexample);
  const auto& ce = *r.results[0].counterexample;
  ASSERT_FALSE(ce.trace.empty());
  EXPECT_EQ(ce.trace.front(), "p::Ends::e.in");
  ASSERT_GE(ce.steps.size(), 2u);
  EXPECT_EQ(ce.steps.front().event, "");  // the initial configuration
  EXPECT_FALSE(ce.failure.empty());
}

TEST(VerifyPipeline, UnknownSubjectIsAnErrorWithAMessage) {
  auto project = loadProject();
  auto entries = collectAssertions(project->model, {});
  auto r = verifyAssertion(*project, entryNamed(entries, "N1"), VerifySettings{});
  EXPECT_EQ(r.verdict, AssertionVerdict::Error);
  EXPECT_FALSE(r.message.empty());
}

TEST(VerifyPipeline, ACancelledRunReportsInterrupted) {
  auto project = loadProject();
  auto entries = collectAssertions(project->model, {});
  std::atomic<bool> cancel{true};
  VerifySettings settings;
  settings.cancel = &cancel;
  auto r = verifyAssertion(*project, entryNamed(entries, "L1"), settings);
  EXPECT_EQ(r.verdict, AssertionVerdict::Error);
  EXPECT_NE(r.message.find("interrupted"), std::string::npos) << r.message;
}

TEST(VerifyPipeline, ResolvesTargetsBySuffix) {
  auto project = loadProject();
  std::string error;
  const auto* loop = resolveTarget(project->model, "Loop", error);
  ASSERT_NE(loop, nullptr) << error;
  EXPECT_TRUE(isBehaviouralElement(*loop));
  EXPECT_EQ(resolveTarget(project->model, "Nowhere", error), nullptr);
  EXPECT_FALSE(error.empty());
}

}  // namespace
