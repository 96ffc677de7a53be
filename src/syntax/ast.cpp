#include "syntax/ast.h"

namespace rc::ast {

std::string QualifiedName::str() const {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i) s += "::";
    s += parts[i].text;
  }
  return s;
}

const char* kindName(ItemKind k) {
  switch (k) {
    case ItemKind::Import: return "import";
    case ItemKind::Diagram: return "diagram header";
    case ItemKind::GivenType: return "type";
    case ItemKind::Record: return "record";
    case ItemKind::Enumeration: return "enumeration";
    case ItemKind::Interface: return "interface";
    case ItemKind::RoboticPlatform: return "robotic platform";
    case ItemKind::Controller: return "controller";
    case ItemKind::StateMachine: return "state machine";
    case ItemKind::Operation: return "operation";
    case ItemKind::Function: return "function";
    case ItemKind::Module: return "module";
    case ItemKind::VarList: return "variable list";
    case ItemKind::Var: return "variable";
    case ItemKind::Field: return "field";
    case ItemKind::EnumLiteral: return "enumeration literal";
    case ItemKind::Param: return "parameter";
    case ItemKind::Event: return "event";
    case ItemKind::Clock: return "clock";
    case ItemKind::OpSig: return "operation signature";
    case ItemKind::InterfaceRef: return "interface reference";
    case ItemKind::Reference: return "reference";
    case ItemKind::Connection: return "connection";
    case ItemKind::State: return "state";
    case ItemKind::Initial: return "initial junction";
    case ItemKind::Junction: return "junction";
    case ItemKind::Final: return "final state";
    case ItemKind::Probabilistic: return "probabilistic junction";
    case ItemKind::Transition: return "transition";
    case ItemKind::StateAction: return "state action";
    case ItemKind::Condition: return "condition";
    case ItemKind::Terminates: return "terminates flag";
    case ItemKind::Assertion: return "assertion";
    case ItemKind::CspBlock: return "csp block";
    case ItemKind::Instantiate: return "instantiation";
    case ItemKind::ProbabilisticProperty: return "probabilistic property";
  }
  return "item";
}

}  // namespace rc::ast
