#pragma once
// Parser of CSPM declarations and expressions. Errors are diagnostics with code "CSPPARSE"; a
// declaration that fails to parse is dropped and parsing resumes at the next declaration.
//
// Declaration boundaries (CSPM has no terminator): a declaration ends before a token that is
// first on its line, at a column not greater than the declaration's own first token, outside any
// unfinished `let`, and that either starts a definition (`name =`, `name(...) =`, or one of
// `nametype datatype channel include assert transparent`) or follows a token that can end an
// expression (a name, literal or closing bracket). So `within` followed by `Main` on the next
// line, or `Moves;` followed by `Run`, continue the declaration, and an unclosed bracket cannot
// swallow the next definition. `Timed(...) { ... }` extends to its closing brace and its body is
// parsed as nested declarations.
//
// A definition's right side is an *unparsed process* when any of its tokens is process-only:
// `->`, `[]`, `|~|`, `|||`, `||`, `[|`, `|]`, `[>`, `/\`, `;`, `[[`, `?`, `!`, `&`, a `\` with
// no `@` after it (hiding, not a lambda), or one of the names STOP SKIP TSTOP TSKIP RUN CHAOS
// WAIT prioritise timed_priority. A process without such a token (`P = Q`) is parsed as an
// expression; evaluating it is the process layer's business.
#include <string_view>

#include "csp/ast.h"
#include "syntax/diagnostics.h"

namespace rc::csp {

Script parseScript(FileId file, std::string_view text, uint32_t baseOffset, DiagnosticEngine& diags);

// One expression covering the whole text; nullptr (and a diagnostic) when it does not parse.
ExprPtr parseExpression(FileId file, std::string_view text, uint32_t baseOffset, DiagnosticEngine& diags);

}  // namespace rc::csp
