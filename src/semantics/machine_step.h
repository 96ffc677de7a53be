// The step rules of one machine instance (semantics.md §4–§6): which moves its frame stack can
// make on its own (internal steps, offers of its events, calls of undefined operations,
// `terminate`), whether it lets time pass, and what a `tock` does to it. Composition with
// other instances, hiding and maximal progress are the system's job (system.cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check/transition_system.h"
#include "semantics/evaluate.h"
#include "semantics/frame.h"
#include "semantics/machine_def.h"
#include "semantics/system.h"

namespace rc::semantics {

enum class MoveKind : std::uint8_t { Tau, Event, Call, Terminate };

struct LocalMove {
  MoveKind kind = MoveKind::Tau;
  int def = 0;        // the def whose event / call this is (an operation frame's own def)
  int index = kNone;  // Event: MachineEvent index in `def`; Call: CallEvent index in `def`
  bool out = false;   // Event direction
  Value value;        // Event: the value (Unit when untyped); Call: a Tuple of the arguments
};

struct StepperSetup {
  const std::vector<std::unique_ptr<MachineDef>>* defs = nullptr;
  const Instantiation* instantiation = nullptr;
  bool timed = false;
  // Shared variables of the system: VarDecl → slot in Config::shared.
  std::map<const ast::Decl*, int> sharedSlots;
  const ast::Decl* observedClock = nullptr;
};

class MachineStepper {
 public:
  explicit MachineStepper(StepperSetup setup);

  // A fresh frame stack for a machine (or operation with argument values), settled.
  // `caller`: for an operation, the during thread (depth) of the frame below that called it,
  // or -1 when its main thread did.
  void start(Config& c, int instance, int def, std::vector<Value> params, int caller = -1);

  using Sink = std::function<void(const LocalMove&, Config& next)>;
  // Every move of instance `instance` in `c`; `next` is `c` with the move applied (settled).
  void moves(const Config& c, int instance, const Sink& sink);

  // Applies the `next` half of an Event/Call move chosen by the system after it has been
  // offered (moves() already did it; this exists for documentation symmetry).

  // Can the instance let one time unit pass? (Maximal progress over τ is the system's rule.)
  bool canTock(const Config& c, int instance);
  // Advances clocks, waits and deadlines by one time unit, then settles.
  void tock(Config& c, int instance);

  // Is `node` of the instance's bottom frame entered? (For `is reachable`.)
  bool isEntered(const Config& c, int instance, const ast::Decl* node) const;

  const std::optional<std::string>& error() const { return error_; }

  // Describes the frames of an instance for counter-examples.
  void describe(const Config& c, int instance, std::vector<MachineConfiguration>& out,
                const std::string& name) const;

 private:
  class Env;
  friend class Env;
  const MachineDef& defOf(const Frame& f) const { return *(*setup_.defs)[f.def]; }
  Frame& top(Config& c, int instance) { return c.instances[instance].back(); }

  bool settle(Config& c, int instance);
  void blockEnd(Config& c, int instance);
  void becomeStable(Frame& f);
  void enterTarget(Config& c, int instance, int transition);
  void fire(Config& c, int instance, int transition);
  bool enabled(Config& c, int instance, const Frame& f, int transition);
  void offerTransition(const Config& c, int instance, int transition, const Sink& sink);
  void duringMoves(const Config& c, int instance, int depth, const Sink& sink);
  void mainMoves(const Config& c, int instance, const Sink& sink);
  bool normalizeDuring(Config& c, int instance, int depth);
  bool execSilent(Config& c, int instance, Thread& thread, const Instr& in);
  bool assign(Config& c, int instance, const ast::LValue& lhs, const Value& v);
  bool assignName(Config& c, int instance, const ast::QualifiedName& name, const Value& v);
  bool eval(Config& c, int instance, const ast::Expr& e, Value& out, EvalStatus* status = nullptr);
  std::vector<int> pathOf(const Frame& f) const;  // leaf first
  void fail(const std::string& message, SourceRange range);
  const std::vector<Value>* carrierOf(const sema::Type* t, SourceRange where);

  StepperSetup setup_;
  ExpressionEvaluator evaluator_;
  std::optional<std::string> error_;
  bool readBeforeReset_ = false;  // set by the environment during one evaluation
};

}  // namespace rc::semantics
