#include "cli/report_highlight.h"

#include <map>

namespace rc::cli {

namespace {

// "stm:Pkg::Stm" → "Pkg::Stm".
std::string baseOf(const std::string& graphId) {
  auto colon = graphId.find(':');
  return colon == std::string::npos ? graphId : graphId.substr(colon + 1);
}

std::string lastSegment(const std::string& qn) {
  auto p = qn.rfind("::");
  return p == std::string::npos ? qn : qn.substr(p + 2);
}

// Does the configuration of machine `name` belong to the diagram of `base`? The same name, or an
// instance (`Mod::ctrl::ref`) whose last segment is the machine's or a reference of that name.
bool sameMachine(const std::string& name, const std::string& base) {
  return name == base || lastSegment(name) == lastSegment(base);
}

int depth(const diagram::Graph& g, int n) {
  int d = 0;
  for (; n >= 0; n = g.nodes[n].parent) ++d;
  return d;
}

bool isSelfOrAncestor(const diagram::Graph& g, int maybeAncestor, int n) {
  for (; n >= 0; n = g.nodes[n].parent)
    if (n == maybeAncestor) return true;
  return false;
}

}  // namespace

bool showsMachine(const diagram::Graph& graph, const std::string& machine) {
  return sameMachine(machine, baseOf(graph.id));
}

std::vector<StepHighlight> highlightSteps(const diagram::Graph& graph, const verify::RenderedBehaviour& behaviour) {
  const std::string base = baseOf(graph.id);
  std::map<std::string, int> nodeIndex;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) nodeIndex[graph.nodes[i].id] = static_cast<int>(i);
  std::vector<StepHighlight> out(behaviour.steps.size());
  int previousLeaf = -1;
  for (std::size_t s = 0; s < behaviour.steps.size(); ++s) {
    int leaf = -1;
    for (const auto& m : behaviour.steps[s].configuration) {
      if (!sameMachine(m.name, base)) continue;
      for (const auto& path : m.activeStates) {
        for (const char* prefix : {"state:", "node:"}) {
          auto it = nodeIndex.find(prefix + base + "::" + path);
          if (it == nodeIndex.end()) continue;
          out[s].nodes.push_back(it->first);
          leaf = it->second;
        }
      }
    }
    if (leaf >= 0 && previousLeaf >= 0 && leaf != previousLeaf) {
      // The transition taken: from the previous state (or a composite around it) to the new one
      // (or the composite it is the initial state of); the most specific pair when several fit.
      int best = -1, bestScore = -1;
      for (std::size_t e = 0; e < graph.edges.size(); ++e) {
        const auto& edge = graph.edges[e];
        if (edge.from < 0 || edge.to < 0) continue;
        if (!isSelfOrAncestor(graph, edge.from, previousLeaf) || !isSelfOrAncestor(graph, edge.to, leaf)) continue;
        // A transition within a composite that stays active does not explain the move.
        if (isSelfOrAncestor(graph, edge.from, leaf) && isSelfOrAncestor(graph, edge.to, previousLeaf)) continue;
        const int score = depth(graph, edge.from) + depth(graph, edge.to);
        if (score > bestScore) best = static_cast<int>(e), bestScore = score;
      }
      if (best >= 0) out[s].transitions.push_back(graph.edges[best].id);
    }
    if (leaf >= 0) previousLeaf = leaf;
  }
  return out;
}

std::string highlightSvg(const std::string& svg, const std::set<std::string>& visited,
                         const std::set<std::string>& failing) {
  std::string out;
  out.reserve(svg.size() + 64);
  std::size_t at = 0;
  const std::string open = "<g id=\"";
  while (true) {
    std::size_t g = svg.find(open, at);
    if (g == std::string::npos) break;
    std::size_t idStart = g + open.size();
    std::size_t idEnd = svg.find('"', idStart);
    if (idEnd == std::string::npos) break;
    // Ids are written escaped; ours contain no character that escaping changes but `'`.
    const std::string id = svg.substr(idStart, idEnd - idStart);
    const std::string cls = " class=\"";
    std::size_t classAt = idEnd + 1;
    out.append(svg, at, classAt - at);
    at = classAt;
    const bool v = visited.count(id) > 0, f = failing.count(id) > 0;
    if ((v || f) && svg.compare(classAt, cls.size(), cls) == 0) {
      std::size_t classEnd = svg.find('"', classAt + cls.size());
      if (classEnd == std::string::npos) break;
      out.append(svg, classAt, classEnd - classAt);
      if (v) out += " visited";
      if (f) out += " failing";
      at = classEnd;
    }
  }
  out.append(svg, at, std::string::npos);
  return out;
}

}  // namespace rc::cli
