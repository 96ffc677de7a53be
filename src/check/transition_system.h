// The narrow waist of the checker (architecture.md): every algorithm in check/ is written once
// against `TransitionSystem`, and everything that can be checked (RoboChart semantics, CSP
// processes, contexts built around them, products) implements it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace rc::check {

// A visible event is a number in [0, eventCount()). Labels are events plus two special values.
using EventId = std::uint32_t;
using Label = std::uint32_t;
inline constexpr Label kTau = 0xFFFFFFFFu;   // internal step τ
inline constexpr Label kTick = 0xFFFFFFFEu;  // successful termination ✓
inline constexpr Label kFirstSpecialLabel = kTick;

constexpr bool isVisible(Label label) { return label < kFirstSpecialLabel; }

// A non-owning reference to a callable, so that successor enumeration costs one indirect call
// per transition and never allocates (std::function may). The callable must outlive the call.
template <class Signature>
class FunctionRef;

template <class Result, class... Args>
class FunctionRef<Result(Args...)> {
 public:
  template <class Callable,
            class = std::enable_if_t<!std::is_same_v<std::decay_t<Callable>, FunctionRef>>>
  FunctionRef(Callable&& callable)  // NOLINT: implicit on purpose, like std::function
      : object_(const_cast<void*>(static_cast<const void*>(&callable))),
        call_([](void* object, Args... args) -> Result {
          return (*static_cast<std::remove_reference_t<Callable>*>(object))(
              std::forward<Args>(args)...);
        }) {}

  Result operator()(Args... args) const { return call_(object_, std::forward<Args>(args)...); }

 private:
  void* object_;
  Result (*call_)(void*, Args...);
};

// Receives one transition: its label and the target state. The view is valid only during the
// call; whoever keeps the state copies it.
using SuccessorCallback = FunctionRef<void(Label, std::string_view)>;

// A labelled transition system explored on the fly.
//
// States are byte strings the system defines. They must be canonical (two byte strings are the
// same state iff they are equal), and should be short and, where possible, of one fixed width
// (`stateWidth()`), which lets the state store drop per-state offsets. The visited set belongs
// to the algorithm, never to the system.
//
// `forEachSuccessor` is not const: a system may keep scratch buffers so that it allocates
// nothing per transition in steady state. One instance serves one thread.
class TransitionSystem {
 public:
  virtual ~TransitionSystem() = default;

  // The visible alphabet: ids 0..eventCount()-1 with printable names (RoboTool's spelling for
  // RoboChart systems, e.g. `test1::S::a.in`).
  virtual std::size_t eventCount() const = 0;
  virtual std::string_view eventName(EventId event) const = 0;

  // The id of `tock` for timed systems; none for untimed ones. `tock` is an ordinary visible
  // event otherwise: the system itself applies maximal progress (semantics.md §6.1).
  virtual std::optional<EventId> tockEvent() const = 0;

  // The width in bytes of every state, or 0 when widths vary.
  virtual std::size_t stateWidth() const = 0;

  // For compact visited sets (CheckOptions::compactStates): cuts `state` into parts that recur
  // across states (a RoboChart system: one per machine instance, then the shared tail), each a
  // view into `state`, so that the store keeps each part once and a state as the numbers of its
  // parts. A function of the bytes alone, safe to call from several threads at once; false (the
  // default) keeps the state whole.
  virtual bool splitState(std::string_view state, std::vector<std::string_view>& parts) const {
    (void)state;
    (void)parts;
    return false;
  }

  // Persistent sets for searches that look only for deadlocks (CheckOptions::persistentSets,
  // docs/check-library.md "Persistent sets"): while on, forEachSuccessor may give only some of
  // a state's transitions, chosen (Valmari's stubborn sets) so that every state without
  // transitions reachable in the full system stays reachable, and a state keeps at least one
  // transition if it has any. Paths may be longer and other states lost. With
  // `keepDivergences` the system reduces only where it has shown that no τ-cycle is reachable
  // at all. Returns whether it reduces from now on (false: it gives every transition, as by
  // default). A clone made while they are on reduces alike.
  virtual bool persistentSets(bool on, bool keepDivergences) {
    (void)on;
    (void)keepDivergences;
    return false;
  }
  // For reachability of states that some components decide (docs/check-library.md "Persistent
  // sets for reachability"): the components (splitState's parts) a state predicate reads. Set
  // before persistentSets(true, …): the system then reduces only to moves that leave them
  // unchanged, and says when it did (reducedLastExpansion), so that the search can apply the
  // cycle proviso (a reduced state with a successor seen before is expanded in full). Empty
  // (the default): the deadlock mode above.
  virtual void persistentObserved(std::vector<std::uint32_t> parts) { (void)parts; }
  // Whether the last forEachSuccessor gave only a persistent set while some component is
  // observed.
  virtual bool reducedLastExpansion() const { return false; }
  // forEachSuccessor with the persistent set after `skip` others that qualify (the state's
  // other persistent sets, in a fixed order), or with every transition when there is none left:
  // reducedLastExpansion() says which. A large `skip` gives every transition.
  virtual void forEachSuccessorSkipping(std::string_view state, unsigned skip,
                                        FunctionRef<void(Label, std::string_view)> callback) {
    (void)skip;
    forEachSuccessor(state, callback);
  }

  // Writes the initial state into `out` (replacing its contents).
  virtual void initialState(std::string& out) = 0;

  // Calls `callback` once per outgoing transition of `state`, in a deterministic order. The
  // callback may be called with the same (label, target) twice; algorithms tolerate it.
  // `state` is only read during the call and may point into the caller's storage.
  virtual void forEachSuccessor(std::string_view state, SuccessorCallback callback) = 0;

  // A human-readable description of a state for counter-examples (the configuration of every
  // machine for RoboChart systems). The default prints the bytes in hexadecimal.
  virtual std::string describeState(std::string_view state) const;

  // Another instance of this system for another thread of a search (CheckOptions::threads):
  // the same events with the same ids and names, the same initial state and, for every state,
  // the same transitions in the same order, sharing no mutable data with this instance (or
  // only data made safe for concurrent use). Null when the system cannot be copied so; the
  // search then runs on one thread. Called only from the thread that runs the search, and each
  // clone is used by one thread at a time. The default is null.
  virtual std::unique_ptr<TransitionSystem> clone() { return nullptr; }

  // Called by a search before each forEachSuccessor (and initialState) with a number that
  // grows with the position one thread would expand the state at: searches run later have
  // larger numbers. A system that records something while expanding (a RoboChart system's value
  // notes) stamps the record with it, so that records of several threads' instances can be put
  // in the order of one thread. The default ignores it.
  virtual void expansionOrder(std::uint64_t order) { (void)order; }

  // The first error met while generating successors (RoboChart: an evaluation error), if any;
  // errors are sticky. A search stops at the first batch of states whose expansion set it and
  // the check's verdict is Error with this message (the same on any number of threads: the
  // error of the smallest state id that met one). The default is never set.
  virtual const std::optional<std::string>& runtimeError() const;
};

// "τ", "✓" or the event's name.
std::string labelName(const TransitionSystem& system, Label label);

}  // namespace rc::check
