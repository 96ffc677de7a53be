// What a long check tells its front end while it runs: the pipeline announces each semantics it
// starts, forwards the checker's statistics and says when it is done; the command line draws a
// progress line (cli/verify_progress.h), other front ends may show nothing or a bar.
#pragma once

#include <string>

#include "check/check_result.h"

namespace rc::verify {

class CheckProgress {
 public:
  virtual ~CheckProgress() = default;
  // What is being checked, e.g. "A1 (timed)".
  virtual void begin(std::string what) = 0;
  // The callback for CheckOptions::progress.
  virtual void update(const check::Statistics& stats) = 0;
  virtual void end() = 0;
};

}  // namespace rc::verify
