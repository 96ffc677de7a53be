#pragma once
// Parser of CSPM processes: the raw right-hand sides kept by the declaration parser
// (Decl::Kind::UnparsedProcess, rawText/rawRange). Errors are diagnostics with code "CSPPROC" and
// the exact range in the original file (the raw text's offsets are those of the file).
//
// Precedence, loosest first: `if`/`let`/replicated operators (bodies extend as far as
// possible), `|||` `[| A |]` `[ A || B ]`, `|~|`, `[]`, `/\`, `[>`, `;`, `\` (RoboTool writes
// `P \ A ; STOP`), then the prefix forms `e -> P` and `b & P` (whose bodies are prefix-level
// terms, so `a -> P ; Q` is `(a -> P) ; Q`, the same process as `a -> (P ; Q)`), then renaming
// `P[[a <- b]]`, then atoms: STOP, SKIP, TSTOP, TSKIP, `RUN(A)`, `CHAOS(A)`, `WAIT(n)`,
// `prioritise(P, <A1, ...>)`, `timed_priority(P)`, `(P)`, and calls `N` / `N(args)`.
#include <string_view>

#include "csp/process_ast.h"
#include "syntax/diagnostics.h"

namespace rc::csp {

// Parses `text`, which lies at byte `baseOffset` of `file`. `timed` marks every node as written
// inside a Timed(OneStep) section. nullptr after a diagnostic.
ProcPtr parseProcess(FileId file, std::string_view text, uint32_t baseOffset, bool timed, DiagnosticEngine& diags);

// The process of a declaration: an UnparsedProcess is parsed; a Definition whose body is an
// expression (`P = Q`, `S = M::O__(0)`, `P = if b then Q else R`) is read as a process.
ProcPtr processOfDecl(const Decl& decl, bool timed, DiagnosticEngine& diags);

// A process written as an expression: names, calls and `if`. The expression must outlive the
// result (its arguments are referenced, not copied).
ProcPtr processOfExpression(const Expr& e, bool timed, DiagnosticEngine& diags);

}  // namespace rc::csp
