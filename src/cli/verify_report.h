// Printing verify's results: the human report (one aligned line per assertion, then the
// counter-examples and witnesses, then a summary) and the JSON object of decisions.md §6.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "verify/result.h"

namespace rc::cli {

std::string renderTextReport(const std::vector<AssertionResult>& results, double seconds);
nlohmann::ordered_json renderJsonReport(const std::vector<AssertionResult>& results, double seconds);

// One machine's configuration on one line: `pkg::Stm: s0::s1 (idle); x = 0, y = 1; C = 3`.
std::string configurationLine(const semantics::MachineConfiguration& machine);
nlohmann::ordered_json configurationJson(const std::vector<semantics::MachineConfiguration>& machines);

// The behaviour as indented text lines: the trace, then (withSteps) every step with the
// configuration it leads to and the loop, then the failure.
std::string behaviourText(const RenderedBehaviour& behaviour, const std::string& indent, bool withSteps);

}  // namespace rc::cli
