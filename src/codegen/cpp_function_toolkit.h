// The function_toolkit's predicates, the relation_toolkit's `funcomp` and the sequence_toolkit's
// `squash` as C++ expressions (robochart/function_toolkit.h), with the engine's meaning
// (semantics/toolkit.cpp): computed on the argument's set of pairs, with the carriers the
// engine takes from the argument's static type written out as lists.
#pragma once

#include <string>

#include "codegen/cpp_expr.h"

namespace rc::codegen {

// When `fn` (a toolkit function called by `e`) is one of those, its C++ expression in `out`
// (or a placeholder after a diagnostic) and true; false for the other toolkit functions.
bool functionToolkitCall(DefScope& s, const ast::FunctionDecl& fn, const ast::Expr& e, std::string& out);

}  // namespace rc::codegen
