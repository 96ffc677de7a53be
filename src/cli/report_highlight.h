// Where a counter-example goes in a machine's diagram: the diagram ids (`state:Pkg::Stm::S::T`,
// `node:Pkg::Stm::i0`, `transition:Pkg::Stm::t3`) of the states and junctions each step's
// configuration is in, and of the transitions between consecutive ones; and the SVG with those
// elements given the classes the report's CSS colours.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "diagram/diagram.h"
#include "verify/result.h"

namespace rc::cli {

// Is `graph` the diagram of the machine a configuration names (`Pkg::Stm`, or an instance path
// such as `Mod::ctrl::stm` whose last segment is the machine's)?
bool showsMachine(const diagram::Graph& graph, const std::string& machine);

// The states and transitions the diagram shows for each step of `behaviour`.
struct StepHighlight {
  std::vector<std::string> nodes;        // the active state path's node ids, outermost first
  std::vector<std::string> transitions;  // taken to reach this step from the one before
};

std::vector<StepHighlight> highlightSteps(const diagram::Graph& graph, const verify::RenderedBehaviour& behaviour);

// `svg` with class `visited` added to every element whose id is in `visited`, and `failing` to
// those in `failing` (the last step's).
std::string highlightSvg(const std::string& svg, const std::set<std::string>& visited,
                         const std::set<std::string>& failing);

}  // namespace rc::cli
