// The static tables of one machine or operation definition, as C++ constexpr arrays named
// k<Table>_<cls> and the DefInfo kInfo_<cls> that ties them together.
#pragma once

#include <string>
#include <vector>

#include "semantics/machine_def.h"

namespace rc::codegen {

// `eventSync`: per event of the definition, its synchronous connection number or -1.
void emitDefTables(const semantics::MachineDef& def, const std::string& cls, const std::vector<int>& eventSync,
                   std::string& out);

}  // namespace rc::codegen
