// RoboChart expressions of one machine or operation definition as C++ expressions (native
// types). Names become members of the generated class (`v_x` variables, `p_x` parameters),
// constants their values, `since(C)` / `sinceEntry(S)` the runtime's clock reads.
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sema/model.h"
#include "semantics/instantiation.h"
#include "semantics/machine_def.h"
#include "semantics/system_build.h"
#include "syntax/diagnostics.h"

namespace rc::codegen {

// Everything an expression of one definition, run by one machine instance, can refer to.
struct DefScope {
  const sema::Model& model;
  const semantics::MachineDef& def;
  const semantics::Structure& structure;
  const semantics::Instantiation& values;  // constants' values
  const ast::Decl* instanceReference;      // the sref of the instance (per-instance constants)
  // An operation: the frames that call it, nearest first, while each has one caller — the
  // definition and the C++ path to it (`caller_->`, `caller_->caller_->`).
  std::vector<std::pair<const semantics::MachineDef*, std::string>> callers;
  DiagnosticEngine& diags;
  bool& ok;
  std::set<const ast::FunctionDecl*>& functions;  // uninterpreted functions called
  bool exact;                                     // --types exact: bounded, saturating numbers
  const semantics::ValueDomain& bounds;           // the finite types' ranges (exact mode)
  // Binders in scope (lambda parameters, let names), innermost last: the C++ name of each.
  std::vector<std::pair<const ast::Name*, std::string>> binders = {};
  int lambdaDepth = 0;        // inside a lambda's body: a plain function, no machine state
  // The lambdas (and set comprehensions) being written, outermost first. What a body reads
  // from outside it (variables, outer binders) is copied, when the value is formed, into a
  // static slot of its own (`c<id>_<k>`), which the plain function reads.
  struct LambdaFrame {
    std::size_t binderMark = 0;  // its binders start here in `binders`
    int id = 0;
    const sema::Type* result = nullptr;  // the type of what its body gives
    std::vector<std::pair<const void*, std::string>> captures;  // what, and its C++ text outside
  };
  std::vector<LambdaFrame> lambdaFrames = {};
  std::set<const ast::Name*> predicateBinders = {};  // let names bound to `{x : T | P}`
  bool allowPredicateSet = false;  // the expression being written may be a `{x : T | P}`
  int exprDepth = 0;                    // nesting of emitExpr
  const sema::Type* topType = nullptr;  // the type of the outermost expression being written
  // The constants the code reads, by qualified name, with their values as an event spells them:
  // the trace header records them (semantics/trace_file.h). Null: not recorded.
  std::map<std::string, std::string>* constantsRead = nullptr;
  int freshNames = 0;         // for the C++ names of binders
  const sema::Type* expected = nullptr;  // the type a literal (`{}`, `<>`) is wanted in
};

// Exact mode: the range of a numeric type ("lo, hi" as C++ literals); empty otherwise.
std::string exactRange(DefScope& scope, const sema::Type* type);

// Reports that `what` cannot be generated yet (an error at `range`) and returns a placeholder.
std::string unsupported(DefScope& scope, SourceRange range, const std::string& what);

// A C++ expression whose type is the C++ type of the expression's RoboChart type.
std::string emitExpr(DefScope& scope, const ast::Expr& e);

// The same converted to `target` (numeric conversions are explicit, for -Wconversion-free code).
std::string emitExprAs(DefScope& scope, const ast::Expr& e, const sema::Type* target);

// The member a variable name denotes (`v_x`, `p_x`, the calling machine's `caller_->v_x`, a
// shared `ch_.sharedK`) and its type; a placeholder after a diagnostic.
std::string emitVariable(DefScope& scope, const ast::QualifiedName& name, const sema::Type** type);

}  // namespace rc::codegen
