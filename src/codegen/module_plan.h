// What the generator decides about a module before writing any class: the visible channels
// (their C++ names, which ones the software reads or writes, which are platform operation
// calls), the asynchronous buffers, the machine instances and the uninterpreted functions.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "sema/model.h"
#include "semantics/instantiation.h"
#include "semantics/system_build.h"
#include "syntax/diagnostics.h"

namespace rc::codegen {

struct ChannelPlan {
  std::string name;       // visible name: `Pkg::Mod::obstacle`, `Pkg::Mod::MoveCall`, `tock`
  std::string shortName;  // `obstacle`, `MoveCall`
  std::string id;         // C++ identifier of the channel
  bool directional = false;
  std::vector<const sema::Type*> components;
  bool input = false;     // some machine takes `name.in` (a platform input event)
  bool output = false;    // some machine gives `name.out` (an output to the platform)
  bool call = false;      // a platform operation call
  std::string operation;  // call: the operation's C++ name
  std::vector<std::string> paramNames;  // call: its parameters' names
};

struct ModulePlan {
  const sema::Model& model;
  const semantics::Structure& structure;
  const semantics::Instantiation& values;
  DiagnosticEngine& diags;
  std::string prefix;                 // the module's visible name (`Pkg::Mod`)
  std::string programName;            // the executable
  std::vector<ChannelPlan> channels;  // parallel to structure.channels
  std::vector<std::string> instanceIds;  // per instance: C++ identifier (`ctrl_mv`)
  std::vector<const sema::Type*> bufferTypes;
  std::set<const ast::FunctionDecl*> functions;
  bool ok = true;
  bool exact = false;                          // --types exact
  const semantics::ValueDomain* bounds = nullptr;  // the finite types (exact mode)
  // Synchronous connections, numbered: {(instance, event), (peer, event)}, smaller end first.
  std::map<std::pair<std::pair<int, std::string>, std::pair<int, std::string>>, int> syncIds;
  // The constants the generated code reads, by qualified name, with their values (as events
  // spell them): the trace header lists them.
  std::map<std::string, std::string> constantsRead;
  // The lines every trace the program records starts with (semantics/trace_file.h).
  std::vector<std::string> traceHeader;
};

// The C++ class of definition `def` as run by instance `instance`.
std::string defClassName(const ModulePlan& plan, int instance, int def);

// Appends the tables and class of every definition instance `instance` runs, and the
// instance's holder struct `Inst_<id>` (machines.h).
void emitInstance(ModulePlan& plan, int instance, std::string& out);

}  // namespace rc::codegen
