// Semantic analysis of a loaded project: resolution, type checking, well-formedness.
#pragma once

#include "sema/model.h"

namespace rc::sema {

// Fills the Model's side tables (resolve.cpp).
void resolve(Model& model, DiagnosticEngine& diags);
// Types every expression and reports typing errors (typecheck.cpp).
void typecheck(Model& model, DiagnosticEngine& diags);
// Every rule of wellformedness.md, each with its stable code (rules/*.cpp).
void checkWellFormedness(const Model& model, DiagnosticEngine& diags);

// All three, in order.
void analyse(Model& model, DiagnosticEngine& diags);

}  // namespace rc::sema
