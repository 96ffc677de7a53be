// Kind tests behind ast::isa<T> / ast::as<T>. Included at the end of ast.h only.
#pragma once

namespace rc::ast {

#define RC_AST_ISA(T, COND) \
  template <> inline bool isa<T>(const Item& i) { ItemKind k = i.kind; (void)k; return COND; }

RC_AST_ISA(Import, k == ItemKind::Import)
RC_AST_ISA(DiagramHeader, k == ItemKind::Diagram)
RC_AST_ISA(GivenType, k == ItemKind::GivenType)
RC_AST_ISA(FieldDecl, k == ItemKind::Field)
RC_AST_ISA(RecordDecl, k == ItemKind::Record)
RC_AST_ISA(EnumLiteralDecl, k == ItemKind::EnumLiteral)
RC_AST_ISA(EnumDecl, k == ItemKind::Enumeration)
RC_AST_ISA(VarDecl, k == ItemKind::Var)
RC_AST_ISA(VarList, k == ItemKind::VarList)
RC_AST_ISA(ParamDecl, k == ItemKind::Param)
RC_AST_ISA(EventDecl, k == ItemKind::Event)
RC_AST_ISA(ClockDecl, k == ItemKind::Clock)
RC_AST_ISA(OpSigDecl, k == ItemKind::OpSig)
RC_AST_ISA(InterfaceRef, k == ItemKind::InterfaceRef)
RC_AST_ISA(ReferenceDecl, k == ItemKind::Reference)
RC_AST_ISA(ConnectionDecl, k == ItemKind::Connection)
RC_AST_ISA(InterfaceDecl, k == ItemKind::Interface)
RC_AST_ISA(RoboticPlatformDecl, k == ItemKind::RoboticPlatform)
RC_AST_ISA(ControllerDecl, k == ItemKind::Controller)
RC_AST_ISA(StateMachineDecl, k == ItemKind::StateMachine)
RC_AST_ISA(ModuleDecl, k == ItemKind::Module)
RC_AST_ISA(OperationDecl, k == ItemKind::Operation)
RC_AST_ISA(StateDecl, k == ItemKind::State)
RC_AST_ISA(NodeDecl, k == ItemKind::Initial || k == ItemKind::Junction || k == ItemKind::Final ||
                         k == ItemKind::Probabilistic)
RC_AST_ISA(TransitionDecl, k == ItemKind::Transition)
RC_AST_ISA(StateAction, k == ItemKind::StateAction)
RC_AST_ISA(ConditionItem, k == ItemKind::Condition)
RC_AST_ISA(TerminatesItem, k == ItemKind::Terminates)
RC_AST_ISA(FunctionDecl, k == ItemKind::Function)
RC_AST_ISA(AssertionDecl, k == ItemKind::Assertion)
RC_AST_ISA(CspBlock, k == ItemKind::CspBlock)
RC_AST_ISA(InstantiateItem, k == ItemKind::Instantiate)
RC_AST_ISA(ProbabilisticItem, k == ItemKind::ProbabilisticProperty)
RC_AST_ISA(ContainerDecl, k == ItemKind::Interface || k == ItemKind::RoboticPlatform ||
                              k == ItemKind::Controller || k == ItemKind::StateMachine ||
                              k == ItemKind::Module || k == ItemKind::Operation || k == ItemKind::State)
RC_AST_ISA(Decl, k != ItemKind::Import && k != ItemKind::VarList && k != ItemKind::InterfaceRef &&
                     k != ItemKind::StateAction && k != ItemKind::Condition &&
                     k != ItemKind::Terminates && k != ItemKind::Instantiate &&
                     k != ItemKind::ProbabilisticProperty)

#undef RC_AST_ISA

}  // namespace rc::ast
