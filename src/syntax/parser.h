// The recursive-descent parser for `.rct` and `.assertions` files (language.md).
#pragma once

#include <memory>

#include "syntax/ast.h"
#include "syntax/diagnostics.h"
#include "syntax/source.h"

namespace rc {

struct ParseOptions {
  // Parse with the assertion grammar (the .rct grammar plus assertions, csp blocks, …).
  // parseFile() sets this from the file extension (`.assertions`).
  bool assertions = false;
};

// Parses one file. Never fails: on errors it reports diagnostics (codes P…, LEX…) and recovers,
// returning the items it could build. Never crashes or hangs on any input.
std::unique_ptr<ast::File> parse(const SourceManager& sm, FileId file, DiagnosticEngine& diags,
                                 ParseOptions options);
// Chooses the grammar from the file name.
std::unique_ptr<ast::File> parseFile(const SourceManager& sm, FileId file, DiagnosticEngine& diags);

}  // namespace rc
