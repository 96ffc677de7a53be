// The members a behavioural element sees: its own declarations plus those of the interfaces it
// uses, provides or requires (language.md §4), looking through references.
#pragma once

#include <vector>

#include "sema/model.h"

namespace rc::semantics {

struct Members {
  std::vector<const ast::VarDecl*> localVars;     // declared here, or in a used/provided interface
  std::vector<const ast::VarDecl*> requiredVars;  // in a required interface (shared)
  std::vector<const ast::EventDecl*> events;
  std::vector<const ast::ClockDecl*> clocks;
  std::vector<const ast::ClockDecl*> requiredClocks;  // the subset from required interfaces
  std::vector<const ast::Decl*> requiredOps;      // OpSigDecls of required interfaces
  std::vector<const ast::Decl*> definedOps;       // OperationDecls: `operation` or `opref` here
};

// Follows sref/cref/rref/opref to their target; anything else is returned as it is.
const ast::Decl* dereference(const sema::Model& model, const ast::Decl* decl);

Members membersOf(const sema::Model& model, const ast::ContainerDecl& element);

}  // namespace rc::semantics
