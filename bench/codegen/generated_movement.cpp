// Movement as `robochart generate` writes it (the module VCModule, generated into the build
// folder by bench/CMakeLists.txt), driven through a counting RoboticPlatform.
#include <memory>

#include "module.h"
#include "movement_variants.h"
#include "platform_core.h"

namespace rc::bench {

// The counting platform behind the generated RoboticPlatform, in its own file as the other
// variants' is (movement_platform.h says why).
std::unique_ptr<RoboticPlatform> makeGeneratedCountingPlatform(PlatformCore& core);

namespace {

class CountingReporter final : public robochart::Reporter {
 public:
  explicit CountingReporter(PlatformCore& core) : core_(core) {}
  void report(const char*, const char*, const char*) override { core_.report(); }

 private:
  PlatformCore& core_;
};

// The generated Module under the names runMission expects; execute's step bound as in main.cpp.
class GeneratedMovement {
 public:
  GeneratedMovement(RoboticPlatform& platform, robochart::TraceRecorder& trace, robochart::Reporter& reporter)
      : module_(platform, trace, reporter) {}
  void start() { module_.start(); }
  void sense() { module_.sense(); }
  bool execute() { return module_.execute(100000); }
  void actuate() { module_.actuate(); }
  void tock() { module_.tock(); }
  bool terminated() const { return module_.terminated(); }

 private:
  Module module_;
};

}  // namespace

CallLog runGenerated(const std::vector<Mission>& missions) {
  CallLog log;
  PlatformCore core(log);
  const std::unique_ptr<RoboticPlatform> platform = makeGeneratedCountingPlatform(core);
  CountingReporter reporter(core);
  robochart::TraceRecorder trace;  // not opened: records nothing, as a deployed program without --trace
  for (const Mission& mission : missions) {
    GeneratedMovement machine(*platform, trace, reporter);
    runMission(machine, mission, core);
  }
  return log;
}

}  // namespace rc::bench
