// --max-memory bounds the whole process (CheckOptions::maxMemoryBytes), not only the visited set:
// a system that keeps a kilobyte per expanded state (as a csp process caches its terms) is
// stopped with the limit's error while the process is still near the limit, long before its
// visited set alone would reach it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "check/checks.h"
#include "check/explicit_lts.h"

namespace rc::check {
namespace {

std::size_t residentNow() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (!file) return 0;
  unsigned long size = 0, resident = 0;
  const int read = std::fscanf(file, "%lu %lu", &size, &resident);
  std::fclose(file);
  return read == 2 ? resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) : 0;
}

// An endless chain 0 -> 1 -> 2 -> ... that keeps 1 KiB (touched) per expanded state.
class HungryChain final : public TransitionSystem {
 public:
  std::size_t eventCount() const override { return 1; }
  std::string_view eventName(EventId) const override { return "step"; }
  std::optional<EventId> tockEvent() const override { return std::nullopt; }
  std::size_t stateWidth() const override { return 4; }
  void initialState(std::string& out) override { out = ExplicitLts::encode(0); }
  void forEachSuccessor(std::string_view state, SuccessorCallback callback) override {
    kept_.push_back(std::vector<char>(1024, 'x'));
    callback(0, ExplicitLts::encode(ExplicitLts::decode(state) + 1));
  }

 private:
  std::vector<std::vector<char>> kept_;
};

TEST(MemoryLimit, BoundsTheWholeProcessNotOnlyTheVisitedSet) {
  const std::size_t before = residentNow();
  if (before == 0) GTEST_SKIP() << "/proc/self/statm is not readable here";
  HungryChain chain;
  CheckOptions options;
  options.maxMemoryBytes = before + (std::size_t{64} << 20);
  const CheckResult result = checkDeadlockFree(chain, options, Model::Failures);
  ASSERT_EQ(result.verdict, Verdict::Error);
  EXPECT_NE(result.message.find("memory limit"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("--max-memory"), std::string::npos) << result.message;
  // Stopped near the limit (states are read every 1024 states: at most 1 MiB late here) ...
  EXPECT_LT(residentNow(), options.maxMemoryBytes + (std::size_t{16} << 20));
  // ... with most of the memory outside the visited set (about 1 KiB per state against its
  // 16 B or so): the visited set alone would have let it run to tens of millions of states.
  EXPECT_GT(result.stats.states, 20000u);
  EXPECT_LT(result.stats.states, 100000u);
  EXPECT_LT(result.stats.memoryBytes, std::size_t{8} << 20);
}

}  // namespace
}  // namespace rc::check
