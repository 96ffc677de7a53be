// Read-only questions the well-formedness rules ask about the resolved Model: what an element
// has through its interfaces, which machines and operations a controller holds, where events
// are input or output, and walks over statements and expressions.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "sema/model.h"

namespace rc::sema::rules {

// Reports diagnostics once: the same rule can be reached twice for one place (a machine used
// by two controllers); the second report is dropped.
class Reporter {
 public:
  explicit Reporter(DiagnosticEngine& diags) : diags_(diags) {}
  // Null when this exact diagnostic was already reported.
  Diagnostic* error(const std::string& code, SourceRange range, const std::string& message);
  Diagnostic* warning(const std::string& code, SourceRange range, const std::string& message);

 private:
  Diagnostic* add(Severity s, const std::string& code, SourceRange range, const std::string& message);
  DiagnosticEngine& diags_;
  std::set<std::tuple<std::string, FileId, uint32_t, uint32_t, std::string>> seen_;
};

// Adds a note when `d` is not null (a dropped duplicate).
void note(Diagnostic* d, SourceRange range, const std::string& message);

// The user's files (the standard packages carry nothing these rules check).
std::vector<const ast::File*> userFiles(const Model& model);

// A reference (sref/cref/rref/opref) stands for what it names; anything else for itself.
// Null when a reference did not resolve.
const ast::Decl* deref(const Model& model, const ast::Decl* d);

// The interfaces a container names with the given mode, resolved (unresolved ones skipped),
// each with the InterfaceRef item that names it.
struct UsedInterface {
  const ast::InterfaceRef* ref;
  const ast::InterfaceDecl* decl;
};
std::vector<UsedInterface> interfacesOf(const Model& model, const ast::ContainerDecl& c,
                                        std::initializer_list<ast::InterfaceMode> modes);
std::vector<UsedInterface> allInterfacesOf(const Model& model, const ast::ContainerDecl& c);

// Direct members of a container of one kind (variables flattened out of their VarLists).
std::vector<const ast::VarDecl*> ownVariables(const ast::ContainerDecl& c);
std::vector<const ast::EventDecl*> ownEvents(const ast::ContainerDecl& c);
std::vector<const ast::ClockDecl*> ownClocks(const ast::ContainerDecl& c);
std::vector<const ast::OpSigDecl*> ownOpSigs(const ast::ContainerDecl& c);

// Own members plus those of the interfaces named with the given modes.
std::vector<const ast::VarDecl*> variablesOf(const Model& model, const ast::ContainerDecl& c,
                                             std::initializer_list<ast::InterfaceMode> modes);
std::vector<const ast::EventDecl*> eventsOf(const Model& model, const ast::ContainerDecl& c);
std::vector<const ast::ClockDecl*> clocksOf(const Model& model, const ast::ContainerDecl& c);
// Only the members of the interfaces named with the given modes (no own members).
std::vector<const ast::VarDecl*> interfaceVariables(const Model& model, const ast::ContainerDecl& c,
                                                    std::initializer_list<ast::InterfaceMode> modes);
std::vector<const ast::OpSigDecl*> interfaceOpSigs(const Model& model, const ast::ContainerDecl& c,
                                                   std::initializer_list<ast::InterfaceMode> modes);
std::vector<const ast::ClockDecl*> interfaceClocks(const Model& model, const ast::ContainerDecl& c,
                                                   std::initializer_list<ast::InterfaceMode> modes);

bool hasEvents(const ast::InterfaceDecl& i);
bool hasOpSigs(const ast::InterfaceDecl& i);
bool hasClocks(const ast::InterfaceDecl& i);

// The machines of a controller (inline stms and resolved srefs), each with the item that
// names it inside the controller (the stm itself or the sref).
struct Member {
  const ast::Decl* item;  // as written in the controller (stm, sref, operation, opref)
  const ast::ContainerDecl* def;
};
std::vector<Member> machinesOf(const Model& model, const ast::ControllerDecl& c);
// The operation definitions of a controller (inline operations and resolved oprefs).
std::vector<Member> operationsOf(const Model& model, const ast::ControllerDecl& c);

// The operation definition a call means in the context of a controller: the callee itself when
// it resolved to an operation definition, else the controller's operation of that name. Null
// when there is none (C4 reports that) or the callee did not resolve.
const ast::OperationDecl* calledOperation(const Model& model, const ast::QualifiedName& callee,
                                          const ast::ControllerDecl* controller);

// The name a controller knows an operation definition by: matches either the definition's name
// or the name of the opref that instantiates it.
bool memberHasName(const Member& m, const std::string& name);

// Node classification.
bool isNode(const ast::Item& i);
bool isInitial(const ast::Item* i);
bool isFinal(const ast::Item* i);
bool isJunction(const ast::Item* i);        // plain junction
bool isProbabilistic(const ast::Item* i);
bool isState(const ast::Item* i);           // `state` (not final)
std::vector<const ast::Decl*> nodesOf(const ast::ContainerDecl& c);
std::vector<const ast::TransitionDecl*> transitionsOf(const ast::ContainerDecl& c);

// Every node container (stm, operation, state) inside `c`, `c` included, outermost first.
void forEachNodeContainer(const ast::ContainerDecl& c,
                          const std::function<void(const ast::ContainerDecl&)>& fn);

// Every statement (recursively) of every action in a machine: state actions and transition
// actions, in nested states too. `fn` gets the statement.
void forEachStmt(const ast::Stmt& s, const std::function<void(const ast::Stmt&)>& fn);
void forEachActionStmt(const ast::ContainerDecl& machine,
                       const std::function<void(const ast::Stmt&)>& fn);

// Every expression below `e` (itself included), with its parent expression (null at the top).
void forEachExpr(const ast::Expr& e, const ast::Expr* parent,
                 const std::function<void(const ast::Expr&, const ast::Expr*)>& fn);
// The expressions directly held by one statement (not those of its sub-statements).
void forEachStmtExpr(const ast::Stmt& s, const std::function<void(const ast::Expr&)>& fn);

// How a machine (with the operations it calls, in a controller) communicates on an event name.
enum class Direction { Input, Output };
struct CommUse {
  bool found = false;
  const ast::OperationDecl* via = nullptr;  // set when it happens inside a called operation
  SourceRange where;
};
CommUse findCommunication(const Model& model, const ast::ContainerDecl& machine,
                          const ast::ControllerDecl* controller, const std::string& event,
                          Direction dir);

// Display names.
std::string nameOf(const ast::Decl* d);
std::string typeName(const Type* t);
// Are two declared types acceptable for one another (compatible in either direction, or
// unknown)? Used when a name is matched against a requirement: an unknown type never causes
// an error (resolution reported it).
bool typesMatch(const Type* required, const Type* offered);

}  // namespace rc::sema::rules
