// Section E: modules and connections (M1–M3, Cn1–Cn11, CnType) and the controller's C6.
#include <map>

#include "sema/rules/rules.h"

namespace rc::sema::rules {

using namespace ast;

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// One end of a connection, resolved.
struct End {
  const Name* node;        // as written
  const Name* event;       // as written
  const Decl* item;        // what the node name resolved to (the item in the container)
  const Decl* def;         // the definition behind a reference
  const EventDecl* eventDecl;
};

End endOf(const Model& model, const Name& node, const Name& event) {
  const Decl* item = model.target(node);
  return {&node, &event, item, item ? deref(model, item) : nullptr, as<EventDecl>(model.target(event))};
}

bool isMachine(const Decl* d) { return d && d->kind == ItemKind::StateMachine; }
bool isController(const Decl* d) { return d && d->kind == ItemKind::Controller; }
bool isPlatform(const Decl* d) { return d && d->kind == ItemKind::RoboticPlatform; }

bool directMember(const ContainerDecl& c, const Decl* d) {
  for (const auto& item : c.items)
    if (item.get() == d) return true;
  return false;
}

std::string endText(const End& e) { return e.event->text + " on " + e.node->text; }

// Connections have no name in the concrete syntax: "from A on e to B on f".
std::string describe(const ConnectionDecl& k) {
  return "from " + k.from.text + " on " + k.fromEvent.text + " to " + k.to.text + " on " + k.toEvent.text;
}

struct ConnectionCheck {
  const Model& model;
  Reporter& report;

  // Cn10: the event belongs to the endpoint. Only checked when both resolved.
  void checkEventOwner(const ConnectionDecl& k, const End& e, bool isFrom) {
    const auto* def = as<ContainerDecl>(e.def);
    if (!def || !e.eventDecl) return;
    for (const auto* ev : eventsOf(model, *def))
      if (ev == e.eventDecl) return;
    (void)k;
    report.error("Cn10", e.event->range,
                 std::string("The ") + (isFrom ? "efrom" : "eto") + "-event of a connection must be an event of its " +
                     (isFrom ? "from" : "to") + "-node, but " + e.event->text + " is not an event of " +
                     e.node->text);
  }

  // Cn4 (broadcast agreement) and CnType.
  void checkEvents(const ConnectionDecl& k, const End& a, const End& b, bool inController) {
    if (!a.eventDecl || !b.eventDecl) return;
    if (a.eventDecl->broadcast != b.eventDecl->broadcast) {
      report.error("Cn4", k.range,
                   "the connection " + describe(k) + " links a broadcast and a non-broadcast event (" +
                       endText(a) + ", " + endText(b) + "); both must be broadcast or neither");
    } else if (a.eventDecl->broadcast) {
      bool sameKind = inController ? isMachine(a.def) && isMachine(b.def)
                                   : isController(a.def) && isController(b.def);
      if (sameKind)
        report.error("Cn4", k.range,
                     "the broadcast connection " + describe(k) + " links two " +
                         (inController ? "state machines" : "controllers") +
                         "; a broadcast connection should be a relay between different constructs");
    }
    const Type* ta = model.typeOf(*a.eventDecl);
    const Type* tb = model.typeOf(*b.eventDecl);
    if (ta && tb && !typesMatch(ta, tb)) {
      Diagnostic* d = report.error("CnType", k.range,
                                   "The events " + endText(a) + " and " + endText(b) +
                                       " have incompatible types (" + typeName(ta) + " and " +
                                       typeName(tb) + ")");
      note(d, a.eventDecl->name.range, a.event->text + " is declared here");
      note(d, b.eventDecl->name.range, b.event->text + " is declared here");
    }
  }

  // M3 / C6: each endpoint event is connected at most once.
  using EndKey = std::pair<const Decl*, std::string>;
  void checkDuplicate(std::map<EndKey, const ConnectionDecl*>& seen, const ConnectionDecl& k,
                      const End& e, const char* code) {
    if (!e.item) return;
    auto [it, inserted] = seen.emplace(EndKey{e.item, e.event->text}, &k);
    if (inserted || it->second == &k) return;
    Diagnostic* d = report.error(code, e.event->range, endText(e) + " already has a connection");
    note(d, it->second->range, "the other connection is " + describe(*it->second));
  }

  void checkModule(const ModuleDecl& m) {
    // M1.
    std::vector<const Decl*> platforms, controllers;
    for (const auto& item : m.items) {
      const auto* r = as<ReferenceDecl>(item.get());
      if (isa<RoboticPlatformDecl>(*item) || (r && r->refKind == RefKind::Rref))
        platforms.push_back(static_cast<const Decl*>(item.get()));
      if (isa<ControllerDecl>(*item) || (r && r->refKind == RefKind::Cref))
        controllers.push_back(static_cast<const Decl*>(item.get()));
      if (isa<StateMachineDecl>(*item) || (r && r->refKind == RefKind::Sref))
        report.error("M1", static_cast<const Decl*>(item.get())->name.range,
                     "module " + m.name.text + " cannot contain a state machine directly; put " +
                         static_cast<const Decl*>(item.get())->name.text + " in a controller");
    }
    if (platforms.size() != 1) {
      Diagnostic* d = report.error("M1", platforms.size() > 1 ? platforms[1]->name.range : m.name.range,
                                   "module " + m.name.text + " must have exactly one robotic platform (it has " +
                                       std::to_string(platforms.size()) + ")");
      if (platforms.size() > 1) note(d, platforms[0]->name.range, "the first robotic platform is here");
    }
    if (controllers.empty())
      report.error("M1", m.name.range, "module " + m.name.text + " must have at least one controller");

    // M2.
    const auto* platform = platforms.size() == 1 ? as<RoboticPlatformDecl>(deref(model, platforms[0])) : nullptr;
    if (platform) {
      auto vars = variablesOf(model, *platform, {InterfaceMode::Provides, InterfaceMode::Uses});
      auto ops = ownOpSigs(*platform);
      for (const auto* o : interfaceOpSigs(model, *platform, {InterfaceMode::Provides, InterfaceMode::Uses}))
        ops.push_back(o);
      for (const Decl* ci : controllers) {
        const auto* c = as<ControllerDecl>(deref(model, ci));
        if (!c) continue;
        std::vector<std::string> missingVars, missingOps;
        for (const auto* v : interfaceVariables(model, *c, {InterfaceMode::Requires})) {
          bool ok = false;
          for (const auto* w : vars)
            ok = ok || (w->name.text == v->name.text && typesMatch(model.typeOf(*v), model.typeOf(*w)));
          if (!ok) missingVars.push_back(v->name.text);
        }
        for (const auto* o : interfaceOpSigs(model, *c, {InterfaceMode::Requires})) {
          bool ok = false;
          for (const auto* p : ops) ok = ok || opSigsMatch(*o, *p);
          if (!ok) missingOps.push_back(o->name.text);
        }
        if (!missingVars.empty())
          report.error("M2", ci->name.range,
                       m.name.text + " does not provide all variables required by " + c->name.text +
                           " (missing variables: " + joinNames(missingVars) + "); the platform " +
                           platform->name.text + " must declare or provide them");
        if (!missingOps.empty())
          report.error("M2", ci->name.range,
                       m.name.text + " does not provide all operations required by " + c->name.text +
                           " (missing operations: " + joinNames(missingOps) + "); the platform " +
                           platform->name.text + " must declare or provide them");
      }
    }

    std::map<EndKey, const ConnectionDecl*> seen;
    for (const auto& item : m.items) {
      const auto* k = as<ConnectionDecl>(item.get());
      if (!k) continue;
      End from = endOf(model, k->from, k->fromEvent), to = endOf(model, k->to, k->toEvent);
      // Cn1.
      for (const End* e : {&from, &to})
        if (e->item && !directMember(m, e->item))
          report.error("Cn1", e->node->range,
                       "Connections of a module must associate only its robotic platform and its "
                       "controllers, but " + e->node->text + " is not one of them");
      // Cn2.
      if ((isPlatform(from.def) || isPlatform(to.def)) && !k->async)
        report.error("Cn2", k->range,
                     "The connection between event " + endText(from) + " and event " + endText(to) +
                         " must be asynchronous: add ( _async ), since it involves a robotic platform");
      checkEventOwner(*k, from, true);
      checkEventOwner(*k, to, false);
      checkEvents(*k, from, to, false);
      // M3: duplicate targets only; a platform event may feed several controllers.
      checkDuplicate(seen, *k, to, "M3");
      checkControllerSide(*k, from, to);
    }
  }

  static bool opSigsMatch(const OpSigDecl& wanted, const OpSigDecl& offered) {
    return wanted.name.text == offered.name.text && wanted.params.size() == offered.params.size();
  }

  // Cn5–Cn7: a module connection at a controller agrees with the controller's own connections
  // for that event.
  void checkControllerSide(const ConnectionDecl& k, const End& from, const End& to) {
    for (const End* side : {&from, &to}) {
      const auto* c = as<ControllerDecl>(side->def);
      if (!c) continue;
      bool into = side == &to;
      for (const auto& item : c->items) {
        const auto* inner = as<ConnectionDecl>(item.get());
        if (!inner) continue;
        bool innerFromC = model.target(inner->from) == c && inner->fromEvent.text == side->event->text;
        bool innerToC = model.target(inner->to) == c && inner->toEvent.text == side->event->text;
        if (!innerFromC && !innerToC) continue;
        Diagnostic* d = nullptr;
        if (k.mult) {
          if (!inner->mult)
            d = report.error("Cn5", k.range,
                             "the connection " + describe(k) + " is bidirectional, so the connection " +
                                 describe(*inner) + " of " + side->event->text + " inside controller " +
                                 c->name.text + " must be bidirectional too");
        } else if (into) {
          if (inner->mult || !innerFromC)
            d = report.error("Cn6", k.range,
                             "the connection " + describe(k) + " goes into " + endText(*side) +
                                 ", so the connection " + describe(*inner) + " inside controller " +
                                 c->name.text + " must be unidirectional and start at " + c->name.text);
        } else if (inner->mult || !innerToC) {
          d = report.error("Cn7", k.range,
                           "the connection " + describe(k) + " comes out of " + endText(*side) +
                               ", so the connection " + describe(*inner) + " inside controller " +
                               c->name.text + " must be unidirectional and end at " + c->name.text);
        }
        note(d, inner->range, "the controller's connection is here");
      }
    }
  }

  void checkController(const ControllerDecl& c) {
    std::map<EndKey, const ConnectionDecl*> seen;
    for (const auto& item : c.items) {
      const auto* k = as<ConnectionDecl>(item.get());
      if (!k) continue;
      End from = endOf(model, k->from, k->fromEvent), to = endOf(model, k->to, k->toEvent);
      // Cn3.
      for (const End* e : {&from, &to}) {
        if (!e->item || e->item == &c) continue;
        bool machine = directMember(c, e->item) &&
                       (isa<StateMachineDecl>(*e->item) ||
                        (isa<ReferenceDecl>(*e->item) &&
                         static_cast<const ReferenceDecl*>(e->item)->refKind == RefKind::Sref));
        if (!machine)
          report.error("Cn3", e->node->range,
                       "the endpoints of a connection in controller " + c.name.text +
                           " must be the controller itself or its state machines, but " + e->node->text +
                           " is neither");
      }
      checkEventOwner(*k, from, true);
      checkEventOwner(*k, to, false);
      checkEvents(*k, from, to, true);
      checkDuplicate(seen, *k, from, "C6");
      checkDuplicate(seen, *k, to, "C6");
      // Cn11.
      if (k->async && isMachine(from.def) && isMachine(to.def))
        report.warning("Cn11", k->range,
                       "the asynchronous connection " + describe(*k) +
                           " between two state machines: _async has no semantics there yet");
      if (!k->mult) checkDirections(c, *k, from, to);
    }
  }

  // Cn8 / Cn9: a unidirectional connection agrees with how the machines communicate.
  void checkDirections(const ControllerDecl& c, const ConnectionDecl& k, const End& from, const End& to) {
    if (const auto* s = as<StateMachineDecl>(to.def)) {
      CommUse use = findCommunication(model, *s, &c, to.event->text, Direction::Output);
      if (use.found) {
        Diagnostic* d = report.error(
            "Cn8", k.range,
            to.event->text + " on " + s->name.text + " is used as the end of a unidirectional connection, but " +
                s->name.text + " outputs on " + to.event->text +
                (use.via ? " via the operation " + use.via->name.text : std::string()));
        note(d, use.where, "the output is here");
      }
    }
    if (const auto* s = as<StateMachineDecl>(from.def)) {
      CommUse use = findCommunication(model, *s, &c, from.event->text, Direction::Input);
      if (use.found) {
        Diagnostic* d = report.error(
            "Cn9", k.range,
            from.event->text + " on " + s->name.text + " is used as the start of a unidirectional connection, but " +
                s->name.text + " receives input on " + from.event->text +
                (use.via ? " via the operation " + use.via->name.text : std::string()));
        note(d, use.where, "the input is here");
      }
    }
  }
};

}  // namespace

void checkConnections(const Model& model, Reporter& report) {
  ConnectionCheck check{model, report};
  forEachElement(model, [&](const ContainerDecl& c) {
    if (const auto* m = as<ModuleDecl>(&c)) check.checkModule(*m);
    if (const auto* ctrl = as<ControllerDecl>(&c)) check.checkController(*ctrl);
  });
}

}  // namespace rc::sema::rules
