// The RoboChart semantics as a TransitionSystem (semantics.md §2–§9): a state machine, an
// operation definition, a controller or a module of a checked Model, untimed or timed
// (tock-CSP with maximal progress), explored on the fly over compact byte-string states.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "check/transition_system.h"
#include "sema/model.h"
#include "semantics/instantiation.h"
#include "syntax/diagnostics.h"

namespace rc::semantics {

struct SystemOptions {
  bool timed = false;
  // Track `clock C is initialised` for this clock (decisions.md §5): the system then records,
  // per state, whether C has been reset and whether since(C) was read before any reset.
  const ast::Decl* observedClock = nullptr;
  // RoboTool's visible-states variant (`VS_O__`): entering a state of a machine is a visible
  // event `pkg::Stm::S::entered` (nested states `…::S::T::entered`), once the state's entry
  // action and its inner initial state's are done (semantics.md §4.2), innermost first.
  bool visibleStates = false;
  // For replaying traces (`robochart conform`), not for checking: inputs are offered once and
  // completed with the value a peer, a buffer or the replayed event gives (each value of the
  // type only where the model or its environment chooses one), and a channel whose carrier is
  // too large to enumerate gets event ids as its events occur. The traces are the same; the
  // τ-closures are smaller, and models with huge types can be replayed.
  bool replay = false;
  // Chase local internal steps (decisions.md, docs/checker.md "Reductions"): a machine instance
  // that reads and writes no shared state and whose only move is an internal step takes it at
  // once, inside the step that led there, so the intermediate configuration is never a state.
  // The step is independent of every other instance and cannot be disabled, so traces,
  // failures, divergences, deadlocks and timelocks are those of the full system; what is lost
  // are the intermediate states themselves (`is reachable` and `clock … is initialised` build
  // their systems without it, and so do explore, animate and conform, which show states).
  bool chaseLocalSteps = false;
  // Memoise each machine instance's moves by its own configuration (semantics/local_moves.h)
  // where they depend on nothing else: the same transitions, computed once per configuration
  // of an instance instead of once per state. Off only to compare (`--no-move-cache`).
  bool cacheLocalMoves = true;
};

// The configuration of one machine (or operation frame) in a state, for counter-examples,
// `explore` and `animate`.
struct MachineConfiguration {
  std::string name;                         // `pkg::Ctrl::stm` (instance path)
  std::vector<std::string> activeStates;    // outermost first: `s0`, `s0::s1`
  std::string activity;                     // "idle", "entry of s1", "exit of s0", "action of t2", "terminated", …
  std::vector<std::pair<std::string, std::string>> variables;  // name, value (source spelling)
  std::vector<std::pair<std::string, std::string>> clocks;     // name, value
};

class RoboChartSystem : public check::TransitionSystem {
 public:
  // Machines in a fixed order, then buffers (as "buffer NAME" with one variable).
  virtual std::vector<MachineConfiguration> configuration(std::string_view state) const = 0;

  // Is the state (a StateDecl / FinalDecl of some machine of this system) entered in `state`?
  // "S is reachable in M" holds iff some reachable state satisfies this.
  virtual bool isEntered(std::string_view state, const ast::Decl* node) const = 0;
  // The instances (splitState's parts) whose machine has the node: the only ones isEntered
  // reads (for persistentObserved).
  virtual std::vector<std::uint32_t> instancesWith(const ast::Decl* node) const = 0;

  // With SystemOptions::observedClock: has the clock been reset on the way to `state`, and has
  // since(C) been evaluated before any reset?
  virtual bool clockResetSeen(std::string_view state) const = 0;
  virtual bool clockReadBeforeReset(std::string_view state) const = 0;

  // The first evaluation error met while generating successors (an unsupported construct, a
  // value the domain cannot hold): a check that met one must report `error`, not a verdict.
  virtual const std::optional<std::string>& runtimeError() const = 0;
  // Forgets that error, for a replay that drops the branch where it was met and goes on with the
  // others (replay.cpp); a search never calls it.
  virtual void clearRuntimeError() {}

  // Replay in the concrete domain (`robochart conform`): inputs of types without an
  // enumerable carrier (real, int, nat) cannot all be offered, so until the next call the
  // successors include such a visible input only with the value that `event` (a full event
  // name, e.g. `pkg::Stm::odometer.in.0.37`) spells. An empty name offers none of them;
  // internal inputs (from buffers and synchronising outputs) are always followed.
  virtual void setReplayEvent(std::string_view event) = 0;
  // A recorded event in the spelling the model gives it: a number of a one-value channel written
  // another way (`e.in.35.0`, `e.in.1e308`) as the semantics prints it (`e.in.35`,
  // `e.in.1e+308`). Any other text is returned as it is.
  virtual std::string canonicalEvent(std::string_view event) const { return std::string(event); }

  // The names of the visible channels (`pkg::Mod::obstacle`, `tock`), events of dynamic
  // channels included, for messages about a name that is none of them.
  virtual std::vector<std::string> channelNames() const = 0;

  // The visible inputs (`pkg::Mod::odometer.in`) that successors since the last call did not
  // include because no replayed event gave their value (concrete domain); then forgets them.
  virtual std::vector<std::string> takeSkippedInputs() = 0;

  // Are successors assembled from memoised moves (SystemOptions::cacheLocalMoves)? False when
  // the system does not qualify, or a state showed it does not (the interpreter then does all).
  virtual bool cachesLocalMoves() const { return false; }

  // The element this system is the semantics of, and its RoboTool name (`pkg::Stm`).
  virtual const ast::Decl& element() const = 0;
  virtual const std::string& elementName() const = 0;
};

// Builds the semantics of `element`: a StateMachineDecl, OperationDecl, ControllerDecl,
// ModuleDecl, or a ReferenceDecl naming one (e.g. `C1::st`). Null with a diagnostic when the
// element cannot be compiled (not a behavioural element, a construct outside the supported
// language, a carrier too large to enumerate); the message says what and where.
std::unique_ptr<RoboChartSystem> buildSystem(const sema::Model& model, const ast::Decl& element,
                                             const Instantiation& instantiation,
                                             const SystemOptions& options,
                                             DiagnosticEngine& diags);

}  // namespace rc::semantics
