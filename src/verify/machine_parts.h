// The parts RoboTool's generated CSP builds a state machine's process from, as csp blocks may
// name them (navigation csp-gen, `defs/<Pkg>_<Stm>.csp`): the memory channels of its variables
// (`…::get_x`, `…::set_x`, and `…::set_EXT_x` for a shared variable), the clock channels of its
// states and clocks (`…::get_CLID_S`), the memory cells `…::Memory_x(v)`, the memory
// `…::varMemory(id__, …)` and the state clocks `…::Clock_CLID_S(id__, x)`.
//
// RoboTool hides the memory and clock channels inside `D__`/`O__` (`Stateful(id__)` hides
// `getsetLocalChannels`; `Behaviour(id__)` hides `stateClockSync`), so the element's processes
// never do these events; only the parts do. The parts are written here as CSPM text over the
// same names (docs/semantics-notes.md, "RoboTool's machine parts in csp blocks").
#pragma once

#include <string>
#include <vector>

#include "sema/model.h"

namespace rc::verify {

struct MachineParts {
  std::string element;  // RoboTool name: `Pkg::Stm`, `Pkg::Ctrl::ref`
  struct Variable {
    const ast::VarDecl* decl = nullptr;
    bool shared = false;  // from a required interface: also `set_EXT_x`
  };
  std::vector<Variable> variables;
  // Clock identifiers with the scope their channel is declared in: {"", "C"} for a clock C
  // or a top-level state C, {"S", "T"} for the state S::T (RoboTool nests state modules).
  struct ClockId {
    std::string scope;
    std::string name;
    bool state = false;  // a state's entry clock (reset by `…::S::entered`)
  };
  std::vector<ClockId> clocks;
  std::size_t constants = 0;  // parameters after id__ of `varMemory`
};

// The parts of `element` (null unless it is, or refers to, a state machine).
bool machinePartsOf(const sema::Model& model, const ast::Decl* element, std::string roboToolName,
                    std::size_t constants, MachineParts& out);

// `…::get_x` → the variable; null when `channel` is no memory channel of `parts`.
// `kind` receives "get", "set" or "set_EXT".
const MachineParts::Variable* memoryChannel(const MachineParts& parts, std::string_view channel, std::string* kind);
// `…::get_CLID_S` → the clock; null when it is none of `parts`.
const MachineParts::ClockId* clockChannel(const MachineParts& parts, std::string_view channel);
// The name of the value the memory of `x` starts with (resolved by ModelResolver::value).
std::string initialValueName(const MachineParts& parts, const ast::VarDecl& x);
bool isInitialValueName(std::string_view name);

// CSPM definitions of the memory and clock processes of `machines` (the clocks in a timed
// section, when `timed`).
std::string partDefinitions(const std::vector<MachineParts>& machines, bool timed);

}  // namespace rc::verify
