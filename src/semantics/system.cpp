// TEMPORARY placeholder until the engine lands (integrator replaces this file).
#include "semantics/system.h"

namespace rc::semantics {

std::unique_ptr<RoboChartSystem> buildSystem(const sema::Model&, const ast::Decl& element,
                                             const Instantiation&, const SystemOptions&,
                                             DiagnosticEngine& diags) {
  diags.error("SEM0", element.range, "the semantics engine is not built yet");
  return nullptr;
}

}  // namespace rc::semantics
