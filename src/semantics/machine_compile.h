// Compiles a state machine or operation definition into a MachineDef.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "semantics/evaluate.h"
#include "semantics/machine_def.h"
#include "syntax/diagnostics.h"

namespace rc::semantics {

struct CompileContext {
  const sema::Model& model;
  const Instantiation& instantiation;
  DiagnosticEngine& diags;
  // The operation definition a call runs, as an index the system knows, or kNone when the
  // called operation is undefined in scope (the call is then a visible event). `callee` is
  // what the call resolved to (an OpSigDecl or an OperationDecl).
  std::function<int(const ast::Decl* callee)> definedOperation;
};

// Null after a diagnostic (an unsupported construct).
std::unique_ptr<MachineDef> compileMachine(const ast::ContainerDecl& element, std::string name,
                                           CompileContext& context);

}  // namespace rc::semantics
