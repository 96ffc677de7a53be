#include "sema/analyse.h"

namespace rc::sema {

void analyse(Model& model, DiagnosticEngine& diags) {
  resolve(model, diags);
  typecheck(model, diags);
  checkWellFormedness(model, diags);
}

}  // namespace rc::sema
