// The static tables of one machine or operation definition, as C++ constexpr arrays named
// k<Table>_<cls> and the DefInfo kInfo_<cls> that ties them together.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "semantics/machine_def.h"

namespace rc::codegen {

// `eventSync`: per event of the definition, its synchronous connection number or -1.
void emitDefTables(const semantics::MachineDef& def, const std::string& cls, const std::vector<int>& eventSync,
                   std::string& out);

// The runtime's NodeInfo::duringMask of node `leaf`: bit k when the node or an ancestor at
// depth k has a during action (depth 63 and deeper share bit 63).
std::uint64_t duringMask(const semantics::MachineDef& def, const semantics::Node& leaf);

}  // namespace rc::codegen
