#include "verify/model_resolver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "verify/target.h"
#include "semantics/members.h"
#include "semantics/system_build.h"
#include "semantics/value.h"

namespace rc::verify {

std::string channelOfEvent(std::string_view event, std::vector<std::string>* fields) {
  std::size_t scope = event.rfind("::");
  std::size_t dot = event.find('.', scope == std::string_view::npos ? 0 : scope + 2);
  if (dot == std::string_view::npos) return std::string(event);
  if (fields)
    for (auto part : semantics::splitOutsideBrackets(event.substr(dot + 1), '.')) fields->emplace_back(part);
  return std::string(event.substr(0, dot));
}

namespace {

// A field of an event name as a CSP value: numbers and booleans as such, anything else (`in`,
// `Pkg_Enum_Lit`, `(1, 2)`) as a name whose text prints back to the same spelling.
csp::Value fieldValue(const std::string& text);

// The comma-separated items of `(…)`, `<…>` or `{…}` (text without the brackets).
std::vector<csp::Value> itemsOf(const std::string& inner) {
  std::vector<csp::Value> items;
  if (inner.empty()) return items;
  for (auto part : semantics::splitOutsideBrackets(inner, ',')) items.push_back(fieldValue(std::string(part)));
  return items;
}

// Tuples, sequences and sets as values, so that `c!(1, 0)` and `{| c.(1, 0) |}` in a csp block
// meet the model's `c.(1, 0)` (AlphaAlgorithm's `receive : ID * ID`).
csp::Value fieldValue(const std::string& text) {
  if (text.size() >= 2) {
    const std::string inner = text.substr(1, text.size() - 2);
    if (text.front() == '(' && text.back() == ')') return csp::Value::tuple(itemsOf(inner));
    if (text.front() == '<' && text.back() == '>') return csp::Value::seq(itemsOf(inner));
    if (text.front() == '{' && text.back() == '}') return csp::Value::set(itemsOf(inner));
  }
  // A string (`"ab"`, as toEventString writes one) is a CSPM string, so that `e!"ab"` meets it.
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') return csp::Value::string(text.substr(1, text.size() - 2));
  // Inside a tuple, set or sequence a dotted item is a constructor with its fields
  // (`(q_Cmd_go.1, 2)`: an enumeration literal with parameters), as CSP reads it.
  if (auto parts = semantics::splitOutsideBrackets(text, '.'); parts.size() > 1 && !std::isdigit(static_cast<unsigned char>(text[0])) && text[0] != '-') {
    std::vector<csp::Value> fields;
    for (auto part : parts) fields.push_back(fieldValue(std::string(part)));
    return csp::Value::dot(std::move(fields));
  }
  if (text == "true") return csp::Value::boolean(true);
  if (text == "false") return csp::Value::boolean(false);
  bool numeric = !text.empty();
  for (std::size_t i = 0; i < text.size(); ++i)
    if (!(std::isdigit(static_cast<unsigned char>(text[i])) || (i == 0 && text[i] == '-' && text.size() > 1)))
      numeric = false;
  if (numeric) return csp::Value::integer(std::stoll(text));
  return csp::Value::name(text);
}

// The element processes of RoboTool's CSP. `FVS__` is `VS__` (`VS__ = FVS__`); `HEXT__` and
// `HUP__` are `O__` with the shared variables' external writes and `share__` blocked, events that
// robochart's `O__` does not offer (machine_parts.h), so they are `O__`. `AS_O__` ("O version
// with visible assignments") RoboTool generates for modules only, with the same body as the
// module's `O__` (navigation csp-gen, defs/Turtlebot.csp).
const char* const kProcessSuffixes[] = {"::O__", "::D__", "::VS_O__", "::VS__", "::FVS__", "::HEXT__", "::HUP__",
                                        "::AS_O__"};

// RoboTool's processes with the memory or clock traffic visible, which robochart's semantics
// does not produce (docs/semantics-notes.md, "RoboTool's machine parts in csp blocks").
const char* const kInnerSuffixes[] = {"::Behaviour", "::IteratedBehaviour", "::MachineBody", "::Stateful",
                                      "::IteratedStateful", "::STM", "::Behaviour_VS_O", "::MachineBody_VS_O",
                                      "::Stateful_VS_O", "::STM_VS_O", "::IteratedStateful_VS_O"};

bool isVisibleStatesProcess(std::string_view name) {
  return name.ends_with("::VS_O__") || name.ends_with("::VS__") || name.ends_with("::FVS__");
}

void collectConstants(const sema::Model& model, const ast::Decl* d, std::vector<const ast::VarDecl*>& out,
                      std::vector<const ast::Decl*>& seen);

}  // namespace

ModelResolver::ModelResolver(const sema::Project& project, BuildRequest base) : project_(project), base_(std::move(base)) {
  indexElements();
}

ModelResolver::~ModelResolver() = default;

std::vector<std::string> ModelResolver::valueWarnings() const {
  std::vector<std::string> out;
  collectOutOfBoundsWarnings(project_.sources, keep_, out);
  return out;
}

void ModelResolver::indexElements() {
  const sema::Model& model = project_.model;
  for (const auto& [decl, qualified] : model.qualifiedName) {
    if (!decl || !isBehaviouralElement(*decl)) continue;
    if (model.isBuiltin(model.fileOf.count(decl) ? model.fileOf.at(decl) : nullptr)) continue;
    elements_[semantics::roboToolName(model, *decl)] = decl;
  }
}

const ast::Decl* ModelResolver::elementNamed(std::string_view name) {
  auto it = elements_.find(name);
  return it == elements_.end() ? nullptr : it->second;
}

const std::vector<std::string>* ModelResolver::eventsOf(const ast::Decl* element) {
  if (auto it = events_.find(element); it != events_.end()) return &it->second;
  BuildRequest request = base_;
  request.element = element;
  request.observedClock = nullptr;
  BuiltSystem built = buildElementSystem(project_, request);
  warnings_.insert(warnings_.end(), built.warnings.begin(), built.warnings.end());
  if (!built.system) return nullptr;
  std::vector<std::string>& names = events_[element];
  for (check::EventId e = 0; e < built.system->eventCount(); ++e) {
    std::string_view n = built.system->eventName(e);
    if (n != "tock") names.emplace_back(n);
  }
  return &names;
}

const std::vector<std::string>* ModelResolver::visibleStateEventsOf(const ast::Decl* element) {
  if (auto it = enteredEvents_.find(element); it != enteredEvents_.end()) return &it->second;
  BuildRequest request = base_;
  request.element = element;
  request.observedClock = nullptr;
  request.visibleStates = true;
  BuiltSystem built = buildElementSystem(project_, request);
  if (!built.system) return nullptr;
  std::vector<std::string>& names = enteredEvents_[element];
  for (check::EventId e = 0; e < built.system->eventCount(); ++e) {
    std::string_view n = built.system->eventName(e);
    if (n.ends_with("::entered")) names.emplace_back(n);
  }
  return &names;
}

std::vector<std::string> ModelResolver::channelNames() {
  std::vector<std::string> out;
  std::vector<std::vector<csp::Value>> ignored;
  for (const auto& [name, decl] : elements_) {
    const auto* events = eventsOf(decl);
    if (!events) continue;
    for (const auto& e : *events) {
      std::string ch = channelOfEvent(e);
      if (out.empty() || out.back() != ch) out.push_back(ch);
    }
    // RoboTool declares a machine's `…::S::entered` channels whether or not a csp block uses
    // VS_O__, so FDR's `Events` has them: `P \ Events` hides them too.
    const ast::Decl* machine = semantics::dereference(project_.model, decl);
    if (machine && machine->kind == ast::ItemKind::StateMachine)
      if (const auto* entered = visibleStateEventsOf(decl)) out.insert(out.end(), entered->begin(), entered->end());
  }
  // RoboTool declares the memory and clock channels of every machine too (machine_parts.h).
  for (const MachineParts& p : machineParts()) {
    for (const auto& v : p.variables)
      for (std::string_view k : {"get_", "set_", "set_EXT_"})
        if (k != "set_EXT_" || v.shared) out.push_back(p.element + "::" + std::string(k) + v.decl->name.text);
    if (base_.timed)
      for (const auto& c : p.clocks)
        out.push_back(p.element + "::" + (c.scope.empty() ? "" : c.scope + "::") + "get_CLID_" + c.name);
  }
  if (base_.timed) out.push_back("tock");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool ModelResolver::channelEvents(std::string_view name, std::vector<std::vector<csp::Value>>& out) {
  if (name == "tock") {
    if (!base_.timed) return false;
    out = {{}};
    return true;
  }
  // `Pkg::Stm::S::entered` (VS_O__): an event of the element's visible-states alphabet.
  if (name.ends_with("::entered")) {
    for (std::size_t cut = name.rfind("::", name.size() - 10); cut != std::string_view::npos && cut > 0;
         cut = name.rfind("::", cut - 1)) {
      const ast::Decl* element = elementNamed(name.substr(0, cut));
      if (!element) continue;
      const auto* events = visibleStateEventsOf(element);
      if (events && std::find(events->begin(), events->end(), name) != events->end()) {
        out = {{}};
        return true;
      }
      return false;
    }
    return false;
  }
  if (partChannelEvents(name, out)) return true;
  // The channel's element is its name without the last `::part`.
  std::size_t scope = name.rfind("::");
  if (scope == std::string_view::npos) return false;
  const ast::Decl* element = elementNamed(name.substr(0, scope));
  if (!element) return false;
  const auto* events = eventsOf(element);
  if (!events) return false;
  bool found = false;
  std::vector<std::string> names;
  for (const auto& e : *events) {
    std::vector<std::string> fields;
    if (channelOfEvent(e, &fields) != name) continue;
    if (e.size() == name.size()) fields.clear();
    std::vector<csp::Value> values;
    for (const auto& f : fields) values.push_back(fieldValue(f));
    out.push_back(std::move(values));
    names.push_back(e);
    found = true;
  }
  // Only a string field is spelled otherwise by csp (the empty string `""` is its `<>`): the
  // names are kept for channels that carry strings.
  if (std::any_of(names.begin(), names.end(), [](const std::string& n) { return n.find('"') != std::string::npos; }))
    channelEventNames_.insert_or_assign(std::string(name), std::move(names));
  return found;
}

void ModelResolver::channelEventNames(std::string_view name, std::vector<std::string>& names) {
  if (auto it = channelEventNames_.find(name); it != channelEventNames_.end()) names = it->second;
}

std::optional<csp::Value> ModelResolver::value(std::string_view name) {
  if (name == "in" || name == "out") return csp::Value::name(std::string(name));
  const sema::Model& model = project_.model;
  // The value a machine's memory starts with (machine_parts.h): its type's default.
  if (isInitialValueName(name))
    for (const MachineParts& p : machineParts())
      for (const auto& v : p.variables)
        if (initialValueName(p, *v.decl) == name) {
          const semantics::ValueDomain* d = domain();
          const sema::Type* type = model.typeOf(*v.decl);
          if (!d || !type) return std::nullopt;
          return fieldValue(semantics::toEventString(d->defaultValue(type), model));
        }
  for (const auto& f : model.files)
    for (const auto& it : f->items)
      if (const auto* e = ast::as<ast::EnumDecl>(it.get())) {
        std::vector<csp::Value> literals;
        auto qn = model.qualifiedName.find(e);
        const bool isEnum = qn != model.qualifiedName.end() && semantics::mangleQualifiedName(qn->second) == name;
        for (std::size_t k = 0; k < e->literals.size(); ++k) {
          std::string literal = semantics::enumLiteralEventName(e, static_cast<std::int64_t>(k), model);
          if (literal == name) return csp::Value::name(literal);
          if (!isEnum) continue;
          // A literal with parameters is a constructor: one dotted value per argument tuple
          // (`Pkg_Enum_go.0`, …), over its parameters' carriers.
          const auto params = semantics::literalParameterTypes(model, e, static_cast<std::int64_t>(k));
          std::vector<std::vector<csp::Value>> tuples = {{csp::Value::name(literal)}};
          for (const sema::Type* p : params) {
            const semantics::ValueDomain* d = domain();
            std::string error;
            const auto* carrier = d && p ? d->carrier(p, &error) : nullptr;
            if (!carrier) return std::nullopt;
            std::vector<std::vector<csp::Value>> next;
            for (const auto& t : tuples)
              for (const auto& v : *carrier) {
                next.push_back(t);
                next.back().push_back(fieldValue(semantics::toEventString(v, model)));
              }
            tuples = std::move(next);
          }
          for (auto& t : tuples) literals.push_back(t.size() == 1 ? t[0] : csp::Value::dot(std::move(t)));
        }
        // The enumeration itself (`Pkg_Enum`): the set of its values, as RoboTool's datatype.
        if (isEnum) return csp::Value::set(std::move(literals));
      }
  return std::nullopt;
}

// `in`, `out` and the enumeration literals: the names value() gives as themselves.
bool ModelResolver::isConstructor(std::string_view name) {
  std::optional<csp::Value> v = value(name);
  return v && v->kind == csp::Value::Kind::Name && v->text == name;
}

bool ModelResolver::isProcess(std::string_view name) {
  for (const char* suffix : kInnerSuffixes) {
    std::string_view s(suffix);
    if (name.size() > s.size() && name.ends_with(s) && elementNamed(name.substr(0, name.size() - s.size()))) return true;
  }
  for (const char* suffix : kProcessSuffixes) {
    std::string_view s(suffix);
    if (name.size() > s.size() && name.substr(name.size() - s.size()) == s &&
        elementNamed(name.substr(0, name.size() - s.size())))
      return true;
  }
  return false;
}

namespace {

// The constants of an element in the order RoboTool lists them as parameters of its processes
// (`O__(id__, c1, c2, …)`): declaration order, machines and operations in the order the element
// names them (navigation csp-gen: `D__(id__, const_…_slidingWindowSize, …)`).
void collectConstants(const sema::Model& model, const ast::Decl* d, std::vector<const ast::VarDecl*>& out,
                      std::vector<const ast::Decl*>& seen) {
  d = semantics::dereference(model, d);
  if (!d || std::find(seen.begin(), seen.end(), d) != seen.end()) return;
  seen.push_back(d);
  const auto* c = ast::as<ast::ContainerDecl>(d);
  if (!c) return;
  for (const auto& item : c->items) {
    if (const auto* vl = ast::as<ast::VarList>(item.get()); vl && vl->isConst) {
      for (const auto& v : vl->vars)
        if (std::find(out.begin(), out.end(), v.get()) == out.end()) out.push_back(v.get());
    } else if (const auto* r = ast::as<ast::ReferenceDecl>(item.get())) {
      if (r->refKind != ast::RefKind::Rref) collectConstants(model, r, out, seen);
    } else if (item->kind == ast::ItemKind::StateMachine || item->kind == ast::ItemKind::Operation) {
      collectConstants(model, static_cast<const ast::Decl*>(item.get()), out, seen);
    }
  }
}

}  // namespace

std::unique_ptr<check::TransitionSystem> ModelResolver::process(std::string_view name,
                                                                const std::vector<csp::Value>& args,
                                                                std::string* error) {
  const ast::Decl* element = nullptr;
  for (const char* suffix : kProcessSuffixes) {
    std::string_view s(suffix);
    if (name.size() > s.size() && name.substr(name.size() - s.size()) == s)
      element = elementNamed(name.substr(0, name.size() - s.size()));
  }
  for (const char* suffix : kInnerSuffixes)
    if (name.ends_with(suffix)) {
      if (error)
        *error = fmt::format(
            "'{}' is RoboTool's machine process with its memory or clock events visible; robochart's semantics does "
            "not produce those events: use O__ or D__ (which hide them), or the parts varMemory, Memory_x and "
            "Clock_CLID_S (docs/semantics-notes.md)",
            name);
      return nullptr;
    }
  if (!element) {
    if (error) *error = fmt::format("'{}' is not the process of a model element (O__, D__ or VS_O__)", name);
    return nullptr;
  }
  if (name.ends_with("::AS_O__") && element->kind != ast::ItemKind::Module) {
    if (error)
      *error = fmt::format("'{}': RoboTool defines AS_O__ for modules only (for this {}, use O__, the same process)",
                           name, ast::kindName(element->kind));
    return nullptr;
  }
  BuildRequest request = base_;
  request.element = element;
  request.observedClock = nullptr;
  request.visibleStates = isVisibleStatesProcess(name);
  // The arguments after id__ are the element's constants, in RoboTool's order.
  if (args.size() > 1) {
    std::vector<const ast::VarDecl*> constants;
    std::vector<const ast::Decl*> seen;
    collectConstants(project_.model, element, constants, seen);
    if (constants.size() != args.size() - 1) {
      if (error)
        *error = fmt::format("'{}' takes id__ and {} constant{}, but {} argument{} given", name, constants.size(),
                             constants.size() == 1 ? "" : "s", args.size(), args.size() == 1 ? " is" : "s are");
      return nullptr;
    }
    for (std::size_t k = 0; k < constants.size(); ++k) {
      auto qn = project_.model.qualifiedName.find(constants[k]);
      if (qn == project_.model.qualifiedName.end()) continue;
      request.sets.emplace_back(qn->second, csp::toString(args[k + 1]));
    }
  }
  keep_.push_back(buildElementSystem(project_, request));
  BuiltSystem& built = keep_.back();
  warnings_.insert(warnings_.end(), built.warnings.begin(), built.warnings.end());
  if (!built.system) {
    if (error) *error = built.error;
    return nullptr;
  }
  // The caller owns the system; the instantiation it refers to stays here.
  return std::move(built.system);
}

bool ModelResolver::eventSet(std::string_view name, std::vector<std::string>& eventNames) {
  constexpr std::string_view kSuffix = "::sem__events";
  if (name.size() <= kSuffix.size() || name.substr(name.size() - kSuffix.size()) != kSuffix) return false;
  const ast::Decl* element = elementNamed(name.substr(0, name.size() - kSuffix.size()));
  if (!element) return false;
  const auto* events = eventsOf(element);
  if (!events) return false;
  eventNames = *events;
  return true;
}

const std::vector<MachineParts>& ModelResolver::machineParts() {
  if (parts_) return *parts_;
  parts_.emplace();
  for (const auto& [name, decl] : elements_) {
    std::vector<const ast::VarDecl*> constants;
    std::vector<const ast::Decl*> seen;
    collectConstants(project_.model, decl, constants, seen);
    MachineParts p;
    if (machinePartsOf(project_.model, decl, name, constants.size(), p)) parts_->push_back(std::move(p));
  }
  return *parts_;
}

std::string ModelResolver::partDefinitions() { return verify::partDefinitions(machineParts(), base_.timed); }

const semantics::ValueDomain* ModelResolver::domain() {
  if (!partsInstantiationTried_) {
    partsInstantiationTried_ = true;
    semantics::InstantiationRequest ir;
    ir.timed = base_.timed;
    ir.assertionsFile = base_.assertionsFile;
    ir.with = base_.with;
    ir.sets = base_.sets;
    ir.roots = base_.roots;
    DiagnosticEngine diags;  // the element's own build reports the same problems
    partsInstantiation_ = semantics::instantiate(project_.model, ir, diags);
  }
  return partsInstantiation_ ? &partsInstantiation_->domain() : nullptr;
}

bool ModelResolver::partChannelEvents(std::string_view name, std::vector<std::vector<csp::Value>>& out) {
  for (const MachineParts& p : machineParts()) {
    std::string kind;
    if (const auto* v = memoryChannel(p, name, &kind)) {
      // One event per value of the variable's type: `Pkg::Stm::set_x.3` (no direction).
      const semantics::ValueDomain* d = domain();
      const sema::Type* type = project_.model.typeOf(*v->decl);
      std::string error;
      const auto* carrier = d && type ? d->carrier(type, &error) : nullptr;
      if (!carrier) return false;
      for (const auto& value : *carrier) out.push_back({fieldValue(semantics::toEventString(value, project_.model))});
      return true;
    }
    if (base_.timed && clockChannel(p, name)) {
      const semantics::ValueDomain* d = domain();
      if (!d) return false;
      for (std::int64_t t = 0; t <= d->bounds().clockMax; ++t) out.push_back({csp::Value::integer(t)});
      return true;
    }
  }
  return false;
}

}  // namespace rc::verify
