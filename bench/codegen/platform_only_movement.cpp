// The platform's share of a control cycle, measured alone: a "machine" that does nothing but what
// every variant's loop does to the platform in each cycle (Sense, one poll of each of the five
// input events, Actuate; through the same virtual interface and counting platform as the
// hand-written variant) and never terminates. Its nanoseconds per cycle are a floor no variant can
// go under; subtracted from each variant's, they leave the machine's own cost
// (scripts/bench-codegen.sh prints both ratios).
#include "movement_platform.h"
#include "movement_variants.h"

namespace rc::bench {
namespace {

class PlatformOnly {
 public:
  explicit PlatformOnly(MovementPlatform& platform) : p_(platform) {}
  void start() {}
  void sense() {
    p_.Sense();
    Loc side;
    double value;
    seen_ += p_.poll_cmd() + p_.poll_found() + p_.poll_obstacle(side) + p_.poll_odometer(value) + p_.poll_turn(value);
  }
  bool execute() { return true; }
  void actuate() { p_.Actuate(); }
  void tock() {}
  bool terminated() const { return false; }
  unsigned seen() const { return seen_; }

 private:
  MovementPlatform& p_;
  unsigned seen_ = 0;
};

}  // namespace

CallLog runPlatform(const std::vector<Mission>& missions) {
  CallLog log;
  PlatformCore core(log);
  const std::unique_ptr<MovementPlatform> platform = makeCountingPlatform(core);
  unsigned seen = 0;
  for (const Mission& mission : missions) {
    PlatformOnly machine(*platform);
    runMission(machine, mission, core);
    seen += machine.seen();
  }
  log.mix(seen);
  return log;
}

}  // namespace rc::bench
