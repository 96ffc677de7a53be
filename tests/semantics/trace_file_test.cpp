// semantics::TraceReader and the trace header (docs/conform.md, "Trace files"): the header is
// read back as traceHeaderLines writes it, only after its magic line; events come one at a time
// with their lines; a line that is not one event is an error at that line; reading is a stream
// (the reader has read only what it handed out, plus one buffer).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "semantics/trace_file.h"

namespace {

using rc::semantics::TraceEvent;
using rc::semantics::TraceHeader;
using rc::semantics::TraceReader;

struct TempFile {
  std::filesystem::path path;
  explicit TempFile(const std::string& text) {
    path = std::filesystem::temp_directory_path() /
           ("rc-trace-file-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

std::vector<TraceEvent> allEvents(TraceReader& r) {
  std::vector<TraceEvent> out;
  for (TraceEvent e; r.next(e);) out.push_back(e);
  return out;
}

TEST(TraceFile, HeaderWrittenIsHeaderRead) {
  TraceHeader h;
  h.projects = {"/a/b", "/c/d.rct"};
  h.module = "P::M";
  h.types = "exact";
  h.sets = {{"core_nat", "{0..3}"}, {"k", "2"}};
  h.constants = {{"P::S::k", "2"}};
  std::string text;
  for (const auto& line : rc::semantics::traceHeaderLines(h)) text += line + "\n";
  EXPECT_EQ(text,
            "# robochart trace\n# project: /a/b\n# project: /c/d.rct\n# module: P::M\n# types: exact\n"
            "# set: core_nat={0..3}\n# set: k=2\n# constant: P::S::k=2\n");
  TempFile f(text + "tock\n  P::M::e.in.1  \n");
  TraceReader r;
  ASSERT_TRUE(r.open(f.path.string())) << r.error();
  EXPECT_TRUE(r.header().present);
  EXPECT_EQ(r.header().projects, h.projects);
  EXPECT_EQ(r.header().module, "P::M");
  EXPECT_EQ(r.header().types, "exact");
  EXPECT_EQ(r.header().sets, h.sets);
  EXPECT_EQ(r.header().constants, h.constants);
  const auto events = allEvents(r);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event, "tock");
  EXPECT_EQ(events[0].line, 9u);
  EXPECT_EQ(events[1].event, "P::M::e.in.1");  // blanks around it dropped
  EXPECT_EQ(events[1].line, 10u);
  EXPECT_TRUE(r.error().empty());
}

TEST(TraceFile, CommentsWithoutTheMagicLineAreNoHeader) {
  // A hand-written comment that looks like a key is not one; comments between events are skipped.
  TempFile f("# module: P::Other\n\ntock\n# module: P::Late\ntock\n");
  TraceReader r;
  ASSERT_TRUE(r.open(f.path.string())) << r.error();
  EXPECT_FALSE(r.header().present);
  EXPECT_TRUE(r.header().module.empty());
  EXPECT_EQ(allEvents(r).size(), 2u);
  EXPECT_TRUE(r.header().module.empty()) << "a key after the first event is no header";
}

TEST(TraceFile, NoLineBreakAtTheEndAndEmptyFiles) {
  TempFile last("tock\nP::M::e.out");
  TraceReader r;
  ASSERT_TRUE(r.open(last.path.string()));
  const auto events = allEvents(r);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].event, "P::M::e.out");
  TempFile empty("");
  TraceReader e;
  ASSERT_TRUE(e.open(empty.path.string()));
  EXPECT_TRUE(allEvents(e).empty());
  EXPECT_TRUE(e.error().empty());
}

TEST(TraceFile, ALineThatIsNotOneEventIsAnErrorAtThatLine) {
  // The first event line is read by open(): a bad one fails it, before anything else happens.
  TempFile first("# robochart trace\ntock tock\ntock\n");
  TraceReader r;
  EXPECT_FALSE(r.open(first.path.string()));
  EXPECT_NE(r.error().find(":2:1: one event per line"), std::string::npos) << r.error();
  // Later: next() stops there, with the events before it handed out.
  TempFile later("tock\np::S::a.in.(0, 1)\n\tx\ty\n");
  TraceReader s;
  ASSERT_TRUE(s.open(later.path.string()));
  const auto events = allEvents(s);
  EXPECT_EQ(events.size(), 2u) << "a tuple's spaces are inside one event";
  EXPECT_NE(s.error().find(":3:2: one event per line"), std::string::npos) << s.error();
}

TEST(TraceFile, AFileWithoutLineBreaksIsRefusedAfterOneMebibyte) {
  TempFile f(std::string(3 << 20, 'x'));
  TraceReader r;
  EXPECT_FALSE(r.open(f.path.string()));
  EXPECT_NE(r.error().find(":1: the line is longer than 1 MiB"), std::string::npos) << r.error();
}

TEST(TraceFile, DevicesAndMissingFilesAreRefused) {
  TraceReader device;
  EXPECT_FALSE(device.open("/dev/zero"));
  EXPECT_NE(device.error().find("is not a regular file"), std::string::npos) << device.error();
  TraceReader missing;
  EXPECT_FALSE(missing.open("/no/such/trace"));
  EXPECT_NE(missing.error().find("cannot read the trace file"), std::string::npos) << missing.error();
}

TEST(TraceFile, ReadsAsAStream) {
  // 400,000 lines (2 MB): after the first event the reader has parsed one line and holds one
  // buffer; halfway through, it has parsed half the lines. A reader that loaded the file first
  // would have counted them all.
  std::string text;
  for (int i = 0; i < 400000; ++i) text += "tock\n";
  TempFile f(text);
  TraceReader r;
  ASSERT_TRUE(r.open(f.path.string()));
  TraceEvent e;
  ASSERT_TRUE(r.next(e));
  EXPECT_EQ(r.lines(), 1u);
  for (int i = 1; i < 200000; ++i) ASSERT_TRUE(r.next(e));
  EXPECT_EQ(r.lines(), 200000u);
  EXPECT_EQ(e.line, 200000u);
  std::size_t rest = 0;
  while (r.next(e)) ++rest;
  EXPECT_EQ(rest, 200000u);
}

}  // namespace
