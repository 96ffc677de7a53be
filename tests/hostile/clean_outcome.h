// What counts as a clean outcome of a command on hostile input: a diagnostic or a verdict with a
// documented exit status (0, 1, 2), never a death by signal, an internal error (3), a sanitizer's
// report, a hang past the time limit, memory past the limit, output a terminal would act on, or
// missing JSON.
#pragma once

#include <string>

#include "hostile/command_matrix.h"
#include "hostile/limited_child.h"

namespace rc::hostile {

// Empty when `o` is clean; else what is wrong, with the start of what it printed.
std::string problemWith(const Invocation& inv, const ChildOutcome& o);

}  // namespace rc::hostile
