// One class per (machine instance, definition) pair: the definition's static tables for the
// runtime (robochart/machine.h) and the hooks — guards, assignments, communications — as
// switches over transition and instruction indices. Bindings of events are resolved here, per
// instance, so a communication is one direct access to a channel.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

#include "codegen/cpp_expr.h"
#include "codegen/cpp_names.h"
#include "codegen/cpp_types.h"
#include "codegen/machine_tables.h"
#include "codegen/module_plan.h"

namespace rc::codegen {

using namespace semantics;

namespace {

std::vector<int> reachableDefs(const Structure& s, int def) {
  std::vector<int> out{def};
  for (std::size_t i = 0; i < out.size(); ++i)
    for (const Instr& in : s.defs[out[i]]->code)
      if (in.op == OpCode::CallDefined && std::find(out.begin(), out.end(), in.operation) == out.end())
        out.push_back(in.operation);
  return out;
}

std::string str(int n) { return std::to_string(n); }

// robochart::kRecursiveFrames (machine.h): the runner's frame bound, so that the call that nests
// too deep still finds a free frame and the runner reports it. (The frames' array is declared
// with the runtime's constant and initialised with this many elements: a mismatch does not compile.)
constexpr int kRecursiveFrames = 17;

// Can operation `def` call itself, directly or through others (`callers`: per definition, the
// definitions that call it)? Such an operation has a frame per level of nesting
// (robochart::kRecursiveFrames of them), the others one.
bool isRecursive(const std::map<int, std::set<int>>& callers, int def) {
  std::vector<int> todo{def};
  std::set<int> seen;
  while (!todo.empty()) {
    const int d = todo.back();
    todo.pop_back();
    auto it = callers.find(d);
    if (it == callers.end()) continue;
    for (int c : it->second) {
      if (c == def) return true;
      if (seen.insert(c).second) todo.push_back(c);
    }
  }
  return false;
}

// Writes one definition's class for one instance.
class DefEmitter {
 public:
  // `callers`: per definition of the instance, the definitions that call it.
  DefEmitter(ModulePlan& plan, int instance, int defIndex, std::set<const ast::FunctionDecl*>& functions,
             const std::map<int, std::set<int>>& callers)
      : plan_(plan),
        instance_(instance),
        def_(*plan.structure.defs[defIndex]),
        scope_{plan.model, def_, plan.structure, plan.values, plan.structure.instances[instance].reference,
               callerChain(plan, defIndex, callers), plan.diags, plan.ok, functions, plan.exact, *plan.bounds},
        cls_(defClassName(plan, instance, defIndex)),
        callers_(&callers) {
    auto it = callers.find(defIndex);
    if (it != callers.end() && it->second.size() == 1) uniqueCaller_ = *it->second.begin();
    scope_.constantsRead = &plan.constantsRead;
  }

  // The nearest callers of `def` while each level has exactly one.
  static std::vector<std::pair<const MachineDef*, std::string>> callerChain(const ModulePlan& plan, int def,
                                                                            const std::map<int, std::set<int>>& callers) {
    std::vector<std::pair<const MachineDef*, std::string>> chain;
    std::string path;
    std::set<int> seen{def};
    for (auto it = callers.find(def); it != callers.end() && it->second.size() == 1; it = callers.find(def)) {
      def = *it->second.begin();
      if (!seen.insert(def).second) break;
      path += "caller_->";
      chain.emplace_back(plan.structure.defs[def].get(), path);
    }
    return chain;
  }

  void emit(std::string& out) {
    emitTables(out);
    std::string hooks = hookBodies();
    std::string helpers = channelHelpers();
    const std::string inst = "Inst_" + plan_.instanceIds[instance_];
    out += "// " + std::string(def_.isOperation ? "Operation " : "StateMachine ") + def_.name + " (as run by " +
           plan_.structure.instances[instance_].name + ")\n";
    out += "class " + cls_ + " final : public robochart::Behaviour {\n public:\n";    // The runner reads the tables as constants and the frame's arrays directly.
    out += "  static constexpr const robochart::DefInfo& kInfo = kInfo_" + cls_ +
           ";\n  template <class>\n  friend class robochart::MachineRunner;\n  friend struct robochart::FrameRules;\n";
    out += "  " + cls_ + "(Channels& ch, " + inst + "& self)\n      : robochart::Behaviour(kInfo_" + cls_ +
           ", during_, deadlines_, clocks_, entryClocks_), ch_(ch), self_(self) {}\n";
    for (std::size_t i = 0; i < def_.variables.size(); ++i) {
      std::string t = cppType(plan_.model, def_.variableTypes[i], plan_.exact);
      if (t.empty() || t == "robochart::Signal") {
        unsupported(scope_, def_.variables[i]->range, "variables of type " + sema::typeToString(def_.variableTypes[i]));
        continue;
      }
      out += "  " + t + " v_" + identifier(def_.variables[i]->name.text) + "{};\n";
    }
    for (std::size_t i = 0; i < def_.params.size(); ++i) {
      std::string t = cppType(plan_.model, def_.paramTypes[i], plan_.exact);
      if (t.empty() || t == "robochart::Signal") {
        unsupported(scope_, def_.params[i]->range, "parameters of type " + sema::typeToString(def_.paramTypes[i]));
        continue;
      }
      out += "  " + t + " p_" + identifier(def_.params[i]->name.text) + "{};\n";
    }
    out += hooks;
    // since(C) without the walk to a caller's clock when C is the frame's own (the walk is
    // Behaviour::since, for an operation's required clocks).
    out += "  std::int64_t since(int slot) const { return kInfo.clockRequired[slot] ? robochart::Behaviour::since(slot) : clocks_[slot]; }\n";
    out += "\n private:\n" + transitionFunctions() + helpers;
    out += "  [[maybe_unused]] Channels& ch_;\n  [[maybe_unused]] " + inst + "& self_;\n";
    if (uniqueCaller_ >= 0)
      out += " public:\n  // The frame that called this operation (set by its call(); an operation reads its caller's variables).\n  " +
             defClassName(plan_, instance_, uniqueCaller_) + "* caller_ = nullptr;\n";
    out += "  robochart::Thread during_[" + str(std::max(1, def_.maxDepth)) + "];\n";
    out += "  std::int64_t deadlines_[" + str(std::max(1, def_.deadlineSlots)) + "] = {};\n";
    out += "  std::int64_t clocks_[" + str(std::max<int>(1, static_cast<int>(def_.clocks.size()))) + "] = {};\n";
    out += "  std::int64_t entryClocks_[" + str(std::max(1, def_.maxDepth)) + "] = {};\n";
    out += "};\n\n";
  }

  // `robochart::Behaviour* C::call(int pc)`, defined once the holder struct is complete.
  std::string callDefinition() {
    std::string body;
    for (std::size_t pc = 0; pc < def_.code.size(); ++pc) {
      const Instr& in = def_.code[pc];
      if (in.op != OpCode::CallDefined) continue;
      const MachineDef& op = *plan_.structure.defs[in.operation];
      std::string member = "self_.op" + str(in.operation);
      body += "    case " + str(static_cast<int>(pc)) + ": {\n";
      // Arguments are evaluated in the caller before the operation frame starts.
      for (std::size_t a = 0; a < in.args.size() && a < op.params.size(); ++a)
        body += "      auto a" + str(static_cast<int>(a)) + " = " + emitExprAs(scope_, *in.args[a], op.paramTypes[a]) + ";\n";
      // An argument with no value (a data fault) stops the call before the operation starts.
      if (!in.args.empty()) body += "      if (robochart::hasDataFault()) return nullptr;\n";
      // A recursive operation: the first of its frames not running below (or as) this one.
      if (isRecursive(*callers_, in.operation)) {
        body += "      auto& frame = robochart::freeFrame(" + member + ", *this);\n";
        member = "frame";
      }
      for (std::size_t a = 0; a < in.args.size() && a < op.params.size(); ++a)
        body += "      " + member + ".p_" + identifier(op.params[a]->name.text) + " = a" + str(static_cast<int>(a)) + ";\n";
      if (callers_->count(in.operation) && callers_->at(in.operation).size() == 1)
        body += "      " + member + ".caller_ = this;\n";
      body += "      return &" + member + ";\n    }\n";
    }
    return "inline robochart::Behaviour* " + cls_ + "::call(int pc) {\n  switch (pc) {\n" + body +
           "    default: break;\n  }\n  return nullptr;\n}\n\n";
  }

 private:
  void emitTables(std::string& out) {
    std::vector<int> sync;
    for (std::size_t e = 0; e < def_.events.size(); ++e) sync.push_back(syncConnection(static_cast<int>(e)));
    lean_ = std::all_of(sync.begin(), sync.end(), [](int c) { return c < 0; });
    emitDefTables(def_, cls_, sync, out);
  }

  std::string eventType(int event) {
    const sema::Type* t = def_.events[event].type;
    std::string c = cppType(plan_.model, t, plan_.exact);
    if (c.empty()) {
      unsupported(scope_, def_.events[event].decl ? def_.events[event].decl->range : def_.decl->range,
                  "events of type " + sema::typeToString(t));
      return "robochart::Signal";
    }
    return c;
  }

  // For an event bound only to a platform input: nothing waiting and the platform has said no
  // this cycle, so receive_e would find nothing (a check the compiler inlines into the scan).
  std::string quickReject(int event, const std::string& indent) {
    const auto& events = plan_.structure.instances[instance_].events;
    auto it = events.find(def_.events[event].name);
    if (it == events.end() || it->second.size() != 1 || it->second[0].kind != Binding::Kind::Visible) return "";
    return indent + "if (!ch_.in_" + plan_.channels[it->second[0].channel].id + ".pending()) return false;\n";
  }

  // `v = static_cast<T>(value);` for an input variable.
  std::string storeInput(const ast::QualifiedName* var, const std::string& value) {
    if (!var) return "";
    const sema::Type* type = nullptr;
    std::string lhs = emitVariable(scope_, *var, &type);
    std::string cpp = cppType(plan_.model, type, plan_.exact);
    return lhs + " = " + (isNumeric(type) && !plan_.exact ? "static_cast<" + cpp + ">(" + value + ")" : value) + ";";
  }

  // The place an assignment writes: a variable, a field of it (`r.f`), an element (`s[i]`, `p[1]`).
  std::string assignTarget(const ast::LValue& target, const sema::Type** type) {
    std::string lhs = emitVariable(scope_, target.base, type);
    for (const ast::LValueSelector& sel : target.selectors) {
      const sema::Type* t = *type;
      if (sel.isField) {
        const auto* r = t && t->kind == sema::TypeKind::Record ? ast::as<ast::RecordDecl>(t->decl) : nullptr;
        const ast::Decl* field = nullptr;
        if (r)
          for (const auto& f : r->fields)
            if (f->name.text == sel.field.text) field = f.get();
        if (!field) return unsupported(scope_, sel.range, "this field assignment"), std::string();
        lhs += "." + identifier(field->name.text);
        *type = plan_.model.typeOf(*field);
        continue;
      }
      if (t && (t->kind == sema::TypeKind::Vector || t->kind == sema::TypeKind::Matrix) && !t->args.empty() &&
          (sel.index.size() == 1 || (sel.index.size() == 2 && t->kind == sema::TypeKind::Matrix))) {
        // v[i] = x, m[i, j] = x (robochart/linear.h; 1-based)
        for (const auto& ix : sel.index)
          lhs = "robochart::linear::ref(" + lhs + ", static_cast<std::int64_t>(" + emitExpr(scope_, *ix) + "))";
        if (t->kind == sema::TypeKind::Vector || sel.index.size() == 2) {
          *type = t->args[0];
        } else {
          // one index into a matrix: a row (typecheck_expr.cpp)
          static sema::TypeTable rows;
          *type = rows.vector(t->args[0], t->dims.size() > 1 ? t->dims[1] : -1);
        }
        continue;
      }
      if (sel.index.size() != 1 || !t) return unsupported(scope_, sel.range, "this element assignment"), std::string();
      if (t->kind == sema::TypeKind::Seq && !t->args.empty()) {
        lhs += ".ref(static_cast<std::int64_t>(" + emitExpr(scope_, *sel.index[0]) + "))";
        *type = t->args[0];
        continue;
      }
      const ast::Expr* k = sel.index[0].get();
      while (k && k->kind == ast::ExprKind::Paren) k = k->ops[0].get();
      std::size_t n = k && k->kind == ast::ExprKind::IntLit ? std::strtoull(k->text.c_str(), nullptr, 10) : 0;
      if (t->kind == sema::TypeKind::Product && n >= 1 && n <= t->args.size()) {
        lhs = "std::get<" + str(static_cast<int>(n - 1)) + ">(" + lhs + ")";
        *type = t->args[n - 1];
        continue;
      }
      return unsupported(scope_, sel.range, "this element assignment"), std::string();
    }
    return lhs;
  }

  std::string outputValue(int event, const ast::Expr* value) {
    if (!value) return "robochart::Signal{}";
    const sema::Type* t = def_.events[event].type;
    return emitExprAs(scope_, *value, t);
  }

  std::string hookBodies() {
    std::string guard, deadline, trigger, assign, test, amount, communicate;
    for (std::size_t i = 0; i < def_.transitions.size(); ++i) {
      const Transition& t = def_.transitions[i];
      const std::string c = "    case " + str(static_cast<int>(i)) + ": ";
      if (t.condition && !t.conditionElse && !t.conditionReadsInput) {
        guardCode_[static_cast<int>(i)] = emitExpr(scope_, *t.condition);
        guard += c + "return guard_" + str(static_cast<int>(i)) + "();\n";
      }
      if (t.deadline) deadline += c + "return static_cast<std::int64_t>(" + emitExpr(scope_, *t.deadline) + ");\n";
      switch (t.trigger) {
        case TriggerKind::None: break;
        case TriggerKind::Plain:
        case TriggerKind::Input: {
          used_[t.event] |= 1;
          const std::string type = eventType(t.event);
          std::string accept = "[](const " + type + "&) { return true; }";
          if (t.conditionReadsInput && t.condition && t.inputVar) {
            // The condition is a predicate on the received value: try it with the value stored,
            // put the old value back, and take the input only when it holds.
            const sema::Type* vt = nullptr;
            const std::string var = emitVariable(scope_, *t.inputVar, &vt);
            accept = "[&](const " + type + "& value) {\n        const auto saved = " + var + ";\n        " +
                     storeInput(t.inputVar, "value") + "\n        const bool holds = " + emitExpr(scope_, *t.condition) +
                     ";\n        " + var + " = saved;\n        return holds && !robochart::hasDataFault();\n      }";
          }
          triggerCode_[static_cast<int>(i)] = "{\n" + quickReject(t.event, "    ") + "    " + type + " value{};\n    if (!receive_" + eventId(t.event) + "(value, " +
                                              accept + ")) return false;\n    " + storeInput(t.inputVar, "value") +
                                              "\n    return true;\n  }\n";
          break;
        }
        case TriggerKind::Output:
          used_[t.event] |= 2;
          triggerCode_[static_cast<int>(i)] = sendChecked(t.event, t.value);
          break;
        case TriggerKind::Sync:
          unsupported(scope_, t.decl->range, "a trigger with a fixed value (`e.v`)");
          break;
      }
    }
    for (const auto& [i, code] : triggerCode_) trigger += "    case " + str(i) + ": return trigger_" + str(i) + "();\n";
    for (std::size_t pc = 0; pc < def_.code.size(); ++pc) {
      const Instr& in = def_.code[pc];
      const std::string c = "    case " + str(static_cast<int>(pc)) + ": ";
      switch (in.op) {
        case OpCode::Assign: {
          const sema::Type* type = nullptr;
          std::string lhs = assignTarget(*in.lhs, &type);
          if (lhs.empty()) break;
          const std::string fits = plan_.exact ? exactFits(plan_.model, *plan_.bounds, type, "value") : std::string();
          const std::string seen = visibleWrite(lhs);
          // The value is computed first: a data fault (an index outside a sequence, a sequence
          // beyond its capacity) stops here, before anything is stored.
          const std::string cpp = cppType(plan_.model, type, plan_.exact);
          std::string body = "{\n    const " + cpp + " value = " + emitExprAs(scope_, *in.expr, type) +
                             ";\n    if (robochart::hasDataFault()) return false;\n";
          if (!fits.empty())  // exact: a value outside the variable's type blocks the statement
            body += "    if (!(" + fits + ")) return false;\n";
          body += "    " + lhs + " = value;\n" + seen + "    return true;\n  }\n";
          assignCode_[static_cast<int>(pc)] = body;
          assign += c + "return assign_" + str(static_cast<int>(pc)) + "();\n";
          break;
        }
        case OpCode::JumpIfFalse:
          test += c + "return " + emitExpr(scope_, *in.expr) + ";\n";
          break;
        case OpCode::Wait:
          if (!isNumeric(plan_.model.typeOf(*in.expr))) {
            // A choice of durations: the semantics allows each; the code takes the shortest.
            std::string shortest = shortestDuration(*in.expr);
            if (shortest.empty()) {
              unsupported(scope_, in.range, "this set of durations in a wait");
              break;
            }
            amountCode_[static_cast<int>(pc)] = "static_cast<std::int64_t>(" + shortest + ")";
            break;
          }
          amountCode_[static_cast<int>(pc)] = "static_cast<std::int64_t>(" + emitExpr(scope_, *in.expr) + ")";
          break;
        case OpCode::DeadlineBegin:
          if (!isNumeric(plan_.model.typeOf(*in.expr))) {
            unsupported(scope_, in.range, "a wait or deadline that is not a number");
            break;
          }
          amountCode_[static_cast<int>(pc)] = "static_cast<std::int64_t>(" + emitExpr(scope_, *in.expr) + ")";
          break;
        case OpCode::Output:
          used_[in.event] |= 2;
          communicateCode_[static_cast<int>(pc)] = sendChecked(in.event, in.expr);
          break;
        case OpCode::Input: {
          used_[in.event] |= 1;
          const std::string type = eventType(in.event);
          communicateCode_[static_cast<int>(pc)] =
              "{\n" + quickReject(in.event, "      ") + "      " + type + " value{};\n      if (!receive_" + eventId(in.event) +
              "(value, [](const " + type + "&) { return true; })) return false;\n      " + storeInput(in.inputVar, "value") +
              "\n      return true;\n    }\n";
          break;
        }
        case OpCode::CallUndefined:
          communicateCode_[static_cast<int>(pc)] = "{\n" + platformCall(in) + "      return true;\n    }\n";
          break;
        default:  // CallDefined: call(), written once the holder struct is complete
          break;
      }
    }
    for (const auto& [pc, code] : amountCode_) amount += "    case " + str(pc) + ": return amount_" + str(pc) + "();\n";
    for (const auto& [pc, code] : communicateCode_)
      communicate += "    case " + str(pc) + ": return communicate_" + str(pc) + "();\n";
    auto hook = [](const std::string& signature, const std::string& var, const std::string& cases,
                   const std::string& fallback) {
      return "  " + signature + " override {\n    switch (" + var + ") {\n" + cases +
             "    default: break;\n    }\n    " + fallback + "\n  }\n";
    };
    std::string out = "  void resetVariables() override {\n" + resetBody() + "  }\n";
    out += hook("bool guard(int t)", "t", guard, "return true;");
    out += hook("std::int64_t deadlineOf(int t)", "t", deadline, "return 0;");
    out += hook("bool trigger(int t)", "t", trigger, "return true;");
    out += hook("bool assign(int pc)", "pc", assign, "return true;");
    out += hook("bool test(int pc)", "pc", test, "return true;");
    out += hook("std::int64_t amount(int pc)", "pc", amount, "return 0;");
    out += hook("bool communicate(int pc)", "pc", communicate, "return true;");
    out += "  robochart::Behaviour* call(int pc) override;\n";
    out += syncHooks();
    out += takeTransition();
    out += compiledTransitions();
    return out;
  }

  // Per transition, its guard and its trigger as small functions: the switch hooks call them, and
  // so does takeTransition with constant indices (the compiler inlines them there).
  std::string transitionFunctions() {
    std::string out;
    // A condition with no value (a data fault: a function applied outside its domain) holds
    // for no transition; the module reports the fault after the step.
    for (const auto& [i, expr] : guardCode_)
      out += "  bool guard_" + str(i) + "() { return (" + expr + ") && !robochart::hasDataFault(); }\n";
    for (const auto& [i, code] : triggerCode_) out += "  bool trigger_" + str(i) + "() " + code;
    for (const auto& [pc, code] : assignCode_) out += "  bool assign_" + str(pc) + "() " + code;
    for (const auto& [pc, code] : amountCode_) out += "  std::int64_t amount_" + str(pc) + "() { return " + code + "; }\n";
    for (const auto& [pc, code] : communicateCode_) out += "  bool communicate_" + str(pc) + "() " + code;
    return out;
  }

  // One code block as straight-line C++, for a compiled transition (compiledTransitions): each
  // instruction as the runner's settle/mainMove would run it, with a direct call of its hook.
  // Where settle would stop or the code does not compile an instruction (a communication that
  // cannot happen now, a wait, an operation call, a jump), it hands over: `position` sets where the
  // frame is (with main_.pc the instruction) and fire_<t> returns false, so the runner goes on
  // from there. `handedOver` says the block ends in such an unconditional return.
  std::string compiledBlock(int start, const std::string& position, bool& handedOver) {
    std::string out;
    handedOver = false;
    for (int pc = start; pc != kNone && pc < static_cast<int>(def_.code.size()); ++pc) {
      const Instr& in = def_.code[pc];
      const std::string handOver = "{ " + position + "main_.pc = " + str(pc) + "; return false; }";
      switch (in.op) {
        case OpCode::End:
          return out;
        case OpCode::Assign:
          if (assignCode_.count(pc)) out += "    if (!assign_" + str(pc) + "()) " + handOver + "\n";
          break;
        case OpCode::Output:
        case OpCode::Input:
        case OpCode::CallUndefined:
          if (communicateCode_.count(pc)) out += "    if (!communicate_" + str(pc) + "()) " + handOver + "\n";
          break;
        case OpCode::Reset:
          if (in.slot < static_cast<int>(def_.clockRequired.size()) && def_.clockRequired[in.slot])
            out += "    robochart::FrameRules::resetClock(*this, " + str(in.slot) + ");\n";
          else
            out += "    clocks_[" + str(in.slot) + "] = 0;\n";
          break;
        case OpCode::DeadlineBegin:
          out += "    deadlines_[" + str(in.slot) + "] = std::max<std::int64_t>(0, " +
                 (amountCode_.count(pc) ? "amount_" + str(pc) + "()" : std::string("0")) + ") + 1;\n";
          break;
        case OpCode::DeadlineEnd:
          out += "    deadlines_[" + str(in.slot) + "] = 0;\n";
          break;
        default:  // Wait, CallDefined, Jump, JumpIfFalse: the runner's rules
          out += "    " + handOver + "\n";
          handedOver = true;
          return out;
      }
    }
    return out;
  }

  // FrameRules::beginFire for transition t, with its resets and depths known. Lean (see `lean_`):
  // the frame's position is not written here but where the fire hands over or ends, and the
  // depth to enter from is the local `ed`.
  std::string beginFireCode(const Transition& tr, int t) {
    std::string out;
    for (int slot : tr.resets)
      out += slot < static_cast<int>(def_.clockRequired.size()) && def_.clockRequired[slot]
                 ? "    robochart::FrameRules::resetClock(*this, " + str(slot) + ");\n"
                 : "    clocks_[" + str(slot) + "] = 0;\n";
    if (def_.hasDuring)
      for (int k = def_.nodes[tr.source].depth; k < def_.maxDepth; ++k) out += "    during_[" + str(k) + "] = robochart::Thread{};\n";
    for (int k = 0; k < def_.deadlineSlots; ++k) out += "    deadlines_[" + str(k) + "] = 0;\n";
    const std::string depth = str(def_.nodes[tr.target].depth);
    if (lean_) {
      out += "    robochart::FrameRules::checkFireStart(*this);\n";
      out += "    [[maybe_unused]] const int ed = mode_ == robochart::Mode::Stable ? " + depth + " : std::min(enterDepth_, " + depth + ");\n";
      return out;
    }
    out += "    enterDepth_ = mode_ == robochart::Mode::Stable ? " + depth + " : std::min(enterDepth_, " + depth + ");\n";
    out += "    mode_ = robochart::Mode::Exiting;\n    transition_ = " + str(t) + ";\n    exiting_ = leaf_;\n    main_ = robochart::Thread{};\n";
    return out;
  }

  // FrameRules::becomeStable with `node` the new leaf, then the runner's settle of a stable frame
  // (each during thread started here moves past an End or starts its wait). Lean: main_,
  // transition_ and exiting_ are still clear (a fire starts from a stable frame or a pseudo-state,
  // where they are), and the depth entered from is `ed`.
  std::string becomeStableCode(int node) {
    std::string out = lean_ ? "    mode_ = robochart::Mode::Stable;\n    transitionDeadlineReported_ = false;\n"
                            : "    mode_ = robochart::Mode::Stable;\n    main_ = robochart::Thread{};\n    transition_ = robochart::kNone;\n"
                              "    exiting_ = robochart::kNone;\n    transitionDeadlineReported_ = false;\n";
    const std::string entered = lean_ ? "ed" : "enterDepth_";
    for (int n = node; n != kNone; n = def_.nodes[n].parent) {
      const Node& nd = def_.nodes[n];
      const std::string d = str(nd.depth);
      std::string started;
      if (def_.hasDuring)
        started += "      during_[" + d + "] = robochart::Thread{" + str(nd.during) + ", 0};\n" +
                   (nd.during != kNone ? "      robochart::FrameRules::normalizeDuring(*this, " + d + ");\n" : "");
      if (def_.usesSinceEntry) started += "      entryClocks_[" + d + "] = 0;\n";
      if (!started.empty()) out += "    if (" + d + " >= " + entered + ") {\n" + started + "    }\n";
    }
    return out + "    enterDepth_ = 0;\n";
  }

  // Where a lean fire that hands over in an exit action puts the frame (nothing more when not lean:
  // beginFire wrote the rest).
  std::string exitingAt(int t, const std::string& node) const {
    if (!lean_) return "exiting_ = " + node + "; ";
    return "mode_ = robochart::Mode::Exiting; transition_ = " + str(t) + "; exiting_ = " + node + "; enterDepth_ = ed; ";
  }

  bool inSubtree(int node, int root) const {
    for (int n = node; n != kNone; n = def_.nodes[n].parent)
      if (n == root) return true;
    return false;
  }

  // fire_<t>: transition t taken from the frame's leaf (its trigger's communication done), as the
  // runner's fire and settle would take it — exit actions from the leaf up to the source, the
  // action, the target's entry — written out with the blocks compiled. True when the frame is
  // settled (stable, at a pseudo-state or terminating); false when the runner must settle it from
  // the position set. fireCompiled(t) is what the runner calls (MachineRunner::fire).
  std::string compiledTransitions() {
    std::string out, cases;
    for (std::size_t i = 0; i < def_.transitions.size(); ++i) {
      const int t = static_cast<int>(i);
      const Transition& tr = def_.transitions[i];
      cases += "      case " + str(t) + ": return fire_" + str(t) + "();\n";
      std::string body = beginFireCode(tr, t);
      bool handedOver = false;
      // Exit actions: per possible leaf (the source or a node inside it), its chain up to the source.
      std::string exitCases, silentLeaves;
      for (std::size_t n = 0; n < def_.nodes.size(); ++n) {
        if (!inSubtree(static_cast<int>(n), tr.source)) continue;
        std::string chain;
        bool chainHandsOver = false;
        for (int m = static_cast<int>(n); m != kNone && !chainHandsOver; m = m == tr.source ? kNone : def_.nodes[m].parent)
          chain += compiledBlock(def_.nodes[m].exit, exitingAt(t, str(m)), chainHandsOver);
        if (chain.empty()) {
          silentLeaves += "      case " + str(static_cast<int>(n)) + ":\n";
          continue;
        }
        exitCases += "      case " + str(static_cast<int>(n)) + ": {\n" + chain + (chainHandsOver ? "" : "    break;\n") + "      }\n";
      }
      if (!exitCases.empty())
        body += "    switch (leaf_) {\n" + exitCases + silentLeaves + (silentLeaves.empty() ? "" : "        break;\n") +
                "      default:\n        " + exitingAt(t, "leaf_") + "main_ = robochart::Thread{kInfo.nodes[leaf_].exit, 0};\n        return false;\n    }\n";
      if (!lean_) body += "    exiting_ = robochart::kNone;\n    mode_ = robochart::Mode::Action;\n";
      body += compiledBlock(tr.action, lean_ ? "mode_ = robochart::Mode::Action; transition_ = " + str(t) + "; enterDepth_ = ed; " : "",
                            handedOver);
      if (!handedOver) {
        // FrameRules::enterTarget and blockEnd for this target.
        const Node& target = def_.nodes[tr.target];
        body += lean_ ? "    leaf_ = " + str(tr.target) + ";\n"
                      : "    leaf_ = " + str(tr.target) + ";\n    transition_ = robochart::kNone;\n    main_ = robochart::Thread{};\n";
        bool settled = true;  // false: a terminating operation, which the runner's settle pops
        switch (target.kind) {
          case NodeKind::Junction:
          case NodeKind::Initial:
            body += lean_ ? "    mode_ = robochart::Mode::AtPseudo;\n    enterDepth_ = ed;\n" : "    mode_ = robochart::Mode::AtPseudo;\n";
            break;
          case NodeKind::State:
            if (!lean_) body += "    mode_ = robochart::Mode::Entering;\n";
            body += compiledBlock(target.entry, lean_ ? "mode_ = robochart::Mode::Entering; enterDepth_ = ed; " : "", handedOver);
            if (handedOver) break;
            if (target.initial != kNone)
              body += lean_ ? "    leaf_ = " + str(target.initial) + ";\n    mode_ = robochart::Mode::AtPseudo;\n    enterDepth_ = ed;\n"
                            : "    main_ = robochart::Thread{};\n    leaf_ = " + str(target.initial) + ";\n    mode_ = robochart::Mode::AtPseudo;\n";
            else
              body += becomeStableCode(tr.target);
            break;
          case NodeKind::Final:
            if (def_.usesSinceEntry) body += "    entryClocks_[" + str(target.depth) + "] = 0;\n";
            if (target.parent == kNone) {
              body += "    mode_ = robochart::Mode::Terminating;\n    enterDepth_ = 0;\n";
              settled = !def_.isOperation;
            } else {
              body += becomeStableCode(tr.target);
            }
            break;
        }
        if (!handedOver) body += settled ? "    return true;\n" : "    return false;\n";
      }
      // Out of line: the scan (stepTransition) stays small for the cycles in which nothing fires.
      out += "  [[gnu::noinline]] bool fire_" + str(t) + "() {\n" + body + "  }\n";
    }
    return out + "\n public:\n  bool fireCompiled(int t) {\n    switch (t) {\n" + cases +
           "      default: break;\n    }\n    return false;\n  }\n";
  }

  // The runner's enabled(t) (machine.h) as an expression: an `else` condition holds when no other
  // transition from its source is enabled; the others evaluated in the same order.
  std::string enabledExpr(int t) {
    const Transition& tr = def_.transitions[t];
    if (tr.conditionElse) {
      std::string others;
      for (int u : def_.nodes[tr.source].outgoing) {
        if (u == t || def_.transitions[u].conditionElse) continue;
        others += (others.empty() ? "" : " || ") + enabledExpr(u);
      }
      return others.empty() ? "true" : "!(" + others + ")";
    }
    return guardCode_.count(t) ? "guard_" + str(t) + "()" : "true";
  }

  // Transition t can be taken now: enabled, and its trigger's communication (done by the test).
  std::string takeExpr(int t) {
    const std::string enabled = enabledExpr(t);
    if (def_.transitions[t].trigger == TriggerKind::None) return enabled;
    return (enabled == "true" ? "" : enabled + " && ") + (triggerCode_.count(t) ? "trigger_" + str(t) + "()" : "true");
  }

  // takeTransition(leaf, enteredDepth): the runner's scan (machine.h, takeTransition) written out
  // per node — the outgoing transitions of the leaf, then of each ancestor above enteredDepth, in
  // declaration order; the first that is enabled and whose trigger's communication happens is
  // returned (its communication done), -1 when none.
  std::string takeTransition() {
    std::string cases, stepCases;
    for (std::size_t n = 0; n < def_.nodes.size(); ++n) {
      const Node& node = def_.nodes[n];
      std::string body, stepBody;
      for (int m = static_cast<int>(n); m >= 0; m = def_.nodes[m].parent) {
        // An ancestor counts when it has been entered (always, in a stable state).
        const std::string entered = m == static_cast<int>(n) ? "" : str(def_.nodes[m].depth) + " < enteredDepth && ";
        for (int t : def_.nodes[m].outgoing) {
          const Transition& tr = def_.transitions[t];
          const std::string take = takeExpr(t);
          const std::string test = "        if (" + entered + take + ") return ";
          const std::string name = tr.decl ? tr.decl->name.text : std::string("?");
          body += test + str(t) + ";  // " + name + "\n";
          stepBody += test + "fire_" + str(t) + "() ? 1 : 2;  // " + name + "\n";
        }
      }
      // stepTransition's "nothing fired": 3 where a during thread of the leaf or an ancestor may
      // move (the runner tries those next), 0 where none can (a pseudo-state's ancestors do not run
      // their during actions then).
      const bool pseudo = node.kind == NodeKind::Junction || node.kind == NodeKind::Initial;
      const bool during = !pseudo && duringMask(def_, node) != 0;
      const std::string label = "      case " + str(static_cast<int>(n)) + ":  // " + node.path + "\n";
      if (!body.empty()) cases += label + body + "        return -1;\n";
      if (!stepBody.empty() || during) stepCases += label + stepBody + (during ? "        return 3;\n" : "        return 0;\n");
    }
    return directStep() + "  int takeTransition([[maybe_unused]] int leaf, [[maybe_unused]] int enteredDepth) {\n    switch (leaf) {\n" + cases +
           "      default: break;\n    }\n    return -1;\n  }\n" +
           "  // takeTransition at leaf_ firing what it takes (fire_<t>): 0 nothing fired, 1 fired and settled,\n"
           "  // 2 fired and the rules settle it, 3 nothing fired but a during thread may move.\n"
           "  int stepTransition([[maybe_unused]] int enteredDepth) {\n    switch (leaf_) {\n" + stepCases +
           "      default: break;\n    }\n    return 0;\n  }\n";
  }

  // directStep(run): the runner's step of the machine's frame alone (MachineRunner::step with one
  // frame) written out per state for a stable frame — the leaf's transitions, then its ancestors',
  // in the runner's order, each fired at once; then the during threads that can run there,
  // outermost first — and the rules (run.rulesStep) in every other mode. Only for a machine
  // with lean transitions (no synchronous events, so no peer moves it meanwhile) and nesting the
  // runtime's during mask covers.
  std::string directStep() {
    if (def_.isOperation || !lean_ || def_.maxDepth >= 63) return "";
    std::string cases;
    for (std::size_t n = 0; n < def_.nodes.size(); ++n) {
      const Node& node = def_.nodes[n];
      if (node.kind == NodeKind::Junction || node.kind == NodeKind::Initial) continue;  // never stable
      if (node.kind == NodeKind::Final && node.parent == kNone) continue;  // terminating
      std::string body;
      for (int m = static_cast<int>(n); m >= 0; m = def_.nodes[m].parent)
        for (int t : def_.nodes[m].outgoing) {
          const Transition& tr = def_.transitions[t];
          const std::string take = takeExpr(t);
          const std::string name = tr.decl ? tr.decl->name.text : std::string("?");
          body += "        if (" + take + ") {  // " + name + "\n          if (!fire_" + str(t) +
                  "()) run.settleNow();\n          return true;\n        }\n";
        }
      for (std::uint64_t mask = duringMask(def_, node); mask != 0; mask &= mask - 1) {
        const int k = __builtin_ctzll(mask);
        body += directDuring(static_cast<int>(n), k);
      }
      if (body.empty()) continue;
      cases += "      case " + str(static_cast<int>(n)) + ":  // " + node.path + "\n" + body + "        return false;\n";
    }
    return "  template <class Run>\n  [[gnu::always_inline]] bool directStep(Run& run) {\n    if (mode_ != robochart::Mode::Stable) return run.rulesStep(*this);\n"
           "    switch (leaf_) {\n" + cases + "      default: break;\n    }\n    return false;\n  }\n";
  }

  // During thread k calls the operation of instruction pc: the frame call() chose, as its own
  // class (named through the runner's instance: the operation's class comes later in the file).
  // A recursive operation has several frames: the one call() returned.
  std::string directCall(int pc, int k) {
    const int op = def_.code[pc].operation;
    const std::string frames = "run.instance().op" + str(op);
    if (!isRecursive(*callers_, op))
      return "            if (call(" + str(pc) + ") != nullptr) run.duringCall(*this, " + str(k) + ", " + frames + ");\n";
    return "            if (robochart::Behaviour* op = call(" + str(pc) + "))\n              run.duringCall(*this, " + str(k) +
           ", static_cast<std::remove_reference_t<decltype(" + frames + "[0])>&>(*op));\n";
  }

  // The move of the during thread at depth k while `leaf` is the leaf (MachineRunner::duringMove):
  // a communication or an operation call of its action written out, the rules for the rest.
  std::string directDuring(int leaf, int k) {
    int owner = leaf;
    while (owner != kNone && def_.nodes[owner].depth != k) owner = def_.nodes[owner].parent;
    std::string cases;
    if (owner != kNone && def_.nodes[owner].during != kNone)
      for (int pc = def_.nodes[owner].during; pc < static_cast<int>(def_.code.size()) && def_.code[pc].op != OpCode::End; ++pc) {
        const Instr& in = def_.code[pc];
        const std::string d = "during_[" + str(k) + "]";
        if ((in.op == OpCode::Output || in.op == OpCode::Input || in.op == OpCode::CallUndefined) && communicateCode_.count(pc))
          cases += "          case " + str(pc) + ":\n            if (!communicate_" + str(pc) + "()) break;\n            ++" + d +
                   ".pc;\n            robochart::FrameRules::normalizeDuring(*this, " + str(k) + ");\n            return true;\n";
        else if (in.op == OpCode::CallDefined)
          cases += "          case " + str(pc) + ":\n" + directCall(pc, k) + "            return true;\n";
      }
    if (cases.empty()) return "        if (run.duringStep(*this, " + str(k) + ")) return true;\n";
    return "        switch (during_[" + str(k) + "].pc) {\n          case robochart::kNone:\n            break;\n" + cases +
           "          default:\n            if (run.duringStep(*this, " + str(k) + ")) return true;\n        }\n";
  }

  // `return send_e(v);`, the value computed first: after a data fault nothing is sent.
  std::string sendChecked(int event, const ast::Expr* value) {
    // Exact: a value outside the event's type is no event of the finite channel; the output
    // waits for ever, as the model does (time still passes).
    const std::string fits =
        plan_.exact && value ? exactFits(plan_.model, *plan_.bounds, def_.events[event].type, "value") : std::string();
    return "{\n      const " + eventType(event) + " value = " + outputValue(event, value) +
           ";\n      if (robochart::hasDataFault()) return false;\n" +
           (fits.empty() ? std::string() : "      if (!(" + fits + ")) return false;\n") + "      return send_" +
           eventId(event) + "(value);\n    }\n";
  }

  // deliver() / outputValue() for the communications on synchronous connections.
  std::string syncHooks() {
    std::string deliver, give;
    auto isSync = [&](int event) { return event >= 0 && syncConnection(event) >= 0; };
    for (std::size_t i = 0; i < def_.transitions.size(); ++i) {
      const Transition& t = def_.transitions[i];
      if (!isSync(t.event) || t.trigger == TriggerKind::None) continue;
      const std::string type = eventType(t.event);
      const std::string c = "      case " + str(static_cast<int>(i)) + ": ";
      if (t.trigger == TriggerKind::Input || t.trigger == TriggerKind::Plain)
        deliver += c + "{\n        const " + type + "& value = *static_cast<const " + type + "*>(given);\n        (void)value;\n        " +
                   storeInput(t.inputVar, "value") + "\n        return;\n      }\n";
      if (t.trigger == TriggerKind::Output)
        give += c + "*static_cast<" + type + "*>(out) = " + outputValue(t.event, t.value) + ";\n        return;\n";
    }
    std::string deliverCode, giveCode;
    for (std::size_t pc = 0; pc < def_.code.size(); ++pc) {
      const Instr& in = def_.code[pc];
      if ((in.op != OpCode::Input && in.op != OpCode::Output) || !isSync(in.event)) continue;
      const std::string type = eventType(in.event);
      const std::string c = "      case " + str(static_cast<int>(pc)) + ": ";
      if (in.op == OpCode::Input)
        deliverCode += c + "{\n        const " + type + "& value = *static_cast<const " + type + "*>(given);\n        (void)value;\n        " +
                       storeInput(in.inputVar, "value") + "\n        return;\n      }\n";
      else
        giveCode += c + "*static_cast<" + type + "*>(out) = " + outputValue(in.event, in.expr) + ";\n        return;\n";
    }
    if (deliver.empty() && give.empty() && deliverCode.empty() && giveCode.empty()) return "";
    auto hook = [](const std::string& sig, const std::string& transitions, const std::string& code) {
      return "  " + sig + " override {\n    if (kind == 0) {\n      switch (index) {\n" + transitions +
             "      default: break;\n      }\n    } else {\n      switch (index) {\n" + code +
             "      default: break;\n      }\n    }\n  }\n";
    };
    return hook("void deliver(int kind, int index, [[maybe_unused]] const void* given)", deliver, deliverCode) +
           hook("void outputValue(int kind, int index, [[maybe_unused]] void* out)", give, giveCode);
  }

  // A write to a variable the module's platform provides is a visible `M::set_x.v` event.
  std::string visibleWrite(const std::string& lhs) {
    const std::string prefix = "ch_.shared";
    if (lhs.compare(0, prefix.size(), prefix) != 0) return "";
    const std::size_t slot = std::stoul(lhs.substr(prefix.size()));
    const auto& channels = plan_.structure.setChannels;
    if (slot >= channels.size() || channels[slot] < 0) return "";
    const ChannelPlan& ch = plan_.channels[static_cast<std::size_t>(channels[slot])];
    return "      if (ch_.trace->recording()) {\n        robochart::EventText e(" + stringLiteral(ch.name) +
           ");\n        robochart::appendValue(e, " + lhs + ");\n        ch_.trace->record(e);\n      }\n";
  }

  // The smallest duration of `wait([a, b])`, `wait({a, b, c})` or `wait({a to b})`; empty otherwise.
  std::string shortestDuration(const ast::Expr& e) {
    using ast::ExprKind;
    if (e.kind == ExprKind::Paren) return shortestDuration(*e.ops[0]);
    auto number = [&](const ast::Expr& x) { return "static_cast<std::int64_t>(" + emitExpr(scope_, x) + ")"; };
    if (e.kind == ExprKind::Interval && e.ops.size() == 2)
      return e.leftClosed ? number(*e.ops[0]) : "(" + number(*e.ops[0]) + " + 1)";
    if (e.kind == ExprKind::SetRange && e.ops.size() == 2) return number(*e.ops[0]);
    if (e.kind == ExprKind::SetLit && !e.ops.empty()) {
      std::string out = "std::min<std::int64_t>({";
      for (std::size_t i = 0; i < e.ops.size(); ++i) out += (i ? ", " : "") + number(*e.ops[i]);
      return out + "})";
    }
    return {};
  }

  std::string resetBody() {
    std::string out;
    for (std::size_t i = 0; i < def_.variables.size(); ++i) {
      std::string d = defaultLiteral(plan_.model, def_.variableTypes[i], plan_.exact);
      if (d.empty()) continue;
      out += "    v_" + identifier(def_.variables[i]->name.text) + " = " + d + ";\n";
    }
    // Initialisers run in declaration order when the machine starts.
    for (std::size_t i = 0; i < def_.variables.size(); ++i)
      if (def_.variables[i]->init)
        out += "    v_" + identifier(def_.variables[i]->name.text) + " = " +
               emitExprAs(scope_, *def_.variables[i]->init, def_.variableTypes[i]) + ";\n";
    return out;
  }

  std::string eventId(int event) { return identifier(def_.events[event].name); }

  std::string platformCall(const Instr& in) {
    const CallEvent& call = def_.calls[in.event];
    std::string out;
    std::vector<std::string> args;
    for (std::size_t a = 0; a < in.args.size(); ++a) {
      const sema::Type* t = a < call.params.size() ? call.params[a] : nullptr;
      std::string name = concat({"a", str(static_cast<int>(a))});
      out += "      auto " + name + " = " + emitExprAs(scope_, *in.args[a], t) + ";\n";
      args.push_back(name);
    }
    // An argument with no value (a data fault) stops here: the call is neither recorded nor made.
    if (!args.empty()) out += "      if (robochart::hasDataFault()) return false;\n";
    const auto& calls = plan_.structure.instances[instance_].calls;
    auto it = calls.find(call.name);
    if (it == calls.end()) return out;  // not visible: the call is an internal step
    ChannelPlan& ch = plan_.channels[it->second];
    out += "      if (ch_.trace->recording()) {\n        robochart::EventText e(" + stringLiteral(ch.name) + ");\n";
    for (const auto& a : args) out += "        robochart::appendValue(e, " + a + ");\n";
    out += "        ch_.trace->record(e);\n      }\n      ch_.platform->" + ch.operation + "(";
    for (std::size_t a = 0; a < args.size(); ++a) out += (a ? ", " : "") + args[a];
    out += ");\n";
    return out;
  }

  // receive_e / send_e: the bindings of the event in this instance, first that can act.
  std::string channelHelpers() {
    std::string out;
    const auto& events = plan_.structure.instances[instance_].events;
    for (const auto& [event, how] : used_) {
      const std::string type = eventType(event);
      const std::string& name = def_.events[event].name;
      auto it = events.find(name);
      static const std::vector<Binding> none;
      const std::vector<Binding>& bindings = it == events.end() ? none : it->second;
      auto convert = [&](const std::string& v) {
        return isNumeric(def_.events[event].type) && !plan_.exact ? "static_cast<" + type + ">(" + v + ")" : v;
      };
      if (how & 1) {
        // `accept` says whether the receiving transition takes this value (a condition on it).
        out += "  template <typename Accept>\n  bool receive_" + eventId(event) + "(" + type +
               "& value, [[maybe_unused]] Accept accept) {\n";
        bool any = false;
        for (const Binding& b : bindings) {
          switch (b.kind) {
            case Binding::Kind::Visible: {
              ChannelPlan& ch = plan_.channels[b.channel];
              ch.input = true;
              // Empty buffer: the machine is ready, so the platform is asked again (it may have
              // more than one reading per cycle, e.g. an odometer read on demand) unless it has
              // said no this cycle (robochart/channels.h, PlatformInput).
              out += "    if (ch_.in_" + ch.id + ".mayAsk()) {\n      " + type + " fresh{};\n      ch_.in_" + ch.id +
                     ".answer(ch_.platform->poll_" + identifier(ch.shortName) + "(fresh), fresh);\n    }\n";
              out += "    if (ch_.in_" + ch.id + ".full() && accept(" + convert("ch_.in_" + ch.id + ".peek()") +
                     ")) {\n      value = " + convert("ch_.in_" + ch.id + ".take()") +
                     ";\n      if (ch_.trace->recording()) {\n        robochart::EventText e(" + stringLiteral(ch.name + ".in") +
                     ");\n        robochart::appendValue(e, value);\n        ch_.trace->record(e);\n      }\n"
                     "      return true;\n    }\n";
              any = true;
              break;
            }
            case Binding::Kind::AsyncReceive:
              out += "    if (ch_.buffer" + str(b.buffer) + ".full() && accept(" + convert("ch_.buffer" + str(b.buffer) + ".peek()") +
                     ")) {\n      value = " +
                     convert("ch_.buffer" + str(b.buffer) + ".take()") + ";\n      return true;\n    }\n";
              any = true;
              break;
            case Binding::Kind::Hidden:
              out += "    if (accept(" + type + "{})) {\n      value = " + type + "{};\n      return true;\n    }\n";
              any = true;
              break;
            case Binding::Kind::Sync: {
              if (!samePeerType(event, b)) break;
              // The peer's value is looked at first, so that a condition on it can refuse it.
              const std::string peer = "ch_.runner[" + str(b.peer) + "]", conn = str(plan_.syncIds.at(syncKey(event, b)));
              out += "    {\n      " + type + " given{};\n      if (" + peer + "->peekOutput(" + conn +
                     ", &given) && accept(given) && " + peer + "->takeOutput(" + conn +
                     ", &given)) {\n        value = given;\n        return true;\n      }\n    }\n";
              any = true;
              break;
            }
            case Binding::Kind::AsyncSend:
            case Binding::Kind::Discard:
            case Binding::Kind::Blocked:
              break;
          }
        }
        // Unconnected: the machine takes the input on its own (with the type's default value).
        if (bindings.empty()) out += "    if (accept(" + type + "{})) {\n      value = " + type + "{};\n      return true;\n    }\n";
        else if (!any) out += "    (void)value;\n";
        out += "    return false;\n  }\n";
      }
      if (how & 2) {
        out += "  bool send_" + eventId(event) + "(const " + type + "& value) {\n";
        bool any = false, syncSend = false;
        for (const Binding& b : bindings) {
          switch (b.kind) {
            case Binding::Kind::Visible: {
              ChannelPlan& ch = plan_.channels[b.channel];
              ch.output = true;
              out += "    if (ch_.trace->recording()) {\n      robochart::EventText e(" + stringLiteral(ch.name + ".out") +
                     ");\n      robochart::appendValue(e, value);\n      ch_.trace->record(e);\n    }\n    ch_.platform->emit_" +
                     identifier(ch.shortName) + "(value);\n    return true;\n";
              any = true;
              break;
            }
            case Binding::Kind::AsyncSend:
              out += "    ch_.buffer" + str(b.buffer) + ".put(value);\n    return true;\n";
              any = true;
              break;
            case Binding::Kind::Hidden:
            case Binding::Kind::Discard:  // into a buffer no machine reads
              out += "    (void)value;\n    return true;\n";
              any = true;
              break;
            case Binding::Kind::Sync:
              if (!samePeerType(event, b)) break;
              out += "    if (ch_.runner[" + str(b.peer) + "]->offerInput(" + str(plan_.syncIds.at(syncKey(event, b))) +
                     ", &value)) return true;\n";
              syncSend = true;
              break;
            case Binding::Kind::AsyncReceive:
            case Binding::Kind::Blocked:
              break;
          }
          if (any) break;
        }
        if (bindings.empty()) out += "    (void)value;\n    return true;\n";
        else if (!any && !syncSend) out += "    (void)value;\n    return false;\n";
        else if (!any) out += "    return false;\n";
        out += "  }\n";
      }
    }
    return out;
  }

  using SyncKey = std::pair<std::pair<int, std::string>, std::pair<int, std::string>>;
  SyncKey syncKey(int event, const Binding& b) const {
    std::pair<int, std::string> mine{instance_, def_.events[event].name}, theirs{b.peer, b.peerEvent};
    return mine < theirs ? SyncKey{mine, theirs} : SyncKey{theirs, mine};
  }

  // The synchronous connection of this definition's event in this instance, or -1.
  int syncConnection(int event) {
    const auto& events = plan_.structure.instances[instance_].events;
    auto it = events.find(def_.events[event].name);
    if (it == events.end()) return -1;
    for (const Binding& b : it->second)
      if (b.kind == Binding::Kind::Sync) {
        auto key = syncKey(event, b);
        auto found = plan_.syncIds.find(key);
        if (found != plan_.syncIds.end()) return found->second;
        int id = static_cast<int>(plan_.syncIds.size());
        plan_.syncIds.emplace(key, id);
        return id;
      }
    return -1;
  }

  // Both ends of a synchronous connection exchange values of one C++ type.
  bool samePeerType(int event, const Binding& b) {
    const std::string mine = eventType(event);
    const Structure& s = plan_.structure;
    for (const auto& def : s.defs)
      for (const MachineEvent& e : def->events)
        if (e.name == b.peerEvent && cppType(plan_.model, e.type, plan_.exact) != mine &&
            s.instances[b.peer].def == static_cast<int>(&def - &s.defs[0])) {
          unsupported(scope_, def_.decl->name.range,
                      "a synchronous connection of event '" + def_.events[event].name + "' between events of different types");
          return false;
        }
    return true;
  }

  ModulePlan& plan_;
  int instance_;
  const MachineDef& def_;
  DefScope scope_;
  std::string cls_;
  std::map<int, int> used_;  // event → 1 received, 2 sent
  std::map<int, std::string> guardCode_;    // transition → its guard expression
  std::map<int, std::string> triggerCode_;  // transition → the body of its trigger function
  std::map<int, std::string> assignCode_;       // instruction → the body of assign_<pc>
  std::map<int, std::string> amountCode_;       // instruction → the expression of amount_<pc>
  std::map<int, std::string> communicateCode_;  // instruction → the body of communicate_<pc>
  // Compiled transitions write the frame's position only where they hand over to the runner or
  // end (not at every phase, as the rules do): nothing reads it in between, except a peer on a
  // synchronous connection completing a communication inside the fire, so not with those.
  bool lean_ = false;
  int uniqueCaller_ = -1;    // an operation with one calling definition: it
  const std::map<int, std::set<int>>* callers_;  // per definition, the definitions that call it
};

}  // namespace

std::string defClassName(const ModulePlan& plan, int instance, int def) {
  return "Def_" + plan.instanceIds[instance] + "_" + identifier(plan.structure.defs[def]->decl->name.text) +
         std::to_string(def);
}

void emitInstance(ModulePlan& plan, int instance, std::string& out) {
  const std::vector<int> defs = reachableDefs(plan.structure, plan.structure.instances[instance].def);
  const std::string inst = "Inst_" + plan.instanceIds[instance];
  out += "struct " + inst + ";\n\n";
  std::map<int, std::set<int>> callers;
  for (int d : defs)
    for (const Instr& in : plan.structure.defs[d]->code)
      if (in.op == OpCode::CallDefined) callers[in.operation].insert(d);
  std::string calls;
  for (int d : defs) {
    DefEmitter e(plan, instance, d, plan.functions, callers);
    e.emit(out);
    calls += e.callDefinition();
  }
  out += "// Machine instance " + plan.structure.instances[instance].name +
         ": its machine and one frame for each operation it can call (an operation that can call\n"
         "// itself: one per level of nesting the semantics allows, and one more).\n";
  out += "struct " + inst + " {\n  explicit " + inst + "(Channels& ch)\n      : ";
  for (std::size_t i = 0; i < defs.size(); ++i) {
    out += std::string(i ? ", " : "") + (i == 0 ? "machine" : "op" + str(defs[i]));
    if (i == 0 || !isRecursive(callers, defs[i])) {
      out += "(ch, *this)";
      continue;
    }
    // (each element made in place: frames are not copied)
    out += "{";
    for (int k = 0; k < kRecursiveFrames; ++k)
      out += std::string(k ? ", " : "") + defClassName(plan, instance, defs[i]) + "(ch, *this)";
    out += "}";
  }
  out += " {}\n";
  for (std::size_t i = 0; i < defs.size(); ++i)
    out += "  " + defClassName(plan, instance, defs[i]) + " " + (i == 0 ? "machine" : "op" + str(defs[i])) +
           (i > 0 && isRecursive(callers, defs[i]) ? "[robochart::kRecursiveFrames]" : "") + ";\n";
  // The runner (robochart/machine.h) calls a frame's hooks through its own final class.
  out += "\n  template <class Use>\n  decltype(auto) withFrame(robochart::Behaviour& f, Use use) {\n";
  for (std::size_t i = 0; i < defs.size(); ++i) {
    const std::string member = i == 0 ? "machine" : "op" + str(defs[i]);
    if (i > 0 && isRecursive(callers, defs[i]))
      out += "    for (auto& g : " + member + ")\n      if (&f == &g) return use(g);\n";
    else
      out += "    if (&f == &" + member + ") return use(" + member + ");\n";
  }
  out += "    return use(f);\n  }\n";
  out += "};\n\n" + calls;
}

}  // namespace rc::codegen
