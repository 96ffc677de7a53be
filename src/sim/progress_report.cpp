#include "sim/progress_report.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace rc::sim {

namespace {
constexpr std::chrono::milliseconds kDefaultInterval{100};  // ten updates a second at most
}  // namespace

ProgressReport::ProgressReport(int fd, std::chrono::milliseconds interval)
    : fd_(fd), interval_(interval), next_(std::chrono::steady_clock::now() + interval) {}

ProgressReport ProgressReport::fromEnvironment() {
  const char* text = std::getenv("ROBOCHART_PROGRESS_FD");
  if (!text || !*text) return {};
  char* end = nullptr;
  const long fd = std::strtol(text, &end, 10);
  if (*end != '\0' || fd < 0 || fd > 1 << 20) return {};
  return ProgressReport(static_cast<int>(fd), kDefaultInterval);
}

void ProgressReport::cycleDone(int done, int total) {
  if (!fd_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  next_ = now + interval_;
  char line[48];
  const int length = std::snprintf(line, sizeof line, "%d/%d\n", done, total);
  if (length <= 0) return;
  // A reader that went away (or a descriptor that was never open) ends the reporting; the run
  // itself goes on. Lines are shorter than PIPE_BUF, so each write is atomic.
  ssize_t written;
  do written = ::write(*fd_, line, static_cast<std::size_t>(length));
  while (written < 0 && errno == EINTR);
  if (written < 0) fd_.reset();
}

}  // namespace rc::sim
