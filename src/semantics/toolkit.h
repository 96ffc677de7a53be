// The standard toolkit functions (set_toolkit, relation_toolkit, function_toolkit,
// sequence_toolkit) on values: relations and functions are sets of pairs, sequences are
// 1-indexed. Partial functions outside their precondition (head of <>, min of {}) give
// EvalStatus::Blocked.
#pragma once

#include <string>
#include <vector>

#include "semantics/domain.h"
#include "semantics/value.h"

namespace rc::semantics {

struct ToolkitCall {
  const std::string& name;
  const std::vector<Value>& args;
  const std::vector<const sema::Type*>& argTypes;  // static types of the arguments
  const sema::Type* resultType;                    // static type of the call
  const ValueDomain& domain;
};

// Is `name` one of the toolkit functions this file implements?
bool isToolkitFunction(const std::string& name);

EvalStatus callToolkit(const ToolkitCall& call, Value& out, std::string& message);

// Applies a function or relation (a set of pairs) to `arg`: the unique image, Blocked when
// `arg` is outside the domain, Error when the relation has several images.
EvalStatus applyRelation(const Value& relation, const Value& arg, Value& out, std::string& message);

}  // namespace rc::semantics
