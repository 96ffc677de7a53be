// The sections of the well-formedness rules (wellformedness.md B–E and the assertion checks
// of I); checkWellFormedness (analyse.h) runs them all. Each reads the resolved Model only and
// skips silently whatever did not resolve (resolution reported it).
#pragma once

#include <functional>

#include "sema/model.h"
#include "sema/rules/query.h"

namespace rc::sema::rules {

// Every interface, platform, controller, machine, operation and module of the user's files,
// nested ones included (not states).
void forEachElement(const Model& model, const std::function<void(const ast::ContainerDecl&)>& fn);

void checkStates(const Model& model, Reporter& report);       // B: states.cpp
void checkTimed(const Model& model, Reporter& report);        // C: timed.cpp
void checkComponents(const Model& model, Reporter& report);   // D: components.cpp
void checkCalls(const Model& model, Reporter& report);        // D: STM8–STM10, C3/C4 of operations (calls.cpp)
void checkConnections(const Model& model, Reporter& report);  // E: connections.cpp
void checkAssertionFiles(const Model& model, Reporter& report);  // I: assertions.cpp
void checkTypes(const Model& model, Reporter& report);        // F: RecordCycle (types.cpp)
void checkConstants(const Model& model, Reporter& report);    // F: ConstCycle (constants.cpp)

}  // namespace rc::sema::rules
