// A state machine or operation definition compiled for execution: its nodes as a tree of
// indices, its transitions, its actions as short instruction lists, and the slots of its
// variables, clocks and events. Built once per system from the resolved AST; the step rules
// (machine_step.cpp) only read it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sema/model.h"
#include "semantics/value.h"

namespace rc::semantics {

inline constexpr int kNone = -1;

enum class NodeKind : std::uint8_t { Initial, Junction, State, Final };

struct Node {
  const ast::Decl* decl = nullptr;
  NodeKind kind = NodeKind::State;
  int parent = kNone;            // enclosing composite state, kNone at the top
  int depth = 0;                 // 0 for top-level nodes
  int initial = kNone;           // a composite's initial node
  std::vector<int> children;
  std::vector<int> outgoing;     // transitions leaving this node
  int entry = kNone, during = kNone, exit = kNone;  // code block starts
  std::string path;              // "s0::s1" for messages
};

enum class TriggerKind : std::uint8_t { None, Plain, Input, Output, Sync };

struct Transition {
  const ast::TransitionDecl* decl = nullptr;
  int source = kNone, target = kNone;
  TriggerKind trigger = TriggerKind::None;
  int event = kNone;                         // machine event index
  const ast::QualifiedName* inputVar = nullptr;  // Input: the variable receiving the value
  const ast::Expr* value = nullptr;          // Output/Sync: the value
  const ast::Expr* condition = nullptr;      // null: true
  bool conditionElse = false;
  bool clockCondition = false;               // condition mentions since/sinceEntry
  // The condition reads the trigger's input variable (`receive?x` with `x[1] == id`): it is a
  // predicate on the received value — only values that satisfy it are accepted (RoboTool's
  // `e?x:{x | x <- T, cond}`; the corpus test AlphaAlgorithm b1 depends on it).
  bool conditionReadsInput = false;
  std::vector<int> resets;                   // clock indices
  const ast::Expr* deadline = nullptr;
  int enabledSlot = kNone;                   // with a deadline: its Frame::enabledClocks entry
  int action = kNone;                        // code block start
};

enum class OpCode : std::uint8_t {
  Assign,        // lhs = expr
  Output,        // event out (expr may be null: untyped)
  Input,         // event in, store into inputVar (may be null)
  CallUndefined, // visible call event: callEvent index, args
  CallDefined,   // run operation `operation` with args
  Wait,          // wait(expr): timed, a number or a set of durations
  Reset,         // #clock
  JumpIfFalse,   // if !expr goto target
  Jump,          // goto target
  DeadlineBegin, // deadline slot `slot` := expr
  DeadlineEnd,   // deadline slot `slot` done
  End,           // end of a code block
};

struct Instr {
  OpCode op = OpCode::End;
  const ast::Expr* expr = nullptr;
  const ast::LValue* lhs = nullptr;
  const ast::QualifiedName* inputVar = nullptr;
  int event = kNone;        // machine event (Output/Input) or call event (CallUndefined)
  int operation = kNone;    // CallDefined: index into System's operation defs
  std::vector<const ast::Expr*> args;
  int target = 0;           // jump target
  int slot = 0;             // clock / deadline slot
  SourceRange range;
};

// An event as the machine sees it (declared in it or in an interface it uses).
struct MachineEvent {
  const ast::EventDecl* decl = nullptr;
  std::string name;
  const sema::Type* type = nullptr;  // null: untyped
};

// A call of an operation that no one in scope defines: a visible `nameCall.args` event.
struct CallEvent {
  std::string name;  // "opCall"
  std::vector<const sema::Type*> params;
  const ast::Decl* signature = nullptr;
};

struct MachineDef {
  const ast::ContainerDecl* decl = nullptr;  // StateMachineDecl or OperationDecl
  bool isOperation = false;
  std::string name;                          // RoboTool name of the element
  std::vector<Node> nodes;
  int topInitial = kNone;
  std::vector<int> topNodes;
  std::vector<Transition> transitions;
  std::vector<Instr> code;
  std::vector<MachineEvent> events;
  std::map<const ast::Decl*, int> eventIndex;        // EventDecl → index
  std::vector<const ast::VarDecl*> variables;        // local (per frame) variables
  std::map<const ast::Decl*, int> variableIndex;
  std::vector<const sema::Type*> variableTypes;
  std::vector<const sema::Type*> paramTypes;
  std::vector<const ast::VarDecl*> sharedVariables;  // `requires`d: stored once per system
  std::vector<const ast::ParamDecl*> params;         // operations
  std::map<const ast::Decl*, int> paramIndex;
  std::vector<const ast::ClockDecl*> clocks;
  std::map<const ast::Decl*, int> clockIndex;
  // Per clock: required through an interface — in an operation it is the caller's clock.
  std::vector<bool> clockRequired;
  std::map<const ast::Decl*, int> nodeIndex;
  std::vector<CallEvent> calls;                      // undefined operations it calls
  std::vector<CallEvent> uncalledRequired;           // undefined required operations it never calls
  std::map<const ast::Decl*, int> callIndex;
  int maxDepth = 1;            // number of node levels
  int deadlineSlots = 0;       // statement-deadline nesting
  int enabledSlots = 0;        // transitions with a deadline (Frame::enabledClocks)
  bool hasDuring = false;
  bool usesSinceEntry = false; // sinceEntry or transition deadlines: per-level entry counters
  std::int64_t clockCap = 11;  // clocks saturate here (largest compared constant + 1)
};

}  // namespace rc::semantics
