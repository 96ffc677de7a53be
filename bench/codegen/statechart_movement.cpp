// Movement with Boost.Statechart, written as that library is meant to be used: one class per
// state (Searching holds the others, its reaction to `cmd` applies to all of them), entry actions
// in constructors, guarded reactions that forward the event when their guard is false. The
// control cycle offers the machine, in turn, a completion event (transitions without trigger and
// timed guards), the pending input events and the during action; whatever it does not consume
// stays pending, as in the model's one-place buffers. That order gives every state the model's
// priorities (inner transitions in declaration order, then Searching's `cmd`, then during).
// GCC 12 misreads Boost.Statechart's intrusive reference counting as a use after free (the
// count is read before the delete it guards); the warning names Boost's header, not this code.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <boost/mpl/list.hpp>
#include <boost/statechart/custom_reaction.hpp>
#include <boost/statechart/event.hpp>
#include <boost/statechart/state.hpp>
#include <boost/statechart/state_machine.hpp>
#include <boost/statechart/transition.hpp>

#include "movement_platform.h"
#include "movement_variants.h"

namespace rc::bench {
// A named namespace, not an anonymous one: Boost.Statechart's transition<> needs its event types
// to have linkage (clang refuses otherwise).
namespace statechart {

namespace sc = boost::statechart;
namespace mpl = boost::mpl;
using K = MovementConstants;

struct EvCompletion : sc::event<EvCompletion> {};
struct EvDuring : sc::event<EvDuring> {};
struct EvFound : sc::event<EvFound> {};
struct EvCmd : sc::event<EvCmd> {};
struct EvObstacle : sc::event<EvObstacle> {
  explicit EvObstacle(Loc s) : side(s) {}
  Loc side;
};
struct EvTurn : sc::event<EvTurn> {
  explicit EvTurn(double a) : angle(a) {}
  double angle;
};

struct Searching;
struct Exploring;
struct Avoiding;
struct ExploringAgain;
struct AvoidingAgain;
struct GettingOut;
struct MovingTowardsGoal;
struct Found;
struct Finish;

struct MovementChart : sc::state_machine<MovementChart, Searching> {
  MovementChart(MovementPlatform& platform, PlatformCore& core) : p(platform), core(core) {}

  // Offers one event; true when some state reacted to it.
  bool offer(const sc::event_base& event) {
    consumed_ = true;
    process_event(event);
    return consumed_;
  }
  // Boost.Statechart calls this when no state reacts.
  void unconsumed_event(const sc::event_base&) { consumed_ = false; }
  // For a reaction that declines without forwarding (an entry still waiting for its reading).
  sc::result decline(sc::result r) {
    consumed_ = false;
    return r;
  }

  // `odometer ? d <{ 0 }`: an entry takes the reading waiting in the buffer, else a fresh one, and
  // blocks the machine until it has one.
  void startReading(double* into) {
    readingInto = into;
    awaitingOdometer = true;
    deadlineReported = false;
    readOdometer();
  }
  bool readOdometer() {
    double distance;
    if (!odometer.full && p.poll_odometer(distance)) odometer.put(distance);
    if (!odometer.take(*readingInto)) return false;
    awaitingOdometer = false;
    return true;
  }

  MovementPlatform& p;
  PlatformCore& core;
  double angle = 0.0, d0 = 0.0, d1 = 0.0;
  Loc l = Loc::left;
  std::uint64_t t1 = 0, t2 = 0;
  bool duringPending = false;
  bool awaitingOdometer = false, deadlineReported = false;
  double* readingInto = nullptr;
  Pending<double> odometer;  // filled by Sense, like the other inputs
  bool finished = false;

 private:
  bool consumed_ = true;
};

struct Searching : sc::state<Searching, MovementChart, Exploring> {
  using reactions = sc::transition<EvCmd, Finish>;
  explicit Searching(my_context ctx) : my_base(ctx) { outermost_context().l = Loc::no; }
};

struct Exploring : sc::state<Exploring, Searching> {
  using reactions = mpl::list<sc::custom_reaction<EvObstacle>, sc::custom_reaction<EvTurn>>;
  explicit Exploring(my_context ctx) : my_base(ctx) { outermost_context().p.MoveForward(); }
  sc::result react(const EvObstacle& e) {
    outermost_context().l = e.side;
    outermost_context().t1 = 0;
    return transit<Avoiding>();
  }
  sc::result react(const EvTurn& e) {
    if (outermost_context().t2 < K::batteryLife) return forward_event();
    outermost_context().angle = e.angle;
    return transit<MovingTowardsGoal>();
  }
};

struct Avoiding : sc::state<Avoiding, Searching> {
  using reactions = mpl::list<sc::custom_reaction<EvCompletion>, sc::custom_reaction<EvDuring>>;
  explicit Avoiding(my_context ctx) : my_base(ctx) {
    MovementChart& m = outermost_context();
    m.duringPending = true;
    m.startReading(&m.d0);
  }
  sc::result react(const EvCompletion&) {
    MovementChart& m = outermost_context();
    if (m.awaitingOdometer) return m.readOdometer() ? discard_event() : m.decline(discard_event());
    if (m.t1 < K::turningPeriod) return forward_event();
    m.l = Loc::no;
    return transit<ExploringAgain>();
  }
  sc::result react(const EvDuring&) {  // during ChangeDirection(l), once
    MovementChart& m = outermost_context();
    if (!m.duringPending) return forward_event();
    m.duringPending = false;
    if (m.l == Loc::right) m.p.TurnLeft();
    else m.p.TurnRight();
    return discard_event();
  }
};

struct ExploringAgain : sc::state<ExploringAgain, Searching> {
  using reactions = sc::custom_reaction<EvObstacle>;
  explicit ExploringAgain(my_context ctx) : my_base(ctx) { outermost_context().p.MoveForward(); }
  sc::result react(const EvObstacle& e) {
    outermost_context().l = e.side;
    return transit<AvoidingAgain>();
  }
};

struct AvoidingAgain : sc::state<AvoidingAgain, Searching> {
  using reactions = sc::custom_reaction<EvCompletion>;
  explicit AvoidingAgain(my_context ctx) : my_base(ctx) {
    MovementChart& m = outermost_context();
    m.startReading(&m.d1);
  }
  sc::result react(const EvCompletion&) {
    MovementChart& m = outermost_context();
    if (m.awaitingOdometer) return m.readOdometer() ? discard_event() : m.decline(discard_event());
    if (m.d1 - m.d0 > K::stuckDist) {
      m.t1 = 0;
      return transit<Avoiding>();
    }
    if (m.d1 - m.d0 <= K::stuckDist) {
      m.t1 = 0;
      return transit<GettingOut>();
    }
    return forward_event();
  }
};

struct GettingOut : sc::state<GettingOut, Searching> {
  using reactions = sc::custom_reaction<EvCompletion>;
  explicit GettingOut(my_context ctx) : my_base(ctx) { outermost_context().p.Reverse(); }
  sc::result react(const EvCompletion&) {
    MovementChart& m = outermost_context();
    if (m.t1 < K::outPeriod) return forward_event();
    m.l = Loc::no;
    return transit<Exploring>();
  }
};

struct MovingTowardsGoal : sc::state<MovingTowardsGoal, Searching> {
  using reactions = mpl::list<sc::transition<EvFound, Found>, sc::custom_reaction<EvObstacle>>;
  explicit MovingTowardsGoal(my_context ctx) : my_base(ctx) {
    outermost_context().p.MoveTowards(outermost_context().angle);
  }
  sc::result react(const EvObstacle& e) {
    outermost_context().l = e.side;
    outermost_context().t1 = 0;
    return transit<Avoiding>();
  }
};

struct Found : sc::state<Found, Searching> {
  explicit Found(my_context ctx) : my_base(ctx) {
    outermost_context().p.emit_flash();
    outermost_context().p.Stop();
  }
};

struct Finish : sc::state<Finish, MovementChart> {
  using reactions = sc::custom_reaction<EvCompletion>;
  explicit Finish(my_context ctx) : my_base(ctx) { outermost_context().p.Stop(); }
  sc::result react(const EvCompletion&) {  // t2 to the final state
    outermost_context().finished = true;
    return terminate();
  }
};

// The control cycle around the chart, with the platform's events held until consumed.
class StatechartMovement {
 public:
  StatechartMovement(MovementPlatform& platform, PlatformCore& core) : chart_(platform, core) {}

  void start() { initiated_ = false; }

  void sense() {
    MovementPlatform& p = chart_.p;
    p.Sense();
    if (p.poll_cmd()) cmd_ = true;
    if (p.poll_found()) found_ = true;
    Loc side;
    if (p.poll_obstacle(side)) obstacle_.put(side);
    double distance;
    if (p.poll_odometer(distance)) chart_.odometer.put(distance);
    double angle;
    if (p.poll_turn(angle)) turn_.put(angle);
  }

  bool execute() {
    for (int n = 0; n < 100000; ++n)
      if (!step()) return true;
    return false;
  }

  void actuate() { chart_.p.Actuate(); }

  void tock() {
    if (chart_.awaitingOdometer && !chart_.deadlineReported) {
      chart_.core.report();
      chart_.deadlineReported = true;
    }
    if (chart_.t1 < K::clockCap) ++chart_.t1;
    if (chart_.t2 < K::clockCap) ++chart_.t2;
  }

  bool terminated() const { return chart_.finished; }

 private:
  bool step() {
    if (!initiated_) {  // the initial transition t0 is the first move of the first cycle
      initiated_ = true;
      chart_.t2 = 0;  // its action
      chart_.initiate();
      return true;
    }
    if (chart_.terminated()) return false;
    if (chart_.offer(EvCompletion{})) return true;
    if (chart_.awaitingOdometer) return false;
    if (found_ && chart_.offer(EvFound{})) {
      found_ = false;
      return true;
    }
    if (obstacle_.full && chart_.offer(EvObstacle{obstacle_.value})) {
      obstacle_.full = false;
      return true;
    }
    if (turn_.full && chart_.offer(EvTurn{turn_.value})) {
      turn_.full = false;
      return true;
    }
    if (cmd_ && chart_.offer(EvCmd{})) {
      cmd_ = false;
      return true;
    }
    return chart_.offer(EvDuring{});
  }

  MovementChart chart_;
  bool initiated_ = false;
  bool cmd_ = false, found_ = false;
  Pending<Loc> obstacle_;
  Pending<double> turn_;
};

}  // namespace statechart

CallLog runStatechart(const std::vector<Mission>& missions) {
  CallLog log;
  PlatformCore core(log);
  const std::unique_ptr<MovementPlatform> platform = makeCountingPlatform(core);
  for (const Mission& mission : missions) {
    statechart::StatechartMovement machine(*platform, core);
    runMission(machine, mission, core);
  }
  return log;
}

}  // namespace rc::bench
