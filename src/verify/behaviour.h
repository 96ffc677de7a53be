// Turns a check's counter-example (state bytes and labels) into names and configurations
// while its system is still alive.
#pragma once

#include "check/check_result.h"
#include "verify/result.h"
#include "semantics/system.h"

namespace rc::verify {

// `system` is usually a RoboChartSystem (configurations of every machine); any other system
// (a CSP process, a renamed view) is shown through its describeState().
RenderedBehaviour renderBehaviour(const check::TransitionSystem& system, const check::CounterExample& example,
                                  const std::string& semantics);

// A failure that no behaviour demonstrates ("no such behaviour exists: …").
RenderedBehaviour noBehaviour(const std::string& semantics, const std::string& failure);

}  // namespace rc::verify
