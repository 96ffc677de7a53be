// Where generated code and the checker part ways on operations called from during actions.
// The checker runs every thread's calls on a stack of their own, beside the rest of the
// machine (frame.h, docs/semantics-notes.md); the runtime of generated code
// (src/runtime/machine.h) still keeps them on the machine's one frame stack. `generate` and
// `conform` warn at each such call (GENDURINGOP), so nobody mistakes the serialised code for
// the model.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "semantics/machine_def.h"
#include "syntax/diagnostics.h"

namespace rc::semantics {

struct Structure;

// The calls of defined operations in the during actions of `def` that something else of the
// frame runs beside: the inner states of a composite state, or an enclosing state's during
// action. Per call: its range and the path of the state.
std::vector<std::pair<SourceRange, std::string>> concurrentDuringCalls(const MachineDef& def);

// One GENDURINGOP warning per such call of every machine and operation of `structure`.
void warnSerialisedDuringCalls(const Structure& structure, DiagnosticEngine& diags);

}  // namespace rc::semantics
