// Instantiating and compiling one element into a RoboChartSystem, as verify, explore and
// animate all do: semantics::instantiate (decisions.md §4) then semantics::buildSystem.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "check/transition_system.h"
#include "sema/driver.h"
#include "semantics/instantiation.h"
#include "semantics/system.h"

namespace rc::verify {

struct BuildRequest {
  const ast::Decl* element = nullptr;
  bool timed = false;
  const ast::File* assertionsFile = nullptr;      // its csp blocks apply (level 3)
  const std::vector<ast::WithParam>* with = nullptr;  // level 4
  std::vector<std::pair<std::string, std::string>> sets;  // --set, level 5
  std::vector<std::string> roots;                  // folders searched for instantiations.csp
  const ast::Decl* observedClock = nullptr;
  // Finite for checking; Concrete (unbounded integers, doubles) for replaying recorded traces.
  semantics::DomainKind domain = semantics::DomainKind::Finite;
  bool visibleStates = false;  // VS_O__: `…::S::entered` events visible
  bool replay = false;         // SystemOptions::replay (conform)
  bool chaseLocalSteps = false;  // SystemOptions::chaseLocalSteps (verify, unless --no-reduction)
  bool cacheLocalMoves = true;   // SystemOptions::cacheLocalMoves (off with --no-move-cache)
};

struct BuiltSystem {
  std::unique_ptr<semantics::Instantiation> instantiation;  // outlives the system
  std::unique_ptr<semantics::RoboChartSystem> system;       // null when it could not be built
  std::string error;                                         // why (file:line:col: message)
  std::vector<std::string> warnings;                         // rendered, one line each
};

BuiltSystem buildElementSystem(const sema::Project& project, const BuildRequest& request);

// The instances of one built element that the threads of a check use (check::CheckOptions::
// threads). Neither a system nor an instantiation may be shared between threads, so each
// other thread gets the element built again from the same request, with its own
// instantiation: the same events and the same state bytes. Instances are built only when a
// search asks for them (a large one), and kept for the next search of the same element and for
// their value notes (appendOutOfBoundsNotes).
class ThreadedBuild {
 public:
  // `built` is the element built from `request`; the project must outlive this object.
  ThreadedBuild(const sema::Project& project, BuildRequest request, BuiltSystem& built);
  ~ThreadedBuild();

  // One instance as a check::TransitionSystem whose clone() takes (or builds) another.
  class View;
  // What the checks search: `built`'s system, cloneable.
  check::TransitionSystem& system();
  // Every instantiation that took part (`built`'s first), for their value notes.
  std::vector<const semantics::ValueDomain*> domains() const;
  // Has some instance met a runtime error (RoboChartSystem::runtimeError)?
  bool runtimeErrorMet() const;

 private:
  struct Pool;
  std::shared_ptr<Pool> pool_;
  std::unique_ptr<View> primary_;
};

// "file:line:col: message" (or just the message for a diagnostic without a place).
std::string diagnosticLine(const SourceManager& sources, const Diagnostic& d);

// The values that left their finite types during a check (semantics::OutOfBoundsNote), as
// warning lines ("warning: file:line:col: 3 * 3 = 9 is outside …"); empty when none did.
std::vector<std::string> outOfBoundsWarnings(const SourceManager& sources, const semantics::ValueDomain& domain);
// The RoboChart system a check::TransitionSystem is (itself, or the instance a
// ThreadedBuild::View searches), or null.
const semantics::RoboChartSystem* asRoboChartSystem(const check::TransitionSystem& system);

// The same for the instantiations of the threads of one element's checks (ThreadedBuild::
// domains): the notes one thread would have kept, in the order it would have met them.
std::vector<std::string> outOfBoundsWarnings(const SourceManager& sources,
                                             const std::vector<const semantics::ValueDomain*>& domains);
// The same for several built systems (and their threads' instances), each distinct line once,
// appended to `out`.
void collectOutOfBoundsWarnings(const SourceManager& sources, const std::vector<BuiltSystem>& built,
                                std::vector<std::string>& out,
                                const std::vector<std::unique_ptr<ThreadedBuild>>* threads = nullptr);
// `message` with the note a verdict carries for them appended ("warning: <first> (and N more)").
std::string withOutOfBoundsSummary(const std::string& message, const std::vector<std::string>& warnings);

}  // namespace rc::verify
