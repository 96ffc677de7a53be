#include "sema/model.h"

#include <algorithm>

namespace rc::sema {

bool Model::isBuiltin(const ast::File* f) const {
  return std::find(builtinFiles.begin(), builtinFiles.end(), f) != builtinFiles.end();
}

}  // namespace rc::sema
