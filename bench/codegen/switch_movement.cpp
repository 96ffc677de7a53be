// Movement written by hand as an enum and a switch, the way one would without a generator: the
// same states, transitions (in the same priority: inner state first, then Searching's `cmd`),
// guards, clocks and deadline as the model, and the same platform calls.
#include "movement_platform.h"
#include "movement_variants.h"

namespace rc::bench {
namespace {

using K = MovementConstants;

class SwitchMovement {
 public:
  explicit SwitchMovement(MovementPlatform& platform, PlatformCore& core) : p_(platform), core_(core) {}

  void start() { state_ = State::Initial; }

  void sense() {
    p_.Sense();
    if (p_.poll_cmd()) cmd_ = true;
    if (p_.poll_found()) found_ = true;
    Loc side;
    if (p_.poll_obstacle(side)) obstacle_.put(side);
    double distance;
    if (p_.poll_odometer(distance)) odometer_.put(distance);
    double angle;
    if (p_.poll_turn(angle)) turn_.put(angle);
  }

  bool execute() {
    for (int n = 0; n < kMaxSteps; ++n)
      if (!step()) return true;
    return false;  // a livelock
  }

  void actuate() { p_.Actuate(); }

  void tock() {
    // `odometer ? d <{ 0 }`: a reading not taken in the cycle the state was entered is late.
    if (awaitingOdometer_ && !deadlineReported_) {
      core_.report();
      deadlineReported_ = true;
    }
    if (t1_ < K::clockCap) ++t1_;
    if (t2_ < K::clockCap) ++t2_;
  }

  bool terminated() const { return state_ == State::Done; }

 private:
  static constexpr int kMaxSteps = 100000;
  enum class State : std::uint8_t {
    Initial, Exploring, Avoiding, ExploringAgain, AvoidingAgain, GettingOut, MovingTowardsGoal, Found, Finish, Done
  };

  // One move; false when nothing can happen without new input or time passing.
  bool step() {
    if (awaitingOdometer_) return readOdometer();
    switch (state_) {
      case State::Initial:
        t2_ = 0;
        l_ = Loc::no;  // Searching's entry
        enter(State::Exploring);
        return true;
      case State::Exploring:
        if (obstacle_.take(l_)) {
          t1_ = 0;
          enter(State::Avoiding);
          return true;
        }
        if (t2_ >= K::batteryLife && turn_.take(angle_)) {
          enter(State::MovingTowardsGoal);
          return true;
        }
        break;
      case State::Avoiding:
        if (t1_ >= K::turningPeriod) {
          l_ = Loc::no;
          enter(State::ExploringAgain);
          return true;
        }
        if (takeCmd()) return true;
        if (duringPending_) {  // during ChangeDirection(l), once; `cmd` above interrupts it
          duringPending_ = false;
          if (l_ == Loc::right) p_.TurnLeft();
          else p_.TurnRight();
          return true;
        }
        return false;
      case State::ExploringAgain:
        if (obstacle_.take(l_)) {
          enter(State::AvoidingAgain);
          return true;
        }
        break;
      case State::AvoidingAgain:
        if (d1_ - d0_ > K::stuckDist) {
          t1_ = 0;
          enter(State::Avoiding);
          return true;
        }
        if (d1_ - d0_ <= K::stuckDist) {
          t1_ = 0;
          enter(State::GettingOut);
          return true;
        }
        break;
      case State::GettingOut:
        if (t1_ >= K::outPeriod) {
          l_ = Loc::no;
          enter(State::Exploring);
          return true;
        }
        break;
      case State::MovingTowardsGoal:
        if (found_) {
          found_ = false;
          enter(State::Found);
          return true;
        }
        if (obstacle_.take(l_)) {
          t1_ = 0;
          enter(State::Avoiding);
          return true;
        }
        break;
      case State::Found:
        break;
      case State::Finish:
        state_ = State::Done;  // t2 to the final state: the machine terminates
        return true;
      case State::Done:
        return false;
    }
    return takeCmd();
  }

  // Searching's transition t1, the last choice of every substate.
  bool takeCmd() {
    if (!cmd_) return false;
    cmd_ = false;
    duringPending_ = false;
    enter(State::Finish);
    return true;
  }

  // Entry actions.
  void enter(State s) {
    state_ = s;
    switch (s) {
      case State::Exploring:
      case State::ExploringAgain:
        p_.MoveForward();
        break;
      case State::Avoiding:
        duringPending_ = true;
        startReading(&d0_);
        break;
      case State::AvoidingAgain:
        startReading(&d1_);
        break;
      case State::GettingOut:
        p_.Reverse();
        break;
      case State::MovingTowardsGoal:
        p_.MoveTowards(angle_);
        break;
      case State::Found:
        p_.emit_flash();
        p_.Stop();
        break;
      case State::Finish:
        p_.Stop();
        break;
      default:
        break;
    }
  }

  // The entry `odometer ? d <{ 0 }`: nothing else happens in the state until a reading is taken
  // (the one waiting in the buffer, else a fresh one).
  void startReading(double* into) {
    readingInto_ = into;
    awaitingOdometer_ = true;
    deadlineReported_ = false;
    readOdometer();
  }
  bool readOdometer() {
    double distance;
    if (!odometer_.full && p_.poll_odometer(distance)) odometer_.put(distance);
    if (!odometer_.take(*readingInto_)) return false;
    awaitingOdometer_ = false;
    return true;
  }

  MovementPlatform& p_;
  PlatformCore& core_;
  State state_ = State::Initial;
  double angle_ = 0.0, d0_ = 0.0, d1_ = 0.0;
  Loc l_ = Loc::left;
  std::uint64_t t1_ = 0, t2_ = 0;
  bool cmd_ = false, found_ = false;
  Pending<Loc> obstacle_;
  Pending<double> turn_;
  Pending<double> odometer_;
  bool duringPending_ = false;
  bool awaitingOdometer_ = false, deadlineReported_ = false;
  double* readingInto_ = nullptr;
};

}  // namespace

CallLog runSwitch(const std::vector<Mission>& missions) {
  CallLog log;
  PlatformCore core(log);
  const std::unique_ptr<MovementPlatform> platform = makeCountingPlatform(core);
  for (const Mission& mission : missions) {
    SwitchMovement machine(*platform, core);
    runMission(machine, mission, core);
  }
  return log;
}

}  // namespace rc::bench
