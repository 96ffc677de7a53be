// FDR's `include "file"` in csp blocks and instantiations.csp: the named file's declarations
// take the include's place. Read relative to the file that contains the include, and only from
// inside the given folders (the project's), so a csp block cannot read /etc/passwd, /dev/zero or
// a file outside the project; a cycle of includes is an error.
//
// RoboTool's own property files include the definitions it generates (`defs/M_defs.csp`,
// `../defs/file_defs.csp`, `Module.csp`), which robochart builds from the model itself: such an
// include whose file does not exist is skipped with a warning. Any other include that cannot be
// read is an error, so that no assertion is decided without the definitions it names.
#pragma once

#include <filesystem>
#include <vector>

#include "csp/ast.h"
#include "syntax/diagnostics.h"
#include "syntax/source.h"

namespace rc::csp {

struct IncludeOptions {
  SourceManager* sources = nullptr;                 // included files are added to it
  std::vector<std::filesystem::path> folders;       // an included file must lie inside one
  static constexpr int kMaxDepth = 32;              // includes nested deeper are refused
};

// Replaces every Include declaration of `script` (nested Timed sections included) by the
// declarations of its file, recursively. `from` is the file whose text `script` was parsed
// from. Problems are diagnostics: CSPINCLUDE errors, and warnings for skipped generated files.
void expandIncludes(Script& script, FileId from, const IncludeOptions& options, DiagnosticEngine& diags);

}  // namespace rc::csp
