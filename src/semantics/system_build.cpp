// From a behavioural element to the structure the system runs: machine instances, the binding
// of every machine event (semantics.md §7–§8) and the visible alphabet with RoboTool's names.
#include "semantics/system_build.h"

#include <algorithm>
#include <functional>
#include <set>

#include "sema/rules/query.h"
#include "semantics/members.h"

namespace rc::semantics {

using namespace ast;

std::string roboToolName(const sema::Model& model, const Decl& element) {
  // The package comes from the file of the top-level element; the rest of the qualified name
  // is the element path inside it.
  const Item* top = &element;
  while (const Item* p = model.parentOf(*top)) top = p;
  std::string package;
  if (auto f = model.fileOf.find(top); f != model.fileOf.end() && f->second->package)
    package = f->second->package->str();
  std::string path = element.name.text;
  if (auto it = model.qualifiedName.find(&element); it != model.qualifiedName.end()) {
    path = it->second;
    if (!package.empty() && path.compare(0, package.size() + 2, package + "::") == 0)
      path = path.substr(package.size() + 2);
  }
  if (element.kind == ItemKind::Operation) {
    auto cut = path.rfind("::");
    path = cut == std::string::npos ? "OP_" + path : path.substr(0, cut + 2) + "OP_" + path.substr(cut + 2);
  }
  const std::string mangled = mangleQualifiedName(package);
  return mangled.empty() ? path : mangled + "::" + path;
}

namespace {

struct Endpoint {
  bool boundary = false;  // the enclosing controller / module itself, or the platform
  int index = kNone;      // instance (controller level) or controller (module level)
};

class Builder {
 public:
  bool visibleStates = false;  // SystemOptions::visibleStates
  bool replay = false;         // SystemOptions::replay: channels too large to enumerate are dynamic
  Builder(const sema::Model& m, const Instantiation& inst, bool timed, DiagnosticEngine& diags)
      : model_(m), inst_(inst), timed_(timed), diags_(diags), s_(std::make_unique<Structure>()) {}

  std::unique_ptr<Structure> run(const Decl& element) {
    const Decl* target = dereference(model_, &element);
    if (!target) {
      diags_.error("SEM2", element.range, "'" + element.name.text + "' does not resolve to an element");
      return nullptr;
    }
    prefix_ = element.kind == ItemKind::Reference ? referenceName(element) : roboToolName(model_, *target);
    if (element.kind == ItemKind::Reference) referenceElement_ = &element;
    s_->elementName = prefix_;
    switch (target->kind) {
      case ItemKind::StateMachine:
      case ItemKind::Operation:
        buildMachineSystem(*static_cast<const ContainerDecl*>(target), enclosingController(element));
        break;
      case ItemKind::Controller:
        buildControllerSystem(*static_cast<const ControllerDecl*>(target));
        break;
      case ItemKind::Module:
        buildModuleSystem(*static_cast<const ModuleDecl*>(target));
        break;
      default:
        diags_.error("SEM2", element.range,
                     "'" + element.name.text + "' is a " + kindName(target->kind) +
                         ": only state machines, operations, controllers and modules have a behaviour to check");
        return nullptr;
    }
    if (!ok_) return nullptr;
    collectShared();
    bindPlatformVariables();
    if (visibleStates) bindEnteredEvents();
    aliasRequiredConstants();
    // Operations read their caller's clocks: one saturation bound for the whole system.
    std::int64_t cap = 1;
    for (const auto& def : s_->defs) cap = std::max(cap, def->clockCap);
    for (auto& def : s_->defs) def->clockCap = cap;
    if (timed_) s_->tockChannel = addChannel("tock", false, {});
    if (!finishAlphabet()) return nullptr;
    return std::move(s_);
  }

 private:
  std::string referenceName(const Decl& ref) {
    // `C1::st`: the reference inside its controller keeps the controller's namespace.
    const Item* parent = model_.parentOf(ref);
    if (const auto* p = as<Decl>(parent)) return roboToolName(model_, *p) + "::" + ref.name.text;
    return roboToolName(model_, ref);
  }

  // --- machines and operations -------------------------------------------------------------

  // The index of the compiled definition. Its slot is taken before the body is compiled: the
  // body may compile the operations it calls, and a call back to this definition (recursion,
  // direct or through them) must name this slot, not whatever is pushed next.
  int compileDef(const ContainerDecl& d, std::string name, const std::vector<const Decl*>* defined,
                 const Decl* operation = nullptr) {
    const int index = static_cast<int>(s_->defs.size());
    s_->defs.emplace_back();  // filled below; a failed build is discarded whole (run: ok_)
    if (operation) opDefs_[operation] = index;
    CompileContext ctx{model_, inst_, diags_, [this, defined](const Decl* callee) {
                         return definedOperation(callee, defined);
                       }};
    auto def = compileMachine(d, std::move(name), ctx);
    if (!def) {
      ok_ = false;
      return 0;
    }
    s_->defs[index] = std::move(def);
    return index;
  }

  int definedOperation(const Decl* callee, const std::vector<const Decl*>* defined) {
    const Decl* op = nullptr;
    if (callee->kind == ItemKind::Operation) {
      op = callee;
    } else if (defined) {
      const auto* sig = as<OpSigDecl>(callee);
      for (const Decl* d : *defined) {
        const auto* od = as<OperationDecl>(d);
        if (od && od->name.text == callee->name.text &&
            (!sig || sig->params.size() == od->params.size()))
          op = od;
      }
    }
    // A definition with no nodes only names its signature, as a function without a body
    // does (docs/decisions.md 11): its calls are visible events, as an undefined operation's.
    if (!op || sema::rules::nodesOf(*static_cast<const ContainerDecl*>(op)).empty()) return kNone;
    if (auto it = opDefs_.find(op); it != opDefs_.end()) return it->second;
    return compileDef(*static_cast<const ContainerDecl*>(op), roboToolName(model_, *op), defined, op);
  }

  // The defs an instance may run: its own and every operation it calls, transitively.
  std::vector<int> reachableDefs(int def) {
    std::vector<int> out{def};
    for (std::size_t i = 0; i < out.size(); ++i)
      for (const Instr& in : s_->defs[out[i]]->code)
        if (in.op == OpCode::CallDefined && std::find(out.begin(), out.end(), in.operation) == out.end())
          out.push_back(in.operation);
    return out;
  }

  int addInstance(std::string name, int def) {
    Instance in;
    in.name = std::move(name);
    in.def = def;
    s_->instances.push_back(std::move(in));
    return static_cast<int>(s_->instances.size()) - 1;
  }

  const sema::Type* eventType(int instance, const std::string& event) {
    for (int d : reachableDefs(s_->instances[instance].def))
      for (const auto& e : s_->defs[d]->events)
        if (e.name == event) return e.type;
    return nullptr;
  }

  bool hasEvent(int instance, const std::string& event) {
    for (const auto& e : s_->defs[s_->instances[instance].def]->events)
      if (e.name == event) return true;
    return false;
  }

  // Visible calls of undefined operations, under the system's own name.
  void bindCalls(int instance) {
    for (int d : reachableDefs(s_->instances[instance].def))
      for (const auto& call : s_->defs[d]->calls)
        s_->instances[instance].calls[call.name] = addChannel(prefix_ + "::" + call.name, false, call.params);
    for (const auto& call : s_->defs[s_->instances[instance].def]->uncalledRequired)
      addChannel(prefix_ + "::" + call.name, false, call.params);
  }

  // A machine named through its controller (`C::stm_ref`, or a machine declared inside C) runs
  // with the operations C defines.
  const std::vector<const Decl*>* enclosingController(const Decl& element) {
    const auto* ctrl = as<ControllerDecl>(model_.parentOf(element));
    if (!ctrl) return nullptr;
    auto* defined = new std::vector<const Decl*>(membersOf(model_, *ctrl).definedOps);
    keepAlive_.emplace_back(defined);
    return defined;
  }

  void buildMachineSystem(const ContainerDecl& machine, const std::vector<const Decl*>* defined) {
    int def = compileDef(machine, prefix_, defined);
    if (!ok_) return;
    int inst = addInstance(prefix_, def);
    if (referenceElement_) s_->instances[inst].reference = referenceElement_;
    for (int d : reachableDefs(def))
      for (const auto& e : s_->defs[d]->events) {
        auto& list = s_->instances[inst].events[e.name];
        if (list.empty())
          list.push_back(Binding{Binding::Kind::Visible, addChannel(prefix_ + "::" + e.name, true, types(e.type)), kNone, {}, kNone});
      }
    bindCalls(inst);
    if (machine.kind == ItemKind::StateMachine) s_->terminateChannel = addChannel(prefix_ + "::terminate", false, {});
  }

  // --- controllers ---------------------------------------------------------------------------

  // Machine events connected to each boundary event of a controller: name → (instance, event).
  using Boundary = std::map<std::string, std::vector<std::pair<int, std::string>>>;

  Boundary addController(const ControllerDecl& ctrl, const std::string& name) {
    Boundary boundary;
    Members members = membersOf(model_, ctrl);
    auto* defined = new std::vector<const Decl*>(members.definedOps);
    keepAlive_.emplace_back(defined);
    std::map<const Decl*, int> endpoints;
    aliasConstants(ctrl);
    for (const auto& item : ctrl.items) {
      const Decl* decl = as<Decl>(item.get());
      const Decl* machine = nullptr;
      if (item->kind == ItemKind::StateMachine) machine = decl;
      if (const auto* r = as<ReferenceDecl>(item.get()); r && r->refKind == RefKind::Sref) machine = dereference(model_, r);
      if (!machine || machine->kind != ItemKind::StateMachine) continue;
      std::string instName = name + "::" + decl->name.text;
      int def = compileDef(*static_cast<const ContainerDecl*>(machine), instName, defined);
      if (!ok_) return boundary;
      endpoints[decl] = addInstance(instName, def);
      if (decl->kind == ItemKind::Reference) s_->instances[endpoints[decl]].reference = decl;
      if (machine != decl) endpoints[machine] = endpoints[decl];
    }
    for (const auto& item : ctrl.items) {
      const auto* cn = as<ConnectionDecl>(item.get());
      if (!cn) continue;
      const Decl* from = model_.target(cn->from);
      const Decl* to = model_.target(cn->to);
      bool fromBoundary = from == &ctrl, toBoundary = to == &ctrl;
      auto fi = endpoints.find(from), ti = endpoints.find(to);
      if ((!fromBoundary && fi == endpoints.end()) || (!toBoundary && ti == endpoints.end())) {
        diags_.error("SEM3", cn->range, "connection endpoint is not a machine of '" + ctrl.name.text + "' or the controller itself");
        ok_ = false;
        continue;
      }
      const std::string& fe = cn->fromEvent.text;
      const std::string& te = cn->toEvent.text;
      if (fromBoundary && toBoundary) continue;
      if (fromBoundary) {
        boundary[fe].emplace_back(ti->second, te);
      } else if (toBoundary) {
        boundary[te].emplace_back(fi->second, fe);
      } else {
        connect(fi->second, fe, ti->second, te, cn->async, name + "::" + cn->name.text);
      }
    }
    return boundary;
  }

  // Constants the controller declares give values to the same-named constants its machines
  // require through interfaces (the controller provides them).
  void aliasConstants(const ControllerDecl& ctrl) {
    std::map<std::string, const Decl*> own;
    for (const auto& item : ctrl.items)
      if (const auto* vl = as<VarList>(item.get()); vl && vl->isConst)
        for (const auto& v : vl->vars) own[v->name.text] = v.get();
    if (own.empty()) return;
    std::function<void(const ContainerDecl&)> visit = [&](const ContainerDecl& c) {
      for (const auto& item : c.items) {
        const auto* ir = as<InterfaceRef>(item.get());
        if (!ir || ir->mode != InterfaceMode::Requires) continue;
        const auto* iface = as<ContainerDecl>(dereference(model_, model_.target(ir->target)));
        if (!iface) continue;
        for (const auto& m : iface->items)
          if (const auto* vl = as<VarList>(m.get()); vl && vl->isConst)
            for (const auto& v : vl->vars)
              if (auto it = own.find(v->name.text); it != own.end()) s_->constantAliases[v.get()] = it->second;
      }
    };
    for (const auto& item : ctrl.items) {
      const Decl* d = as<Decl>(item.get());
      if (const auto* m = as<ContainerDecl>(dereference(model_, d)); m && m->kind == ItemKind::StateMachine) visit(*m);
    }
  }

  void connect(int a, const std::string& ae, int b, const std::string& be, bool async, const std::string& name) {
    if (async) {
      int k = static_cast<int>(s_->bufferTypes.size());
      s_->bufferTypes.push_back(eventType(a, ae));
      s_->bufferNames.push_back(name);
      s_->instances[a].events[ae].push_back(Binding{Binding::Kind::AsyncSend, kNone, kNone, {}, k});
      s_->instances[b].events[be].push_back(Binding{Binding::Kind::AsyncReceive, kNone, kNone, {}, k});
    } else {
      s_->instances[a].events[ae].push_back(Binding{Binding::Kind::Sync, kNone, b, be, kNone});
      s_->instances[b].events[be].push_back(Binding{Binding::Kind::Sync, kNone, a, ae, kNone});
    }
  }

  void bindBoundary(const Boundary& boundary, const std::string& prefix,
                    const std::map<std::string, std::string>* rename) {
    for (const auto& [event, ends] : boundary) {
      std::string visible = event;
      if (rename) {
        auto it = rename->find(event);
        if (it == rename->end()) continue;  // not connected to the platform: hidden
        visible = it->second;
      }
      for (const auto& [inst, ev] : ends)
        s_->instances[inst].events[ev].push_back(
            Binding{Binding::Kind::Visible, addChannel(prefix + "::" + visible, true, types(eventType(inst, ev))), kNone, {}, kNone});
    }
  }

  void buildControllerSystem(const ControllerDecl& ctrl) {
    Boundary b = addController(ctrl, prefix_);
    if (!ok_) return;
    bindBoundary(b, prefix_, nullptr);
    for (std::size_t i = 0; i < s_->instances.size(); ++i) bindCalls(static_cast<int>(i));
    s_->terminateChannel = addChannel(prefix_ + "::terminate", false, {});
  }

  // --- modules -------------------------------------------------------------------------------

  void buildModuleSystem(const ModuleDecl& module) {
    std::map<const Decl*, int> controllers;  // endpoint decl → index in `boundaries`
    std::vector<Boundary> boundaries;
    std::set<const Decl*> platforms;
    for (const auto& item : module.items) {
      const Decl* decl = as<Decl>(item.get());
      if (!decl) continue;
      const Decl* target = dereference(model_, decl);
      if (!target) continue;
      if (target->kind == ItemKind::RoboticPlatform) {
        platforms.insert(decl);
        platforms.insert(target);
        platformVariableOwners_.push_back(target);
      } else if (target->kind == ItemKind::Controller) {
        boundaries.push_back(addController(*static_cast<const ControllerDecl*>(target), prefix_ + "::" + decl->name.text));
        if (!ok_) return;
        controllers[decl] = static_cast<int>(boundaries.size()) - 1;
        controllers[target] = controllers[decl];
      }
    }
    std::vector<std::map<std::string, std::string>> toPlatform(boundaries.size());
    for (const auto& item : module.items) {
      const auto* cn = as<ConnectionDecl>(item.get());
      if (!cn) continue;
      const Decl* from = model_.target(cn->from);
      const Decl* to = model_.target(cn->to);
      bool fromP = platforms.count(from) > 0, toP = platforms.count(to) > 0;
      auto fc = controllers.find(from), tc = controllers.find(to);
      if ((!fromP && fc == controllers.end()) || (!toP && tc == controllers.end())) {
        diags_.error("SEM3", cn->range, "connection endpoint is not a controller or the platform of '" + module.name.text + "'");
        ok_ = false;
        continue;
      }
      if (fromP && toP) continue;
      if (fromP) {
        toPlatform[tc->second][cn->toEvent.text] = cn->fromEvent.text;
      } else if (toP) {
        toPlatform[fc->second][cn->fromEvent.text] = cn->toEvent.text;
      } else {
        const auto& a = boundaries[fc->second];
        const auto& b = boundaries[tc->second];
        auto ai = a.find(cn->fromEvent.text);
        auto bi = b.find(cn->toEvent.text);
        if (ai == a.end() || bi == b.end()) {
          // One controller never takes part: RoboTool's module synchronises the whole channel
          // of both controllers with the buffer (or with each other), so the other side's
          // machines cannot use the event — except that an output into a buffer goes through.
          // (Left unbound, their inputs would take any value, as unconnected ones do.)
          if (ai != a.end())
            for (const auto& [i, e] : ai->second)
              s_->instances[i].events[e].push_back(
                  Binding{cn->async ? Binding::Kind::Discard : Binding::Kind::Blocked, kNone, kNone, {}, kNone});
          if (bi != b.end())
            for (const auto& [j, f] : bi->second)
              s_->instances[j].events[f].push_back(Binding{Binding::Kind::Blocked, kNone, kNone, {}, kNone});
          continue;
        }
        for (const auto& [i, e] : ai->second)
          for (const auto& [j, f] : bi->second)
            connect(i, e, j, f, cn->async, prefix_ + "::" + cn->name.text);
      }
    }
    for (std::size_t k = 0; k < boundaries.size(); ++k) bindBoundary(boundaries[k], prefix_, &toPlatform[k]);
    for (std::size_t i = 0; i < s_->instances.size(); ++i) bindCalls(static_cast<int>(i));
    s_->terminateChannel = kNone;  // hidden at module level (semantics.md §8)
  }

  // A constant an operation requires through an interface is the constant of that name that
  // another machine or operation of the system declares (clocks-ops1: opB requires `x1`,
  // which its caller opA declares).
  void aliasRequiredConstants() {
    std::map<std::string, const Decl*> declared;
    for (const auto& def : s_->defs)
      for (const auto& item : def->decl->items)
        if (const auto* vl = as<VarList>(item.get()); vl && vl->isConst)
          for (const auto& v : vl->vars) declared.emplace(v->name.text, v.get());
    for (const auto& def : s_->defs) {
      if (!def->isOperation) continue;
      for (const auto& item : def->decl->items) {
        const auto* ir = as<InterfaceRef>(item.get());
        if (!ir || ir->mode != InterfaceMode::Requires) continue;
        const auto* iface = as<ContainerDecl>(dereference(model_, model_.target(ir->target)));
        if (!iface) continue;
        for (const auto& m : iface->items)
          if (const auto* vl = as<VarList>(m.get()); vl && vl->isConst)
            for (const auto& v : vl->vars)
              if (auto it = declared.find(v->name.text); it != declared.end() && !s_->constantAliases.count(v.get()))
                s_->constantAliases[v.get()] = it->second;
      }
    }
  }

  // --- shared variables and the alphabet -----------------------------------------------------

  void collectShared() {
    for (const auto& def : s_->defs)
      for (const auto* v : def->sharedVariables)
        if (!s_->sharedSlots.count(v)) {
          s_->sharedSlots[v] = static_cast<int>(s_->shared.size());
          s_->shared.push_back(v);
        }
    s_->sharedUsers.assign(s_->shared.size(), {});
    for (std::size_t i = 0; i < s_->instances.size(); ++i) {
      std::set<int> slots;
      for (int d : reachableDefs(s_->instances[i].def))
        for (const auto* v : s_->defs[d]->sharedVariables) slots.insert(s_->sharedSlots.at(v));
      for (int slot : slots) s_->sharedUsers[slot].push_back(static_cast<int>(i));
    }
  }

  // `…::S::entered` per state and final state of each instance's machine (VS_O__).
  void bindEnteredEvents() {
    s_->enteredChannels.assign(s_->instances.size(), {});
    for (std::size_t i = 0; i < s_->instances.size(); ++i) {
      const MachineDef& def = *s_->defs[s_->instances[i].def];
      auto& row = s_->enteredChannels[i];
      row.assign(def.nodes.size(), kNone);
      if (def.isOperation) continue;
      for (std::size_t n = 0; n < def.nodes.size(); ++n)
        if (def.nodes[n].kind == NodeKind::State || def.nodes[n].kind == NodeKind::Final)
          row[n] = addChannel(s_->instances[i].name + "::" + def.nodes[n].path + "::entered", false, {});
    }
  }

  // Variables a robotic platform of the module provides (`provides I` with variables): the
  // software's writes to them are visible (rp-var-visible: `M::set_reqx.v`).
  void bindPlatformVariables() {
    s_->setChannels.assign(s_->shared.size(), kNone);
    s_->platformInit.assign(s_->shared.size(), nullptr);
    // A variable the platform declares itself, with an initialiser, gives the slot of that name
    // its first value (test8: `var y : nat = 1` in the platform, `y` required by the machines).
    for (const Decl* platform : platformVariableOwners_)
      if (const auto* container = as<ContainerDecl>(platform))
        for (const auto& item : container->items)
          if (const auto* vl = as<VarList>(item.get()); vl && !vl->isConst)
            for (const auto& v : vl->vars)
              for (std::size_t slot = 0; slot < s_->shared.size(); ++slot)
                if (v->init && s_->shared[slot]->name.text == v->name.text) s_->platformInit[slot] = v->init.get();
    for (const Decl* platform : platformVariableOwners_) {
      const auto* container = as<ContainerDecl>(platform);
      if (!container) continue;
      for (const auto& item : container->items) {
        const auto* ir = as<InterfaceRef>(item.get());
        if (!ir || ir->mode != InterfaceMode::Provides) continue;
        const auto* iface = as<ContainerDecl>(dereference(model_, model_.target(ir->target)));
        if (!iface) continue;
        for (const auto& m : iface->items)
          if (const auto* vl = as<VarList>(m.get()); vl && !vl->isConst)
            for (const auto& v : vl->vars) {
              auto slot = s_->sharedSlots.find(v.get());
              if (slot == s_->sharedSlots.end()) continue;
              s_->setChannels[slot->second] =
                  addChannel(prefix_ + "::set_" + v->name.text, false, types(model_.typeOf(*v)));
            }
      }
    }
  }

  static std::vector<const sema::Type*> types(const sema::Type* t) {
    if (!t) return {};
    return {t};
  }

  int addChannel(const std::string& name, bool directional, std::vector<const sema::Type*> components) {
    for (std::size_t i = 0; i < s_->channels.size(); ++i)
      if (s_->channels[i].name == name) return static_cast<int>(i);
    Channel c;
    c.name = name;
    c.directional = directional;
    c.components = std::move(components);
    s_->channels.push_back(std::move(c));
    return static_cast<int>(s_->channels.size()) - 1;
  }

  bool finishAlphabet() {
    std::uint64_t next = 0;
    for (auto& c : s_->channels) {
      std::uint64_t count = c.directional ? 2 : 1;
      c.radix.clear();
      c.dynamic = false;
      if (inst_.domain().kind() == DomainKind::Concrete || replay)
        for (const sema::Type* t : c.components) c.dynamic = c.dynamic || !inst_.domain().carrier(t, nullptr);
      if (c.dynamic) {
        c.base = static_cast<std::uint32_t>(next);
        c.count = 0;
        continue;
      }
      for (const sema::Type* t : c.components) {
        std::string err;
        const auto* values = inst_.domain().carrier(t, &err);
        if (!values) {
          std::string hint;
          std::int64_t lo = 0, hi = 0;
          if (inst_.domain().range(t, lo, hi)) {
            const char* name = t->kind == sema::TypeKind::Nat ? "core_nat" : t->kind == sema::TypeKind::Int ? "core_int" : "core_real";
            hint = "; its bound is {" + std::to_string(lo) + ".." + std::to_string(hi) +
                   "}: give a smaller one, e.g. --set '" + name + "={" + (lo < 0 ? " -2" : "0") + "..10}'";
          }
          diags_.error("SEM4", s_->instances.empty() ? SourceRange{} : s_->defs[0]->decl->name.range,
                       "cannot enumerate the values of channel '" + c.name + "' (" + sema::typeToString(t) + "): " + err + hint);
          return false;
        }
        c.radix.push_back(values->size());
        count *= std::max<std::size_t>(values->size(), 1);
      }
      c.base = static_cast<std::uint32_t>(next);
      c.count = static_cast<std::uint32_t>(count);
      next += count;
      if (next > (1u << 22)) {
        diags_.error("SEM4", s_->defs.empty() ? SourceRange{} : s_->defs[0]->decl->name.range,
                     "the visible alphabet has more than 4 million events (channel '" + c.name +
                         "'); reduce the type bounds (e.g. --set core_int={-2..2})");
        return false;
      }
    }
    return true;
  }

  const sema::Model& model_;
  const Instantiation& inst_;
  bool timed_;
  DiagnosticEngine& diags_;
  std::unique_ptr<Structure> s_;
  std::map<const Decl*, int> opDefs_;
  std::vector<std::unique_ptr<std::vector<const Decl*>>> keepAlive_;
  std::string prefix_;
  std::vector<const Decl*> platformVariableOwners_;  // the module's robotic platforms
  const Decl* referenceElement_ = nullptr;
  bool ok_ = true;
};

}  // namespace

std::unique_ptr<Structure> buildStructure(const sema::Model& model, const Decl& element,
                                          const Instantiation& instantiation, bool timed,
                                          DiagnosticEngine& diags, bool visibleStates, bool replay) {
  Builder b(model, instantiation, timed, diags);
  b.visibleStates = visibleStates;
  b.replay = replay;
  return b.run(element);
}

}  // namespace rc::semantics
