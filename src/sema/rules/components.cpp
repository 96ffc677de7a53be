// Section D: interfaces, platforms, controllers, machines, operations (I1, I2, RP1–RP3, C1–C4,
// C8–C11, STM1, STM6, STM7, O1, Assign). The call-related rules are in calls.cpp.
#include <map>

#include "sema/rules/rules.h"

namespace rc::sema::rules {

using namespace ast;

namespace {

std::string describe(const ContainerDecl& c) {
  return std::string(kindName(c.kind)) + " " + c.name.text;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// I2: events and operations never share an interface.
void checkInterface(const InterfaceDecl& i, Reporter& report) {
  if (hasEvents(i) && hasOpSigs(i))
    report.error("I2", i.name.range,
                 "Aside from variables, an interface should have either events or operations, "
                 "but interface " + i.name.text + " has both");
}

// I1, I2 (uses), and the per-element bans on providing/requiring (RP1, RP2, C2, C10, C11,
// STM1, STM7, O1).
void checkInterfaceRefs(const Model& model, const ContainerDecl& c, Reporter& report) {
  bool platform = c.kind == ItemKind::RoboticPlatform;
  for (const auto& u : allInterfacesOf(model, c)) {
    const std::string who = c.name.text, iface = u.decl->name.text;
    SourceRange at = u.ref->range;
    switch (u.ref->mode) {
      case InterfaceMode::Requires:
        if (platform) {
          report.error("RP1", at, "robotic platform " + who + " cannot require interfaces (it requires " + iface + ")");
          break;
        }
        if (hasEvents(*u.decl))
          report.error("I1", at, who + " cannot require interface " + iface + " because it contains events");
        if (hasClocks(*u.decl)) {
          if (c.kind == ItemKind::Controller)
            report.error("C11", at, "controller " + who + " cannot require interface " + iface + " because it contains clocks");
          else if (c.kind == ItemKind::StateMachine)
            report.error("STM7", at, "state machine " + who + " cannot require interface " + iface +
                                         " because it contains clocks (declare the clocks locally or use the interface)");
        }
        break;
      case InterfaceMode::Provides:
        if (c.kind == ItemKind::Controller)
          report.error("C2", at, "controller " + who + " cannot provide interfaces (it provides " + iface + ")");
        else if (c.kind == ItemKind::StateMachine)
          report.error("STM1", at, "state machine " + who + " cannot provide interfaces (it provides " + iface + ")");
        else if (c.kind == ItemKind::Operation)
          report.error("O1", at, "operation " + who + " cannot provide interfaces (it provides " + iface + ")");
        else if (platform) {
          if (hasEvents(*u.decl))
            report.error("I1", at, who + " cannot provide interface " + iface + " because it contains events");
          if (hasClocks(*u.decl))
            report.error("I1", at, who + " cannot provide interface " + iface + " because it contains clocks");
        }
        break;
      case InterfaceMode::Uses:
        if (hasOpSigs(*u.decl))
          report.error("I2", at, who + " cannot define interface " + iface +
                                     " because it contains operations (operations are required or provided)");
        if (hasClocks(*u.decl)) {
          if (platform)
            report.error("RP2", at, "robotic platform " + who + " cannot use interface " + iface + " because it contains clocks");
          else if (c.kind == ItemKind::Controller)
            report.error("C10", at, "controller " + who + " cannot use interface " + iface + " because it contains clocks");
        }
        break;
    }
  }
}

// RP3, C9 and STM6: members an element cannot declare itself.
void checkOwnMembers(const ContainerDecl& c, Reporter& report) {
  for (const auto* k : ownClocks(c)) {
    if (c.kind == ItemKind::RoboticPlatform)
      report.error("RP3", k->range, "robotic platform " + c.name.text + " cannot declare clocks");
    else if (c.kind == ItemKind::Controller)
      report.error("C9", k->range, "controller " + c.name.text + " cannot declare clocks");
  }
  if (c.kind == ItemKind::StateMachine)
    for (const auto* o : ownOpSigs(c))
      report.error("STM6", o->range,
                   "state machine " + c.name.text + " cannot declare operation signature " +
                       o->name.text + " (require an interface that declares it)");
}

const VarDecl* findVariable(const std::vector<const VarDecl*>& vars, const VarDecl& wanted,
                            const Model& model) {
  for (const auto* v : vars)
    if (v->name.text == wanted.name.text && typesMatch(model.typeOf(wanted), model.typeOf(*v)))
      return v;
  return nullptr;
}

// The variables a controller can hand to its machines: its own and those of the interfaces it
// requires or uses.
std::vector<const VarDecl*> controllerVariables(const Model& model, const ControllerDecl& c) {
  return variablesOf(model, c, {InterfaceMode::Requires, InterfaceMode::Uses});
}

// Operation names a controller offers: its definitions (by definition and instance name) and
// the signatures it requires.
bool controllerHasOperation(const Model& model, const ControllerDecl& c, const std::string& name) {
  for (const auto& m : operationsOf(model, c))
    if (memberHasName(m, name)) return true;
  for (const auto* o : interfaceOpSigs(model, c, {InterfaceMode::Requires}))
    if (o->name.text == name) return true;
  return false;
}

void checkController(const Model& model, const ControllerDecl& c, Reporter& report) {
  // C1: at least one machine (counted as written; an unresolved sref still counts).
  bool anyMachine = false;
  for (const auto& item : c.items) {
    const auto* r = as<ReferenceDecl>(item.get());
    if (isa<StateMachineDecl>(*item) || (r && r->refKind == RefKind::Sref)) anyMachine = true;
  }
  if (!anyMachine)
    report.error("C1", c.name.range, "controller " + c.name.text + " must have at least one state machine");

  // C3 and C4 for each machine.
  std::vector<const VarDecl*> supplied = controllerVariables(model, c);
  for (const auto& m : machinesOf(model, c)) {
    std::vector<std::string> missing;
    for (const auto* v : interfaceVariables(model, *m.def, {InterfaceMode::Requires}))
      if (!findVariable(supplied, *v, model)) missing.push_back(v->name.text);
    if (!missing.empty())
      report.error("C3", m.item->name.range,
                   c.name.text + " does not provide all variables required by " + m.def->name.text +
                       " (missing variables: " + joinNames(missing) +
                       "); declare them in the controller or in an interface it requires or uses");
    std::vector<std::string> missingOps;
    for (const auto* o : interfaceOpSigs(model, *m.def, {InterfaceMode::Requires}))
      if (!controllerHasOperation(model, c, o->name.text)) missingOps.push_back(o->name.text);
    if (!missingOps.empty())
      report.error("C4", m.item->name.range,
                   c.name.text + " does not provide all operations required by " + m.def->name.text +
                       " (missing operations: " + joinNames(missingOps) +
                       "); define them in the controller or require them");
  }

  // C4 for the controller's own operation definitions, and C8.
  std::map<const ContainerDecl*, const Decl*> seen;
  for (const auto& op : operationsOf(model, c)) {
    for (const auto* o : interfaceOpSigs(model, *op.def, {InterfaceMode::Requires}))
      if (!controllerHasOperation(model, c, o->name.text))
        report.error("C4", op.item->name.range,
                     "'" + op.def->name.text + "' requires operation '" + o->name.text +
                         "' but controller " + c.name.text + " does not define or require it");
    auto [it, inserted] = seen.emplace(op.def, op.item);
    if (!inserted) {
      Diagnostic* d = report.error("C8", op.item->name.range,
                                   "controller " + c.name.text + " already has a reference to operation " +
                                       op.def->name.text);
      note(d, it->second->name.range, "the other reference is here");
    }
  }
}

// Assign: parameters are read-only.
void checkAssignments(const Model& model, const ContainerDecl& machine, Reporter& report) {
  forEachActionStmt(machine, [&](const Stmt& s) {
    if (s.kind != StmtKind::Assign) return;
    if (const auto* p = as<ParamDecl>(model.target(s.lhs.base))) {
      Diagnostic* d = report.error("Assign", s.lhs.range,
                                   "It is not possible to assign to a parameter ('" + p->name.text +
                                       "' is a parameter of " + describe(machine) + ")");
      note(d, p->name.range, "parameter " + p->name.text + " is declared here");
    }
  });
}

}  // namespace

void checkComponents(const Model& model, Reporter& report) {
  forEachElement(model, [&](const ContainerDecl& c) {
    if (const auto* i = as<InterfaceDecl>(&c)) {
      checkInterface(*i, report);
      return;
    }
    checkInterfaceRefs(model, c, report);
    checkOwnMembers(c, report);
    if (const auto* ctrl = as<ControllerDecl>(&c)) checkController(model, *ctrl, report);
    if (c.kind == ItemKind::StateMachine || c.kind == ItemKind::Operation)
      checkAssignments(model, c, report);
  });
}

}  // namespace rc::sema::rules
