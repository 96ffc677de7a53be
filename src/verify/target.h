// `--target NAME` of explore and animate: a behavioural element named like an assertion's
// subject — its fully qualified name (`pkg::Stm`, `Mod::ctrl::stm`) or any unique suffix of it
// (`Stm`, `ctrl::stm`).
#pragma once

#include <string>

#include "sema/model.h"

namespace rc::verify {

// The state machine, operation, controller, module or reference (in a controller or module)
// named `name`; null with a message in `error` that lists the candidates when the name is
// unknown or ambiguous.
const ast::Decl* resolveTarget(const sema::Model& model, const std::string& name, std::string& error);

// Is `decl` something buildSystem can compile (the kinds above)?
bool isBehaviouralElement(const ast::Decl& decl);

}  // namespace rc::verify
