// Assertions that need CSP processes (issue 4): `refines`, `equals`, `does not refine`,
// `is not equal to` between model elements and processes of csp blocks, the unary forms on
// a csp-block process, and the `assert` lines of csp blocks (verify_csp_assert.h turns those
// into a ProcessQuery). One call checks one semantics (untimed or timed).
#pragma once

#include <string>
#include <vector>

#include "check/checks.h"
#include "check/refinement.h"
#include "verify/assertions.h"
#include "verify/checks.h"
#include "verify/result.h"

namespace rc::verify {

// Does this assertion need the CSP process layer (a refinement form, or a subject that is a
// process of a csp block)?
bool needsProcesses(const sema::Model& model, const ast::AssertionDecl& assertion);

SemanticsResult verifyWithProcesses(const sema::Project& project, const AssertionEntry& entry,
                                    const VerifySettings& settings, bool timed);

// One process of a query: a model element or csp-block process named in an `assertion`, or a
// CSP process expression written in an `assert` line (compiled in the context of the file's
// csp blocks for the semantics at hand).
struct ProcessSide {
  const ast::QualifiedName* name = nullptr;  // the named form
  std::string text;                          // else: the expression...
  SourceRange range;                         // ...and where it lies in the file
  bool timed = false;                        // written inside a Timed(…) section
};

// What to check about processes, whichever syntax asked it.
struct ProcessQuery {
  enum class Form {
    Refinement,   // spec ⊑ impl
    Equivalence,  // spec and impl refine each other (impl's direction checked first)
    Property,     // a unary property of `spec`
  };
  Form form = Form::Refinement;
  bool negated = false;
  check::RefinementModel model = check::RefinementModel::FailuresDivergences;
  ProcessSide spec, impl;
  // Two model elements compared: rename the impl's events onto the spec's (RoboTool does).
  bool renameElements = false;
  // Property: which one (DeadlockFree, DivergenceFree, Deterministic, TimelockFree,
  // Terminates, DoesNotTerminate).
  ast::AssertionKind property = ast::AssertionKind::DeadlockFree;
  // DeadlockFree: FDR's `:[deadlock free]` in this model even in the timed semantics (an
  // assert line means what FDR means); false: the RoboChart assertion's timed deadlock check.
  bool fdrDeadlock = false;
  check::Model deadlockModel = check::Model::FailuresDivergences;
  // Replaces the failure text of a counter-example (e.g. for `:[has trace]`); empty: keep.
  std::string failureText;
  // Replaces "the refinement holds …" when a negated refinement fails; empty: keep.
  std::string refinesText;
  const std::vector<ast::WithParam>* with = nullptr;  // instantiation (level 4)
};

SemanticsResult verifyProcessQuery(const sema::Project& project, const AssertionEntry& entry,
                                   const ProcessQuery& query, const VerifySettings& settings, bool timed);

}  // namespace rc::verify
