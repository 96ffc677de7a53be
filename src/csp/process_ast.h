#pragma once
// Syntax tree of CSPM processes: the right-hand sides the declaration parser keeps raw
// (Decl::Kind::UnparsedProcess). Values inside processes (event fields, guards, sets, arguments)
// stay csp::Expr and are evaluated by csp::Evaluator.
#include <memory>
#include <string>
#include <vector>

#include "csp/ast.h"

namespace rc::csp {

struct Proc;
using ProcPtr = std::unique_ptr<Proc>;

// One field of a prefix after the channel expression: `.v`, `!v`, `?x` or `?x:S`.
struct PrefixField {
  char op = '.';        // '.', '!', '?' or '$' (non-deterministic input)
  ExprPtr expr;         // the value ('.', '!') or the pattern ('?')
  ExprPtr restriction;  // '?x:S': S
};

// A process argument of a call (`Deadline(a -> SKIP, 0)`): a process or a value expression.
struct ProcArg {
  ProcPtr proc;
  ExprPtr expr;
  const Expr* ref = nullptr;  // an argument owned by a declaration (processOfDecl)
  const Expr* value() const { return expr ? expr.get() : ref; }
};

struct Proc {
  enum class Kind {
    Stop, Skip, TStop, TSkip,
    Prefix,         // exprs[0] = event expression, fields, kids[0] = body
    Guard,          // exprs[0] = condition, kids[0]
    ExtChoice, IntChoice, Seq, Interrupt, Timeout, Interleave,  // kids[0], kids[1]
    Hide,           // kids[0] \ exprs[0]
    Project,        // kids[0] |\ exprs[0]: every event outside exprs[0] hidden
    Exception,      // kids[0] [| exprs[0] |> kids[1]
    Parallel,       // kids[0] [| exprs[0] |] kids[1]
    SyncExtChoice,  // kids[0] [+ exprs[0] +] kids[1]: events of exprs[0] synchronised, the rest choose
    SyncInterrupt,  // kids[0] /+ exprs[0] +\ kids[1]: events of exprs[0] synchronised, the rest of kids[1] interrupt
    LinkedParallel, // kids[0] [ from <-> to, … | generators ] kids[1] (renames, exprs as Rename's)
    AlphaParallel,  // kids[0] [ exprs[0] || exprs[1] ] kids[1]
    RepExtChoice, RepIntChoice, RepInterleave, RepSeq,  // pattern : exprs[0] @ kids[0]
    RepParallel,    // [| exprs[1] |] pattern : exprs[0] @ kids[0]
    RepAlphaParallel,  // || pattern : exprs[0] @ [exprs[1]] kids[0] (exprs[1] may use the pattern)
    Rename,         // kids[0] [[ renames ]], generators in exprs
    Run, Chaos, Wait,  // exprs[0]
    Prioritise,     // kids[0], exprs[0] = the sequence of sets
    TimedPriority,  // kids[0]
    If,             // exprs[0] = condition, kids[0], kids[1]
    Let,            // letScript, kids[0]; letProcs parallel to the process decls of the script
    Call,           // name(args), or a bare name (no args)
  };
  Kind kind;
  SourceRange range;
  bool timed = false;  // written inside a Timed(OneStep) { ... } section
  std::vector<ProcPtr> kids;
  std::vector<ExprPtr> exprs;
  std::vector<const Expr*> exprRefs;  // expressions owned by a declaration (processOfDecl)
  std::vector<PrefixField> fields;  // Prefix
  ExprPtr pattern;                  // replicated operators: the bound pattern
  std::vector<std::pair<ExprPtr, ExprPtr>> renames;  // Rename: from <- to
  std::string name;                 // Call
  bool hasArgs = false;             // Call: `P()` vs `P`
  std::vector<ProcArg> args;        // Call
  std::shared_ptr<Script> letScript;  // Let: the local declarations
  std::vector<std::pair<const Decl*, ProcPtr>> letProcs;  // Let: parsed local processes
  uint32_t height = 0;  // the parser's cache of the tree height (0: not computed)

  Proc(Kind k, SourceRange r) : kind(k), range(r) {}
  const Expr& expr(size_t i) const { return i < exprs.size() ? *exprs[i] : *exprRefs[i]; }
};

}  // namespace rc::csp
