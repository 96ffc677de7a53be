#include "cli/verify_side_by_side.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "cli/verify_progress.h"

namespace rc::cli {

namespace {

// The progress line of several checks at once: one display, updated by whichever check
// reports last (a mutex keeps their calls apart).
class SharedProgress final : public verify::CheckProgress {
 public:
  explicit SharedProgress(verify::CheckProgress* inner) : inner_(inner) {}
  void begin(std::string what) override {
    std::lock_guard lock(mutex_);
    if (inner_) inner_->begin(std::move(what));
  }
  void update(const check::Statistics& stats) override {
    std::lock_guard lock(mutex_);
    if (inner_) inner_->update(stats);
  }
  void end() override {}  // the caller ends the display once every check is done

 private:
  std::mutex mutex_;
  verify::CheckProgress* inner_;
};

}  // namespace

std::vector<verify::AssertionResult> verifySideBySide(const sema::Project& project,
                                                      const std::vector<verify::AssertionEntry>& entries,
                                                      const verify::VerifySettings& settings, unsigned threads,
                                                      std::vector<std::string>& warnings) {
  std::vector<verify::AssertionResult> results(entries.size());
  std::vector<std::vector<std::string>> notes(entries.size());
  SharedProgress progress(settings.progress);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next.fetch_add(1); i < entries.size(); i = next.fetch_add(1)) {
      verify::VerifySettings mine = settings;
      mine.threads = 1;
      mine.progress = &progress;
      mine.warnings = &notes[i];
      results[i] = interrupted() ? verify::skippedAssertion(entries[i]) : verify::verifyAssertion(project, entries[i], mine);
    }
  };
  std::vector<std::thread> pool;
  const unsigned workers = std::min<std::size_t>(threads, entries.size());
  for (unsigned k = 1; k < workers; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& n : notes) warnings.insert(warnings.end(), n.begin(), n.end());
  return results;
}

}  // namespace rc::cli
