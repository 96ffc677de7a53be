#include "semantics/serialised_calls.h"

#include <set>

#include "semantics/system_build.h"

namespace rc::semantics {

std::vector<std::pair<SourceRange, std::string>> concurrentDuringCalls(const MachineDef& def) {
  std::vector<std::pair<SourceRange, std::string>> out;
  for (const Node& node : def.nodes) {
    if (node.during == kNone) continue;
    bool concurrent = !node.children.empty();
    for (int a = node.parent; a != kNone && !concurrent; a = def.nodes[a].parent)
      concurrent = def.nodes[a].during != kNone;
    if (!concurrent) continue;
    for (int pc = node.during; pc >= 0 && pc < static_cast<int>(def.code.size()); ++pc) {
      const Instr& in = def.code[pc];
      if (in.op == OpCode::End) break;
      if (in.op == OpCode::CallDefined) out.emplace_back(in.range, node.path);
    }
  }
  return out;
}

void warnSerialisedDuringCalls(const Structure& structure, DiagnosticEngine& diags) {
  std::set<std::pair<unsigned, unsigned>> seen;  // a definition compiled per instance: warn once
  for (const auto& def : structure.defs)
    for (const auto& [range, state] : concurrentDuringCalls(*def)) {
      if (!seen.insert({static_cast<unsigned>(range.file), static_cast<unsigned>(range.begin)}).second) continue;
      diags.warning("GENDURINGOP", range,
                    "generated code runs this operation, called from the during action of '" + state +
                        "', on the machine's one frame stack: while it runs, the inner states (and enclosing "
                        "during actions) wait, and an inner transition abandons it; the model (and `verify`) "
                        "runs it beside them, so the generated code has fewer behaviours");
    }
}

}  // namespace rc::semantics
