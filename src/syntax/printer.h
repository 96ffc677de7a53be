// The canonical printer: `robochart format`. print(parse(x)) parses back to the same AST.
#pragma once

#include <string>

#include "syntax/ast.h"

namespace rc {

std::string printFile(const ast::File& file);

}  // namespace rc
