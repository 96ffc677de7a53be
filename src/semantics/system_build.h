// The structure of a system before it runs: its machine instances, how each machine event is
// bound (visible under a RoboTool name, hidden, synchronised with another machine, or sent
// through a one-place buffer), and its visible alphabet. system_build.cpp derives it from a
// machine, operation, controller or module; system.cpp executes it.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "semantics/machine_compile.h"
#include "semantics/machine_def.h"

namespace rc::semantics {

// A visible channel: `name` with optional direction (`.in`/`.out`) and data components.
struct Channel {
  std::string name;                        // `pkg::Stm::e`, `pkg::Ctrl::opCall`, `tock`
  bool directional = false;
  std::vector<const sema::Type*> components;
  std::vector<std::size_t> radix;          // carrier size per component
  std::uint32_t base = 0;                  // first event id
  std::uint32_t count = 0;
  // Concrete domain, or a replay (SystemOptions::replay): some component has no enumerable
  // carrier (infinite, or too large), so the channel's events get ids as they occur
  // (System::eventId), not a block of `count` ids from `base`.
  bool dynamic = false;
};

struct Binding {
  // Blocked: the event is connected to a controller none of whose machines uses it, so it never
  // happens (the module synchronises it with that controller or the buffer, which never takes
  // part). Discard: an output into a buffer that controller never reads — it goes through.
  enum class Kind { Visible, Hidden, Sync, AsyncSend, AsyncReceive, Blocked, Discard } kind = Kind::Hidden;
  int channel = kNone;       // Visible
  int peer = kNone;          // Sync: the other instance
  std::string peerEvent;     // Sync: the other instance's event name
  int buffer = kNone;        // Async
};

struct Instance {
  std::string name;          // `pkg::Ctrl::stm` for configurations
  int def = 0;
  const ast::Decl* reference = nullptr;  // the `sref` it was created from, if any
  // By event name (operation frames use their caller's events of the same name). A missing
  // or empty entry means hidden.
  std::map<std::string, std::vector<Binding>> events;
  std::map<std::string, int> calls;  // call event name (`opCall`) → visible channel
};

struct Structure {
  std::vector<std::unique_ptr<MachineDef>> defs;
  std::vector<Instance> instances;
  std::vector<Channel> channels;
  std::vector<const sema::Type*> bufferTypes;
  std::vector<std::string> bufferNames;
  std::vector<const ast::VarDecl*> shared;
  std::map<const ast::Decl*, int> sharedSlots;
  // Per shared slot: the channel of its visible `set_x` event (a variable the module's robotic
  // platform provides: each write by the software is seen, `M::set_x.v`), or kNone.
  std::vector<int> setChannels;
  // Per shared slot: the instances that use it, and the platform's initial value (a variable
  // of the module's robotic platform with the slot's name and an initialiser), or null. A slot
  // with several users or a platform initial value propagates (Config::copies).
  std::vector<std::vector<int>> sharedUsers;
  std::vector<const ast::Expr*> platformInit;
  // With SystemOptions::visibleStates: per instance, per node of its machine, the channel of
  // the node's `entered` event (kNone for junctions and for operations' nodes).
  std::vector<std::vector<int>> enteredChannels;
  std::map<const ast::Decl*, const ast::Decl*> constantAliases;  // see StepperSetup
  int terminateChannel = kNone;  // kNone: termination is hidden (modules)
  int tockChannel = kNone;
  std::string elementName;
};

// Null after a diagnostic.
std::unique_ptr<Structure> buildStructure(const sema::Model& model, const ast::Decl& element,
                                          const Instantiation& instantiation, bool timed,
                                          DiagnosticEngine& diags, bool visibleStates = false,
                                          bool replay = false);

// RoboTool's spelling of an element's name: the package `a::b` as `a_b`, then `::Name`.
std::string roboToolName(const sema::Model& model, const ast::Decl& element);

}  // namespace rc::semantics
