// The static tables of one definition for the runtime (robochart/machine.h): nodes, outgoing
// transitions, transitions, clock resets, instructions, clocks and the synchronous connection
// of each event — the engine's MachineDef, written as constexpr arrays.
#include "codegen/machine_tables.h"

#include <algorithm>

#include "codegen/cpp_names.h"

namespace rc::codegen {

using namespace semantics;

namespace {

const char* nodeKind(NodeKind k) {
  switch (k) {
    case NodeKind::Initial: return "robochart::NodeKind::Initial";
    case NodeKind::Junction: return "robochart::NodeKind::Junction";
    case NodeKind::State: return "robochart::NodeKind::State";
    case NodeKind::Final: return "robochart::NodeKind::Final";
  }
  return "";
}

const char* triggerKind(TriggerKind k) {
  switch (k) {
    case TriggerKind::None: return "robochart::Trigger::None";
    case TriggerKind::Plain: return "robochart::Trigger::Plain";
    case TriggerKind::Input: return "robochart::Trigger::Input";
    case TriggerKind::Output: return "robochart::Trigger::Output";
    case TriggerKind::Sync: return "robochart::Trigger::Sync";
  }
  return "";
}

const char* opName(OpCode op) {
  switch (op) {
    case OpCode::Assign: return "robochart::Op::Assign";
    case OpCode::Output: return "robochart::Op::Output";
    case OpCode::Input: return "robochart::Op::Input";
    case OpCode::CallUndefined: return "robochart::Op::CallUndefined";
    case OpCode::CallDefined: return "robochart::Op::CallDefined";
    case OpCode::Wait: return "robochart::Op::Wait";
    case OpCode::Reset: return "robochart::Op::Reset";
    case OpCode::JumpIfFalse: return "robochart::Op::JumpIfFalse";
    case OpCode::Jump: return "robochart::Op::Jump";
    case OpCode::DeadlineBegin: return "robochart::Op::DeadlineBegin";
    case OpCode::DeadlineEnd: return "robochart::Op::DeadlineEnd";
    case OpCode::End: return "robochart::Op::End";
  }
  return "";
}

std::string str(int n) { return std::to_string(n); }

}  // namespace

// NodeInfo::duringMask: the depths at which the node or an ancestor has a during action (the
// during threads that can run while the node is the leaf); depth 63 and deeper share bit 63.
std::uint64_t duringMask(const MachineDef& def, const Node& leaf) {
  std::uint64_t mask = 0;
  for (const Node* n = &leaf;; n = &def.nodes[static_cast<std::size_t>(n->parent)]) {
    if (n->during >= 0) mask |= std::uint64_t{1} << std::min(n->depth, 63);
    if (n->parent < 0) break;
  }
  return mask;
}

void emitDefTables(const MachineDef& def, const std::string& cls, const std::vector<int>& sync, std::string& out) {
  std::vector<int> outgoing, resets;
  out += "inline constexpr robochart::NodeInfo kNodes_" + cls + "[] = {\n";
  for (const Node& n : def.nodes) {
    int first = static_cast<int>(outgoing.size());
    outgoing.insert(outgoing.end(), n.outgoing.begin(), n.outgoing.end());
    out += "    {" + std::string(nodeKind(n.kind)) + ", " + str(n.parent) + ", " + str(n.depth) + ", " +
           str(n.kind == NodeKind::State && !n.children.empty() ? n.initial : -1) + ", " + str(n.entry) + ", " +
           str(n.during) + ", " + str(n.exit) + ", " + str(first) + ", " + str(static_cast<int>(n.outgoing.size())) +
           ", " + stringLiteral(n.path) + ", " + std::to_string(duringMask(def, n)) + "ull},\n";
  }
  if (def.nodes.empty()) out += "    {robochart::NodeKind::Initial, -1, 0, -1, -1, -1, -1, 0, 0, \"\", 0},\n";
  out += "};\n";
  out += "inline constexpr robochart::TransitionInfo kTransitions_" + cls + "[] = {\n";
  for (const Transition& t : def.transitions) {
    int first = static_cast<int>(resets.size());
    resets.insert(resets.end(), t.resets.begin(), t.resets.end());
    // A condition on the received value is checked by trigger(), per value (semantics engine).
    out += "    {" + str(t.source) + ", " + str(t.target) + ", " + triggerKind(t.trigger) + ", " +
           (t.condition && !t.conditionReadsInput ? "true" : "false") + ", " + (t.conditionElse ? "true" : "false") + ", " +
           (t.deadline ? "true" : "false") + ", " + str(first) + ", " + str(static_cast<int>(t.resets.size())) + ", " +
           str(t.action) + ", " + str(t.trigger == TriggerKind::None ? -1 : t.event) + ", " +
           stringLiteral(t.decl ? t.decl->name.text : std::string("?")) + "},\n";
  }
  if (def.transitions.empty())
    out += "    {-1, -1, robochart::Trigger::None, false, false, false, 0, 0, -1, -1, \"\"},\n";
  out += "};\n";
  auto intArray = [&](const std::string& name, const std::vector<int>& values) {
    out += "inline constexpr int " + name + "[] = {";
    if (values.empty()) out += "-1";
    for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + str(values[i]);
    out += "};\n";
  };
  intArray("kOutgoing_" + cls, outgoing);
  intArray("kResets_" + cls, resets);
  out += "inline constexpr robochart::InstrInfo kCode_" + cls + "[] = {\n";
  for (const Instr& in : def.code)
    out += "    {" + std::string(opName(in.op)) + ", " + str(in.target) + ", " + str(in.slot) + ", " +
           str(in.op == OpCode::Output || in.op == OpCode::Input ? in.event : -1) + "},\n";
  if (def.code.empty()) out += "    {robochart::Op::End, 0, 0, -1},\n";
  out += "};\n";
  intArray("kEventSync_" + cls, sync);
  out += "inline constexpr const char* kClockNames_" + cls + "[] = {";
  if (def.clocks.empty()) out += "nullptr";
  for (std::size_t i = 0; i < def.clocks.size(); ++i) out += (i ? ", " : "") + stringLiteral(def.clocks[i]->name.text);
  out += "};\n";
  out += "inline constexpr bool kClockRequired_" + cls + "[] = {";
  if (def.clocks.empty()) out += "false";
  for (std::size_t i = 0; i < def.clocks.size(); ++i)
    out += std::string(i ? ", " : "") + (i < def.clockRequired.size() && def.clockRequired[i] ? "true" : "false");
  out += "};\n";
  const bool hasWait = std::any_of(def.code.begin(), def.code.end(), [](const semantics::Instr& in) { return in.op == semantics::OpCode::Wait; });
  out += "inline constexpr robochart::DefInfo kInfo_" + cls + " = {\n    " + stringLiteral(def.name) + ", " +
         (def.isOperation ? "true" : "false") + ", kNodes_" + cls + ", kOutgoing_" + cls + ", kTransitions_" +
         cls + ", kResets_" + cls + ", kCode_" + cls + ",\n    " + str(def.topInitial) + ", " +
         str(def.maxDepth) + ", " + str(static_cast<int>(def.clocks.size())) + ", " + str(def.deadlineSlots) +
         ", " + (def.hasDuring ? "true" : "false") + ", " + (def.usesSinceEntry ? "true" : "false") + ", " +
         std::to_string(def.clockCap) + ", kClockNames_" + cls + ", kClockRequired_" + cls + ", kEventSync_" + cls + ", " +
         (hasWait ? "true" : "false") + "};\n\n";
}

}  // namespace rc::codegen
