#include "sema/analyse.h"

namespace rc::sema {

void analyse(Model& model, DiagnosticEngine& diags) {
  // At this point the only errors are syntax errors (from loadProject). A file that did not parse
  // is an incomplete tree: names and types are still worth checking, but structural rules
  // (a missing initial, a junction without transitions, …) would mostly report what the syntax
  // error cut off, so they wait until the syntax is right.
  bool syntaxErrors = diags.hasErrors();
  resolve(model, diags);
  typecheck(model, diags);
  if (!syntaxErrors) checkWellFormedness(model, diags);
}

}  // namespace rc::sema
