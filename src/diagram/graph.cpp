// From the model to the Graph of one element: states and junctions with their transitions (state
// machines, operations), blocks and connections (controllers, modules), and the side box.
// GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string&&` (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <map>
#include <set>
#include <unordered_map>

#include "diagram/diagram.h"
#include "syntax/printer.h"

namespace rc::diagram {

using namespace ast;

namespace {

std::string qualified(const sema::Model& model, const Decl& d) {
  auto it = model.qualifiedName.find(&d);
  return it == model.qualifiedName.end() ? d.name.text : it->second;
}

void collectElements(const sema::Model& model, const Item& item, std::vector<Element>& out) {
  const auto* c = as<ContainerDecl>(&item);
  if (!c) return;
  Element e;
  e.decl = c;
  bool drawn = true;
  switch (c->kind) {
    case ItemKind::StateMachine: e.kind = ElementKind::StateMachine; break;
    case ItemKind::Operation: e.kind = ElementKind::Operation; break;
    case ItemKind::Controller: e.kind = ElementKind::Controller; break;
    case ItemKind::Module: e.kind = ElementKind::Module; break;
    default: drawn = false;
  }
  if (!drawn || c->name.text.empty()) return;
  e.qualifiedName = qualified(model, *c);
  out.push_back(e);
  // Machines and operations defined inside a controller have diagrams of their own.
  if (c->kind == ItemKind::Controller)
    for (const auto& i : c->items) collectElements(model, *i, out);
}

// A statement on one line, for actions and labels.
std::string stmtText(const Stmt* s) { return s ? printStmt(*s) : std::string(); }

class GraphBuilder {
 public:
  GraphBuilder(const sema::Model& model, Graph& g) : model_(model), g_(g) {}

  // ---- state machines and operations

  void machine(const ContainerDecl& m, ElementKind kind) {
    std::string qn = qualified(model_, m);
    g_.id = std::string(kindWord(kind)) + ":" + qn;
    g_.title = std::string(kindWord(kind)) + " " + m.name.text;
    if (const auto* op = as<OperationDecl>(&m)) {
      std::string sig = m.name.text + "(";
      for (size_t i = 0; i < op->params.size(); ++i) {
        if (i) sig += ", ";
        sig += op->params[i]->name.text;
        if (op->params[i]->type) sig += " : " + printType(*op->params[i]->type);
      }
      g_.title = std::string(kindWord(kind)) + " " + sig + ")";
    }
    sideBox(m);
    nodesOf(m, -1);
    transitionsOf(m);
  }

  // ---- controllers and modules

  void composition(const ContainerDecl& c, ElementKind kind) {
    std::string qn = qualified(model_, c);
    g_.id = std::string(kindWord(kind)) + ":" + qn;
    g_.title = std::string(kindWord(kind)) + " " + c.name.text;
    sideBox(c);
    std::unordered_map<std::string, int> byName;  // endpoint name → node
    for (const auto& ip : c.items) {
      const Item* i = ip.get();
      Node n;
      n.kind = NodeKind::Block;
      if (const auto* r = as<ReferenceDecl>(i)) {
        const char* word = r->refKind == RefKind::Sref    ? "stm"
                           : r->refKind == RefKind::Cref  ? "controller"
                           : r->refKind == RefKind::Rref  ? "robotic platform"
                                                          : "operation";
        n.id = "block:" + qualified(model_, *r);
        n.name = r->name.text;
        n.lines.push_back(std::string("«") + word + "» " + r->target.str());
        byName[r->name.text] = add(std::move(n));
      } else if (const auto* d = as<ContainerDecl>(i)) {
        const char* word = d->kind == ItemKind::StateMachine      ? "stm"
                           : d->kind == ItemKind::Operation       ? "operation"
                           : d->kind == ItemKind::Controller      ? "controller"
                           : d->kind == ItemKind::RoboticPlatform ? "robotic platform"
                                                                  : nullptr;
        if (!word) continue;
        n.id = "block:" + qualified(model_, *d);
        n.name = d->name.text;
        n.lines.push_back(std::string("«") + word + "»");
        byName[d->name.text] = add(std::move(n));
      }
    }
    size_t index = 0;
    for (const auto& ip : c.items) {
      const auto* conn = as<ConnectionDecl>(ip.get());
      if (!conn) continue;
      size_t k = index++;
      auto endpoint = [&](const Name& who, const Name& event) -> int {
        auto it = byName.find(who.text);
        if (it != byName.end()) return it->second;
        // The element's own boundary (a controller's connections to the outside): a port per event.
        std::string key = "port " + who.text + "." + event.text;
        auto pit = byName.find(key);
        if (pit != byName.end()) return pit->second;
        Node p;
        p.kind = NodeKind::Port;
        p.id = "port:" + qn + "::" + event.text;
        p.name = event.text;
        if (who.text != c.name.text) p.name = who.text + "." + event.text;
        return byName[key] = add(std::move(p));
      };
      Edge e;
      e.id = "connection:" + qn + "::" + (conn->name.text.empty() ? "c" + std::to_string(k) : conn->name.text);
      e.from = endpoint(conn->from, conn->fromEvent);
      e.to = endpoint(conn->to, conn->toEvent);
      e.fullLabel = conn->fromEvent.text == conn->toEvent.text ? conn->fromEvent.text
                                                                : conn->fromEvent.text + " → " + conn->toEvent.text;
      e.label = elide(e.fullLabel);
      e.dashed = conn->async;
      e.bidirectional = conn->mult;
      if (e.fullLabel == e.label) e.fullLabel.clear();
      g_.edges.push_back(std::move(e));
    }
  }

 private:
  int add(Node n) {
    g_.nodes.push_back(std::move(n));
    return static_cast<int>(g_.nodes.size()) - 1;
  }

  static bool isNode(const Item& i) {
    switch (i.kind) {
      case ItemKind::State:
      case ItemKind::Initial:
      case ItemKind::Junction:
      case ItemKind::Final:
      case ItemKind::Probabilistic: return true;
      default: return false;
    }
  }

  // The states and junctions of `container`, which is `depth` composites deep.
  void nodesOf(const ContainerDecl& container, int parent, int depth = 0) {
    for (const auto& ip : container.items) {
      const Item& i = *ip;
      if (!isNode(i)) continue;
      const auto& d = static_cast<const Decl&>(i);
      Node n;
      n.parent = parent;
      n.name = d.name.text;
      std::string qn = qualified(model_, d);
      switch (i.kind) {
        case ItemKind::State: n.kind = NodeKind::State; break;
        case ItemKind::Initial: n.kind = NodeKind::Initial; break;
        case ItemKind::Junction: n.kind = NodeKind::Junction; break;
        case ItemKind::Final: n.kind = NodeKind::Final; break;
        default: n.kind = NodeKind::Probabilistic; break;
      }
      n.id = (n.kind == NodeKind::State ? "state:" : "node:") + qn;
      const auto* s = as<StateDecl>(&i);
      if (s) {
        std::string full;
        for (const auto& sp : s->items) {
          const auto* a = as<StateAction>(sp.get());
          if (!a) continue;
          const char* word = a->actionKind == ActionKind::Entry    ? "entry "
                             : a->actionKind == ActionKind::During ? "during "
                                                                   : "exit ";
          std::string line = word + stmtText(a->body.get());
          std::string shown = elide(line);
          if (shown != line) full += (full.empty() ? "" : "\n") + line;
          n.lines.push_back(std::move(shown));
        }
        n.tooltip = full;
        for (const auto& sp : s->items)
          if (isNode(*sp)) n.composite = true;
        if (n.composite && depth >= kMaxDrawnNesting) {
          // Too deep to draw its inside (diagram.h); its transitions inside are left out too.
          n.composite = false;
          n.lines.push_back("(states inside not drawn: nested more than " + std::to_string(kMaxDrawnNesting) +
                            " deep)");
        }
      }
      int index = add(std::move(n));
      nodeOf_[&d] = index;
      if (s && g_.nodes[index].composite) nodesOf(*s, index, depth + 1);
    }
  }

  void transitionsOf(const ContainerDecl& container) {
    for (const auto& ip : container.items) {
      if (const auto* t = as<TransitionDecl>(ip.get())) transition(*t);
      if (const auto* s = as<StateDecl>(ip.get())) transitionsOf(*s);
    }
  }

  int endpoint(const Name& n, const ContainerDecl* scope) {
    if (const Decl* d = model_.target(n)) {
      auto it = nodeOf_.find(d);
      if (it != nodeOf_.end()) return it->second;
    }
    // Unresolved (a model with errors): the node of that name in the same container.
    if (scope)
      for (const auto& ip : scope->items)
        if (isNode(*ip) && static_cast<const Decl&>(*ip).name.text == n.text) {
          auto it = nodeOf_.find(static_cast<const Decl*>(ip.get()));
          if (it != nodeOf_.end()) return it->second;
        }
    return -1;
  }

  void transition(const TransitionDecl& t) {
    const auto* scope = as<ContainerDecl>(model_.parentOf(t));
    Edge e;
    e.id = "transition:" + qualified(model_, t);
    e.from = endpoint(t.from, scope);
    e.to = endpoint(t.to, scope);
    if (e.from < 0 || e.to < 0) return;
    // trigger #C [condition] <{deadline} / action, or p{probability} for probabilistic choices.
    std::string text;
    auto part = [&](const std::string& s) {
      if (s.empty()) return;
      if (!text.empty()) text += ' ';
      text += s;
    };
    if (t.trigger) part(printCommunication(*t.trigger));
    if (t.probability) part("p{" + printExpr(*t.probability) + "}");
    for (const auto& r : t.resets) part("#" + r.text);
    if (t.deadline) part("<{" + printExpr(*t.deadline) + "}");
    if (t.conditionElse) part("[else]");
    if (t.condition) part("[" + printExpr(*t.condition) + "]");
    if (t.action) part("/ " + stmtText(t.action.get()));
    e.label = elide(text);
    e.fullLabel = t.name.text + (text.empty() ? "" : ": " + text);
    g_.edges.push_back(std::move(e));
  }

  void sideBox(const ContainerDecl& c) {
    std::map<std::string, std::vector<std::string>> sections;
    std::vector<std::string> order = {"parameters", "interfaces", "var", "const", "clock", "event", "operations"};
    if (const auto* op = as<OperationDecl>(&c))
      for (const auto& p : op->params)
        sections["parameters"].push_back(elide(p->name.text + (p->type ? " : " + printType(*p->type) : "")));
    for (const auto& ip : c.items) {
      const Item* i = ip.get();
      if (const auto* vl = as<VarList>(i)) {
        for (const auto& v : vl->vars) {
          std::string line = v->name.text;
          if (v->type) line += " : " + printType(*v->type);
          if (v->init) line += " = " + printExpr(*v->init);
          sections[vl->isConst ? "const" : "var"].push_back(elide(line));
        }
      } else if (const auto* ck = as<ClockDecl>(i)) {
        sections["clock"].push_back(ck->name.text);
      } else if (const auto* ev = as<EventDecl>(i)) {
        std::string line = (ev->broadcast ? "broadcast " : "") + ev->name.text;
        if (ev->type) line += " : " + printType(*ev->type);
        sections["event"].push_back(elide(line));
      } else if (const auto* ir = as<InterfaceRef>(i)) {
        const char* word = ir->mode == InterfaceMode::Uses       ? "uses "
                           : ir->mode == InterfaceMode::Provides ? "provides "
                                                                 : "requires ";
        sections["interfaces"].push_back(elide(word + ir->target.str()));
      } else if (const auto* os = as<OpSigDecl>(i)) {
        std::string line = os->name.text + "(";
        for (size_t k = 0; k < os->params.size(); ++k) {
          if (k) line += ", ";
          line += os->params[k]->name.text;
          if (os->params[k]->type) line += " : " + printType(*os->params[k]->type);
        }
        sections["operations"].push_back(elide(line + ")"));
      }
    }
    for (const auto& h : order)
      if (auto it = sections.find(h); it != sections.end()) g_.side.push_back({h, it->second});
  }

  const sema::Model& model_;
  Graph& g_;
  std::unordered_map<const Decl*, int> nodeOf_;
};

}  // namespace

const char* kindWord(ElementKind k) {
  switch (k) {
    case ElementKind::StateMachine: return "stm";
    case ElementKind::Operation: return "operation";
    case ElementKind::Controller: return "controller";
    case ElementKind::Module: return "module";
  }
  return "?";
}

std::vector<Element> listElements(const sema::Model& model) {
  std::vector<Element> out;
  for (const auto& f : model.files) {
    if (f->isAssertions || model.isBuiltin(f.get())) continue;
    for (const auto& i : f->items) collectElements(model, *i, out);
  }
  // File names: the qualified name with dots; a name used twice gets -2, -3, …
  std::set<std::string> used;
  for (auto& e : out) {
    std::string base;
    for (size_t i = 0; i < e.qualifiedName.size(); ++i) {
      if (e.qualifiedName.compare(i, 2, "::") == 0) {
        base += '.';
        ++i;
      } else {
        base += e.qualifiedName[i];
      }
    }
    std::string name = base + ".svg";
    for (int k = 2; !used.insert(name).second; ++k) name = base + "-" + std::to_string(k) + ".svg";
    e.fileName = name;
  }
  return out;
}

Graph buildGraph(const sema::Model& model, const Element& element) {
  Graph g;
  GraphBuilder b(model, g);
  if (element.kind == ElementKind::StateMachine || element.kind == ElementKind::Operation)
    b.machine(*element.decl, element.kind);
  else
    b.composition(*element.decl, element.kind);
  // Ids stay unique in a model that repeats a name (a Uniq warning): later ones get -2, -3, …
  std::set<std::string> ids = {g.id};
  auto unique = [&](std::string& id) {
    std::string base = id;
    for (int k = 2; !ids.insert(id).second; ++k) id = base + "-" + std::to_string(k);
  };
  for (auto& n : g.nodes) unique(n.id);
  for (auto& e : g.edges) unique(e.id);
  return g;
}

}  // namespace rc::diagram
