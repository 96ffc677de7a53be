// The labelled transition system of `explore --dot` in Graphviz DOT: one node per state
// (labelled with the active states of every machine), one edge per transition labelled with
// its event (`τ`, `✓`, `tock` or the RoboTool name).
#pragma once

#include <string>
#include <vector>

#include "check/state_store.h"
#include "semantics/system.h"

namespace rc::cli {

struct DotEdge {
  check::StateId from, to;
  check::Label label;
};

std::string renderDot(const semantics::RoboChartSystem& system, const check::StateStore& store,
                      const std::vector<DotEdge>& edges);

}  // namespace rc::cli
