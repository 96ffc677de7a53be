#pragma once
// Evaluator of CSPM declarations and expressions (no processes yet). Errors are diagnostics with
// code "CSPEVAL" and the range of the offending expression; nothing is thrown to callers.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csp/ast.h"
#include "csp/value.h"
#include "syntax/diagnostics.h"

namespace rc::csp {

// A scope of `let` bindings or function parameters. Functions defined in a scope are kept as
// their clauses (not as values) so that a recursive local function does not own its own frame.
struct Frame {
  std::map<std::string, Value, std::less<>> vars;
  std::map<std::string, std::vector<const Decl*>, std::less<>> funcs;
  std::shared_ptr<const Frame> parent;
};

struct Function {
  std::string name;                  // for messages
  std::vector<const Decl*> clauses;  // a user function: one Decl per clause, tried in order
  const Expr* lambda = nullptr;      // a lambda: kids = params..., body
  std::string builtin;               // a built-in function (union, member, card, ...)
  std::shared_ptr<const Frame> env;  // captured scope; null means the global scope
};

class Evaluator {
 public:
  explicit Evaluator(DiagnosticEngine& diags);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  // Adds the declarations of `script`, which must outlive the evaluator. A name defined again
  // replaces the earlier definition (later sources override earlier ones, decisions.md §4); the
  // clauses of one function within one script are grouped. The bounded helpers Plus, Minus,
  // Mult, Div, Modulus and Neg are predefined as instantiations.csp defines them.
  void load(const Script& script);

  // Gives `name` a value from outside CSP (a model type or constant the file uses without
  // defining it). Like any definition, a later load of the same name replaces it.
  void define(std::string name, Value value);

  bool defines(std::string_view name) const;
  // The value of a global constant, nametype, datatype or function; nullopt after a diagnostic.
  std::optional<Value> value(std::string_view name, SourceRange use = {});
  // Evaluates an expression in the global scope.
  std::optional<Value> evaluate(const Expr& e);
  // Applies a global function to values.
  std::optional<Value> call(std::string_view function, std::vector<Value> args, SourceRange use = {});

  // Evaluates an expression in a local scope (bindings of a process's parameters and inputs).
  std::optional<Value> evaluate(const Expr& e, const std::shared_ptr<const Frame>& env);

  // Hooks of the process layer (process_system.h), which knows channels outside the scripts and
  // the alphabet. `names` is asked for a name defined nowhere else (before "not defined" is
  // reported); `eventSets` turns the evaluated members of `{| ... |}` into the set of events.
  // A hook returning nullopt with an empty message means "not mine"; a message is reported.
  using NameHook = std::function<std::optional<Value>(std::string_view name)>;
  using EventSetHook = std::function<std::optional<Value>(const std::vector<Value>& members, std::string* error)>;
  void setHooks(NameHook names, EventSetHook eventSets);
  // `events` turns a dotted value that is a complete event of a channel (`c.in.3`) into the
  // event's canonical form, the one `{| c |}` and the model's alphabets hold, so sets, `member`
  // and `==` treat both spellings of one event alike. It returns nullopt for other values.
  using EventHook = std::function<std::optional<Value>(const Value& dot)>;
  void setEventHook(EventHook events);

  // Nesting depth of evaluation beyond which evaluation stops with a diagnostic.
  void setDepthLimit(size_t limit) { depthLimit_ = limit; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  size_t depthLimit_ = 3000;
};

}  // namespace rc::csp
