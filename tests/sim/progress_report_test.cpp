// The progress lines a Simulation sends to `robochart simulate`'s bar over a pipe.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "sim/progress_report.h"

namespace rc::sim {
namespace {

// Everything written to the pipe so far (non-blocking read).
std::string drain(int fd) {
  std::string text;
  char buffer[256];
  for (ssize_t got; (got = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(got));
  return text;
}

class ProgressPipe : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(::pipe(ends_), 0);
    ::fcntl(ends_[0], F_SETFL, O_NONBLOCK);
  }
  void TearDown() override {
    ::close(ends_[0]);
    ::close(ends_[1]);
  }
  int ends_[2] = {-1, -1};
};

TEST_F(ProgressPipe, WritesCycleOverTotalLines) {
  ProgressReport report(ends_[1], std::chrono::milliseconds(0));
  report.cycleDone(1, 600);
  report.cycleDone(2, 600);
  EXPECT_EQ(drain(ends_[0]), "1/600\n2/600\n");
}

TEST_F(ProgressPipe, AtMostOneLinePerInterval) {
  ProgressReport report(ends_[1], std::chrono::hours(1));
  for (int cycle = 1; cycle <= 1000; ++cycle) report.cycleDone(cycle, 1000);
  EXPECT_EQ(drain(ends_[0]), "");  // the first line would come an hour after the start
}

TEST_F(ProgressPipe, FromTheEnvironmentTenLinesASecondAtMost) {
  ::setenv("ROBOCHART_PROGRESS_FD", std::to_string(ends_[1]).c_str(), 1);
  ProgressReport named = ProgressReport::fromEnvironment();
  ::setenv("ROBOCHART_PROGRESS_FD", "3x", 1);  // not a descriptor: no reporting
  ProgressReport garbled = ProgressReport::fromEnvironment();
  ::unsetenv("ROBOCHART_PROGRESS_FD");
  ProgressReport unset = ProgressReport::fromEnvironment();
  named.cycleDone(1, 10);  // too early: 100 ms have not passed
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  named.cycleDone(2, 10);
  named.cycleDone(3, 10);  // too soon after the last line
  garbled.cycleDone(2, 10);
  unset.cycleDone(2, 10);
  EXPECT_EQ(drain(ends_[0]), "2/10\n");
}

}  // namespace
}  // namespace rc::sim
