// Evaluation of RoboChart expressions (language.md §8) in a value domain: literals, names,
// arithmetic (saturating in the finite domain), logic, comparisons, sets, sequences, tuples,
// records, enumerations, if/let/lambda/quantifiers over finite carriers, the standard toolkit
// functions (set_toolkit, sequence_toolkit, relation_toolkit, function_toolkit, core) and
// user functions (bodies from the instantiation; otherwise the result type's default value).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "semantics/domain.h"
#include "semantics/instantiation.h"
#include "semantics/value.h"

namespace rc::semantics {

// What an expression can read from the running system.
class Environment {
 public:
  virtual ~Environment() = default;
  // The current value of a variable, constant or parameter (VarDecl or ParamDecl). False when
  // the declaration is not in scope (an internal error the evaluator reports).
  virtual bool lookup(const ast::Decl* decl, Value& out) = 0;
  // since(C) and sinceEntry(S) in time units (saturated at the clock's bound).
  virtual std::int64_t since(const ast::Decl* clock) = 0;
  virtual std::int64_t sinceEntry(const ast::Decl* state) = 0;
};

class EvalWalk;  // evaluate.cpp

class ExpressionEvaluator {
 public:
  ExpressionEvaluator(const Instantiation& instantiation);

  // Evaluates `e`; on Blocked or Error, `message()`/`range()` say why and where.
  EvalStatus evaluate(const ast::Expr& e, Environment& env, Value& out);

  // Does `e` mention since(…) or sinceEntry(…) anywhere (also through let/if)? Cached per node.
  bool mentionsClock(const ast::Expr& e) const;

  const std::string& message() const { return message_; }
  SourceRange range() const { return range_; }

 private:
  const Instantiation& inst_;
  std::string message_;
  SourceRange range_;
  // (implementation state: binder scopes, caches)
  friend class EvalWalk;
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace rc::semantics
