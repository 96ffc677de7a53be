#include "verify/machine_parts.h"

#include <fmt/format.h>

#include "semantics/members.h"

namespace rc::verify {
namespace {

constexpr std::string_view kInitialSuffix = "__initial";

// Every state at any depth, with the path of the states that enclose it.
void collectStates(const ast::ContainerDecl& c, const std::string& scope, std::vector<MachineParts::ClockId>& out) {
  for (const auto& item : c.items) {
    if (item->kind != ast::ItemKind::State) continue;
    const auto& s = static_cast<const ast::StateDecl&>(*item);
    out.push_back({scope, s.name.text, true});
    collectStates(s, scope.empty() ? s.name.text : scope + "::" + s.name.text, out);
  }
}

std::string channelName(const MachineParts& parts, const std::string& scope, std::string_view base) {
  std::string out = parts.element + "::";
  if (!scope.empty()) out += scope + "::";
  out += base;
  return out;
}

}  // namespace

bool machinePartsOf(const sema::Model& model, const ast::Decl* element, std::string roboToolName,
                    std::size_t constants, MachineParts& out) {
  const ast::Decl* target = semantics::dereference(model, element);
  if (!target || target->kind != ast::ItemKind::StateMachine) return false;
  const auto& machine = static_cast<const ast::ContainerDecl&>(*target);
  out = MachineParts{};
  out.element = std::move(roboToolName);
  out.constants = constants;
  semantics::Members m = semantics::membersOf(model, machine);
  for (const auto* v : m.localVars) out.variables.push_back({v, false});
  for (const auto* v : m.requiredVars) out.variables.push_back({v, true});
  for (const auto* k : m.clocks) out.clocks.push_back({"", k->name.text, false});
  collectStates(machine, "", out.clocks);
  return true;
}

const MachineParts::Variable* memoryChannel(const MachineParts& parts, std::string_view channel, std::string* kind) {
  const std::string prefix = parts.element + "::";
  if (!channel.starts_with(prefix)) return nullptr;
  std::string_view rest = channel.substr(prefix.size());
  for (const auto& v : parts.variables) {
    const std::string& x = v.decl->name.text;
    for (std::string_view k : {"get", "set", "set_EXT"}) {
      if (k == "set_EXT" && !v.shared) continue;
      if (rest.size() == k.size() + 1 + x.size() && rest.starts_with(k) && rest[k.size()] == '_' &&
          rest.substr(k.size() + 1) == x) {
        if (kind) *kind = std::string(k);
        return &v;
      }
    }
  }
  return nullptr;
}

const MachineParts::ClockId* clockChannel(const MachineParts& parts, std::string_view channel) {
  for (const auto& c : parts.clocks)
    if (channelName(parts, c.scope, "get_CLID_" + c.name) == channel) return &c;
  return nullptr;
}

std::string initialValueName(const MachineParts& parts, const ast::VarDecl& x) {
  return parts.element + "::" + x.name.text + std::string(kInitialSuffix);
}

bool isInitialValueName(std::string_view name) { return name.ends_with(kInitialSuffix); }

std::string partDefinitions(const std::vector<MachineParts>& machines, bool timed) {
  std::string out;
  // Memory cells and memories are timed processes in RoboTool's timed CSP (they let time pass
  // while waiting), untimed ones in its untimed CSP.
  if (timed) out += "Timed(OneStep) {\n";
  for (const MachineParts& p : machines) {
    const std::string e = p.element + "::";
    // A cell offers its value, takes a new one (from the machine, or for a shared variable from
    // the other machines' writes, `set_EXT_x`), and ends with the machine.
    for (const auto& v : p.variables) {
      const std::string& x = v.decl->name.text;
      out += fmt::format("{0}Memory_{1}(v__) = {0}get_{1}!v__ -> {0}Memory_{1}(v__) [] {0}set_{1}?y__ -> {0}Memory_{1}(y__)",
                         e, x);
      if (v.shared) out += fmt::format(" [] {0}set_EXT_{1}?y__ -> {0}Memory_{1}(y__)", e, x);
      out += fmt::format(" [] {0}terminate -> SKIP\n", e);
    }
    // The memory: every cell, from its type's default, joined on terminate.
    std::string params = "id__";
    for (std::size_t k = 0; k < p.constants; ++k) params += fmt::format(", k{}__", k + 1);
    std::string body;
    for (const auto& v : p.variables) {
      std::string cell = fmt::format("{}Memory_{}({})", e, v.decl->name.text, initialValueName(p, *v.decl));
      body = body.empty() ? cell : cell + fmt::format(" [| {{ {}terminate }} |] ({})", e, body);
    }
    if (body.empty()) body = e + "terminate -> SKIP";
    out += fmt::format("{}varMemory({}) = {}\n", e, params, body);
    // The sets RoboTool synchronises and hides them on: the local variables' channels, and the
    // shared variables' external writes.
    std::string local, shared;
    for (const auto& v : p.variables) {
      const std::string& x = v.decl->name.text;
      if (!v.shared) local += fmt::format("{}{}get_{}, {}set_{}", local.empty() ? "" : ", ", e, x, e, x);
      else shared += fmt::format("{}{}set_EXT_{}", shared.empty() ? "" : ", ", e, x);
    }
    out += fmt::format("{}getsetLocalChannels = {{| {} |}}\n", e, local);
    out += fmt::format("{}shared_variable_events = {{| {} |}}\n", e, shared);
    // A state's clock restarts when the state is entered, counts tocks (saturating at the
    // clock type's bound), and is read by get_CLID_S.
    if (timed) {
      // Every state clock from 0, joined on terminate, and the events they share with the body.
      std::string clocks, sync;
      for (const auto& c : p.clocks) {
        if (!c.state) continue;
        const std::string scope = c.scope.empty() ? e : e + c.scope + "::";
        const std::string one = fmt::format("{}Clock_CLID_{}(id__, 0)", scope, c.name);
        clocks = clocks.empty() ? one : one + fmt::format(" [| {{ {}terminate }} |] ({})", e, clocks);
        sync += fmt::format("{}{}get_CLID_{}, {}{}::entered", sync.empty() ? "" : ", ", scope, c.name, scope, c.name);
      }
      if (clocks.empty()) clocks = e + "terminate -> SKIP";
      out += fmt::format("{}StateClocks(id__) = {}\n", e, clocks);
      out += fmt::format("{}stateClockSync = {{| {} |}}\n", e, sync);
    }
    if (timed)
      for (const auto& c : p.clocks) {
        if (!c.state) continue;
        const std::string scope = c.scope.empty() ? e : e + c.scope + "::";
        const std::string clock = scope + "Clock_CLID_" + c.name;
        out += fmt::format(
            "{0}(id__, x__) = TimeOut_1({1}{2}::entered -> {0}(id__, 0) [] {1}get_CLID_{2}!x__ -> {0}(id__, x__) [] "
            "{3}terminate -> SKIP, {0}(id__, clock_type_plus(x__, 1, core_clock_type)))\n",
            clock, scope, c.name, e);
      }
  }
  if (timed) out += "}\n";
  return out;
}

}  // namespace rc::verify
