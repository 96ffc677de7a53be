#include "csp/process_system.h"

#include <algorithm>
#include <cstring>

#include "csp/process_parser.h"

namespace rc::csp {
namespace {

constexpr uint32_t kNone = UINT32_MAX;
constexpr char kProcessTag = '\x01';  // Value::name text of a process passed as an argument

void flatten(const Value& v, std::vector<Value>& out) {
  if (v.kind == Value::Kind::Dot) {
    for (const auto& x : v.items) flatten(x, out);
  } else {
    out.push_back(v);
  }
}

// A key for interning environments: values print uniquely except functions, which are
// identified by address.
void appendKey(const Value& v, std::string& out) {
  if (v.kind == Value::Kind::Func) {
    out += "<f" + std::to_string(reinterpret_cast<uintptr_t>(v.func.get())) + ">";
    return;
  }
  out += std::to_string(static_cast<int>(v.kind));
  out += toString(v);
}

const Expr* headName(const Expr& e) {
  if (e.kind == Expr::Kind::Name) return &e;
  if (e.kind == Expr::Kind::Apply && e.kids[0]->kind == Expr::Kind::Name) return e.kids[0].get();
  return nullptr;
}

}  // namespace

size_t ProcessSystem::NodeHash::operator()(const Node& n) const {
  size_t h = static_cast<size_t>(n.kind) * 0x9E3779B97F4A7C15ull + n.timed;
  for (uint64_t x : {uint64_t(n.a), uint64_t(n.b), uint64_t(n.c), uint64_t(n.d), uint64_t(reinterpret_cast<uintptr_t>(n.ptr))})
    h = (h ^ x) * 0x100000001B3ull + (h >> 29);
  return h;
}

ProcessSystem::ProcessSystem(ProcessLibrary& library) : lib_(library) {
  envs_.push_back(Env{});  // the global scope
}
ProcessSystem::~ProcessSystem() = default;

// ---- small tables -------------------------------------------------------------------------------

check::EventId ProcessSystem::event(std::string_view name) {
  auto it = eventIds_.find(std::string(name));
  if (it != eventIds_.end()) return it->second;
  auto id = static_cast<check::EventId>(events_.size());
  events_.emplace_back(name);
  eventIds_.emplace(std::string(name), id);
  if (name == "tock") tock_ = id;
  return id;
}

uint32_t ProcessSystem::intern(Node n) {
  auto it = nodeIds_.find(n);
  if (it != nodeIds_.end()) return it->second;
  auto id = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back(n);
  nodeIds_.emplace(n, id);
  trans_.emplace_back();
  transState_.push_back(0);
  unfolded_.push_back(kNone);
  return id;
}

uint32_t ProcessSystem::set(std::vector<check::EventId> events) {
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());
  auto it = setIds_.find(events);
  if (it != setIds_.end()) return it->second;
  auto id = static_cast<uint32_t>(sets_.size());
  sets_.push_back(events);
  setIds_.emplace(std::move(events), id);
  return id;
}

bool ProcessSystem::inSet(uint32_t s, check::Label label) const {
  return check::isVisible(label) && std::binary_search(sets_[s].begin(), sets_[s].end(), label);
}

uint32_t ProcessSystem::valueId(const Value& v) {
  auto it = valueIds_.find(v);
  if (it != valueIds_.end()) return it->second;
  auto id = static_cast<uint32_t>(values_.size());
  values_.push_back(v);
  valueIds_.emplace(v, id);
  return id;
}

Value ProcessSystem::asValue(uint32_t node) const { return Value::name(std::string(1, kProcessTag) + std::to_string(node)); }

uint32_t ProcessSystem::processValue(const Value& v) const {
  if (v.kind != Value::Kind::Name || v.text.empty() || v.text[0] != kProcessTag) return kNone;
  return static_cast<uint32_t>(std::stoul(v.text.substr(1)));
}

void ProcessSystem::error(SourceRange at, std::string message) {
  lib_.diags().error("CSPPROC", at, std::move(message));
  ++errors_;
}

// ---- environments -------------------------------------------------------------------------------

uint32_t ProcessSystem::extend(uint32_t parent, std::map<std::string, Value, std::less<>> vars) {
  std::string key = std::to_string(parent) + "|";
  for (const auto& [name, v] : vars) {
    key += name + "=";
    appendKey(v, key);
    key += ";";
  }
  auto it = envIds_.find(key);
  if (it != envIds_.end()) return it->second;
  auto frame = std::make_shared<Frame>();
  frame->vars = std::move(vars);
  frame->parent = envs_[parent].frame;
  Env e;
  e.frame = std::move(frame);
  e.parent = parent;
  auto id = static_cast<uint32_t>(envs_.size());
  envs_.push_back(std::move(e));
  envIds_.emplace(std::move(key), id);
  return id;
}

// The scope of `let`: its value definitions are evaluated in order, its functions are the
// evaluator's, and its processes (and definitions that name processes) are local processes.
uint32_t ProcessSystem::letEnv(const Proc& let, uint32_t env) {
  auto frame = std::make_shared<Frame>();
  frame->parent = envs_[env].frame;
  Env e;
  e.parent = env;
  for (const auto& [decl, body] : let.letProcs) e.procs[decl->name].clauses.push_back({decl, body.get()});
  auto namesLocalProcess = [&](const Expr& body) {
    const Expr* h = headName(body);
    if (!h) return false;
    if (e.procs.count(h->name)) return true;
    const std::vector<ProcessClause>* clauses = nullptr;
    uint32_t capture = 0;
    return lookupProcess(h->name, env, clauses, capture);
  };
  std::string key = "L" + std::to_string(reinterpret_cast<uintptr_t>(&let)) + "|" + std::to_string(env) + "|";
  for (const Decl& d : let.letScript->decls) {
    switch (d.kind) {
      case Decl::Kind::UnparsedProcess:
        break;
      case Decl::Kind::Definition:
        if (d.hasParams) {
          frame->funcs[d.name].push_back(&d);
          if (d.body && lib_.isProcessExpr(*d.body)) {
            if (const Proc* p = lib_.processOf(d, let.timed)) e.procs[d.name].clauses.push_back({&d, p});
          }
        } else if (d.body && namesLocalProcess(*d.body)) {
          if (const Proc* p = lib_.processOf(d, let.timed)) e.procs[d.name].clauses.push_back({&d, p});
        } else {
          auto v = lib_.evaluator().evaluate(*d.body, frame);
          if (!v) {
            ++errors_;
            throw BuildError{};
          }
          key += d.name + "=";
          appendKey(*v, key);
          key += ";";
          frame->vars.insert_or_assign(d.name, std::move(*v));
        }
        break;
      case Decl::Kind::Nametype: {
        auto v = lib_.evaluator().evaluate(*d.body, frame);
        if (!v) {
          ++errors_;
          throw BuildError{};
        }
        frame->vars.insert_or_assign(d.name, std::move(*v));
        break;
      }
      default:
        error(d.range, "only value, function and process definitions are supported inside 'let'");
        throw BuildError{};
    }
  }
  auto it = envIds_.find(key);
  if (it != envIds_.end()) return it->second;
  e.frame = std::move(frame);
  auto id = static_cast<uint32_t>(envs_.size());
  envs_.push_back(std::move(e));
  envIds_.emplace(std::move(key), id);
  return id;
}

std::optional<Value> ProcessSystem::evaluate(const Expr& e, uint32_t env) { return lib_.evaluator().evaluate(e, envs_[env].frame); }

Value ProcessSystem::evaluateOrThrow(const Expr& e, uint32_t env) {
  auto v = evaluate(e, env);
  if (!v) {
    ++errors_;
    throw BuildError{};
  }
  return std::move(*v);
}

bool ProcessSystem::match(const Expr& p, const Value& v, std::map<std::string, Value, std::less<>>& out) {
  switch (p.kind) {
    case Expr::Kind::Name:
      if (p.name == "_") return true;
      if (lib_.evaluator().defines(p.name) && lib_.channelEvents(p.name) == nullptr) {
        // A constructor or constant in a pattern compares.
        auto c = lib_.evaluator().value(p.name, p.range);
        if (c && c->kind == Value::Kind::Name) return *c == v;
      }
      if (auto [it, fresh] = out.emplace(p.name, v); !fresh) return it->second == v;
      return true;
    case Expr::Kind::Int: return v.isInt() && v.num == p.num;
    case Expr::Kind::Bool: return v.isBool() && v.num == p.num;
    case Expr::Kind::Tuple:
      if (v.kind != Value::Kind::Tuple || v.items.size() != p.kids.size()) return false;
      for (size_t i = 0; i < p.kids.size(); ++i)
        if (!match(*p.kids[i], v.items[i], out)) return false;
      return true;
    default:
      error(p.range, "this pattern is not supported in a process: use a name, '_', a literal or a tuple");
      throw BuildError{};
  }
}

// ---- building terms -----------------------------------------------------------------------------

uint32_t ProcessSystem::build(const Proc& p, uint32_t env) {
  using PK = Proc::Kind;
  const bool t = p.timed;
  if (t && !tock_) event("tock");
  switch (p.kind) {
    case PK::Stop: return stop(t);
    case PK::Skip: return leaf(K::Skip, t);
    case PK::TStop:
      if (!tock_) event("tock");
      return stop(true);
    case PK::TSkip:
      if (!tock_) event("tock");
      return leaf(K::Skip, true);
    case PK::Prefix: return intern(Node{K::Prefix, t, env, 0, 0, 0, &p});
    case PK::Guard: {
      Value c = evaluateOrThrow(p.expr(0), env);
      if (!c.isBool()) {
        error(p.expr(0).range, "a guard must be a boolean, but it is " + toString(c));
        throw BuildError{};
      }
      return c.num ? build(*p.kids[0], env) : stop(t);
    }
    case PK::If: {
      Value c = evaluateOrThrow(p.expr(0), env);
      if (!c.isBool()) {
        error(p.expr(0).range, "the condition of 'if' must be a boolean, but it is " + toString(c));
        throw BuildError{};
      }
      return build(*p.kids[c.num ? 0 : 1], env);
    }
    case PK::Let: return build(*p.kids[0], letEnv(p, env));
    case PK::ExtChoice: return binaryNode(K::Ext, t, build(*p.kids[0], env), build(*p.kids[1], env));
    case PK::IntChoice: return binaryNode(K::Int, false, build(*p.kids[0], env), build(*p.kids[1], env));
    case PK::Seq: return binaryNode(K::Seq, false, build(*p.kids[0], env), build(*p.kids[1], env));
    case PK::Interrupt: return binaryNode(K::Interrupt, t, build(*p.kids[0], env), build(*p.kids[1], env));
    case PK::Timeout: return binaryNode(K::Timeout, false, build(*p.kids[0], env), build(*p.kids[1], env));
    case PK::Interleave: {
      uint32_t a = build(*p.kids[0], env), b = build(*p.kids[1], env);
      return intern(Node{K::Par, t, a, b, set(t ? std::vector<check::EventId>{*tock_} : std::vector<check::EventId>{})});
    }
    case PK::Parallel: {
      uint32_t s = eventSet(p.expr(0), env);
      if (t) {
        auto withTock = sets_[s];
        withTock.push_back(*tock_);
        s = set(std::move(withTock));
      }
      uint32_t a = build(*p.kids[0], env), b = build(*p.kids[1], env);
      return intern(Node{K::Par, t, a, b, s});
    }
    case PK::AlphaParallel: {
      uint32_t sa = eventSet(p.expr(0), env), sb = eventSet(p.expr(1), env);
      if (t) {
        auto a = sets_[sa], b = sets_[sb];
        a.push_back(*tock_);
        b.push_back(*tock_);
        sa = set(std::move(a));
        sb = set(std::move(b));
      }
      uint32_t a = build(*p.kids[0], env), b = build(*p.kids[1], env);
      return intern(Node{K::APar, t, a, b, sa, sb});
    }
    case PK::Hide: {
      uint32_t s = eventSet(p.expr(0), env);
      return intern(Node{K::Hide, false, build(*p.kids[0], env), 0, s});
    }
    case PK::RepExtChoice:
    case PK::RepIntChoice:
    case PK::RepInterleave:
    case PK::RepSeq:
    case PK::RepParallel: {
      Value s = evaluateOrThrow(p.expr(0), env);
      if (!s.isSet() && !s.isSeq()) {
        error(p.expr(0).range, "a replicated operator ranges over a set, but this is " + toString(s));
        throw BuildError{};
      }
      if (p.kind == PK::RepSeq && !s.isSeq()) {
        error(p.expr(0).range, "a replicated ';' ranges over a sequence, but this is " + toString(s));
        throw BuildError{};
      }
      std::vector<check::EventId> sync;
      if (p.kind == PK::RepParallel) sync = sets_[eventSet(p.expr(1), env)];
      if (t && p.kind != PK::RepSeq) sync.push_back(*tock_);
      const uint32_t syncSet = set(std::move(sync));
      std::vector<uint32_t> parts;
      for (const Value& x : s.items) {
        std::map<std::string, Value, std::less<>> b;
        if (!match(*p.pattern, x, b)) continue;
        parts.push_back(build(*p.kids[0], extend(env, std::move(b))));
      }
      if (parts.empty()) {
        if (p.kind == PK::RepExtChoice) return stop(t);
        if (p.kind != PK::RepIntChoice) return leaf(K::Skip, t);
        error(p.expr(0).range, "a replicated internal choice over the empty set");
        throw BuildError{};
      }
      uint32_t acc = parts.back();
      for (size_t i = parts.size() - 1; i-- > 0;) {
        if (p.kind == PK::RepExtChoice) acc = binaryNode(K::Ext, t, parts[i], acc);
        else if (p.kind == PK::RepIntChoice) acc = binaryNode(K::Int, false, parts[i], acc);
        else if (p.kind == PK::RepSeq) acc = binaryNode(K::Seq, false, parts[i], acc);
        else acc = intern(Node{K::Par, t, parts[i], acc, syncSet});
      }
      return acc;
    }
    case PK::Rename: return intern(Node{K::Rename, false, build(*p.kids[0], env), 0, renaming(p, env)});
    case PK::Run:
    case PK::Chaos: return intern(Node{p.kind == PK::Run ? K::Run : K::Chaos, t, 0, 0, eventSet(p.expr(0), env)});
    case PK::Wait: {
      Value n = evaluateOrThrow(p.expr(0), env);
      if (!n.isInt() || n.num < 0) {
        error(p.expr(0).range, "WAIT needs a natural number, but this is " + toString(n));
        throw BuildError{};
      }
      if (!tock_) event("tock");
      if (n.num == 0) return leaf(K::Skip, true);
      return intern(Node{K::Wait, true, static_cast<uint32_t>(n.num)});
    }
    case PK::Prioritise: {
      Value seq = evaluateOrThrow(p.expr(0), env);
      if (!seq.isSeq()) {
        error(p.expr(0).range, "prioritise needs a sequence of event sets, but this is " + toString(seq));
        throw BuildError{};
      }
      std::vector<uint32_t> groups;
      for (const Value& s : seq.items) {
        if (!s.isSet()) {
          error(p.expr(0).range, "prioritise needs a sequence of event sets, but it contains " + toString(s));
          throw BuildError{};
        }
        std::vector<check::EventId> ids;
        for (const Value& e : s.items) ids.push_back(event(eventNameOf(e)));
        groups.push_back(set(std::move(ids)));
      }
      auto [it, fresh] = priorityIds_.emplace(groups, static_cast<uint32_t>(priorities_.size()));
      if (fresh) priorities_.push_back(groups);
      return intern(Node{K::Prio, false, build(*p.kids[0], env), 0, it->second});
    }
    case PK::TimedPriority: {
      if (!tock_) event("tock");
      return intern(Node{K::TimedPrio, false, build(*p.kids[0], env)});
    }
    case PK::Call: return buildCall(p, env);
  }
  return stop(false);
}

uint32_t ProcessSystem::eventSet(const Expr& e, uint32_t env) {
  Value s = evaluateOrThrow(e, env);
  if (!s.isSet()) {
    error(e.range, "expected a set of events, but this is " + toString(s));
    throw BuildError{};
  }
  std::vector<check::EventId> ids;
  for (const Value& v : s.items) ids.push_back(event(eventNameOf(v)));
  return set(std::move(ids));
}

void ProcessSystem::renamingPairs(const Proc& p, size_t stmt, uint32_t env, Renaming& out) {
  if (stmt == p.exprs.size()) {
    for (const auto& [from, to] : p.renames)
      out.pairs.emplace_back(eventNameOf(evaluateOrThrow(*from, env)), eventNameOf(evaluateOrThrow(*to, env)));
    return;
  }
  const Expr& s = *p.exprs[stmt];
  if (s.kind != Expr::Kind::Generator) {
    Value c = evaluateOrThrow(s, env);
    if (c.isBool() && c.num) renamingPairs(p, stmt + 1, env, out);
    return;
  }
  Value source = evaluateOrThrow(*s.kids[1], env);
  for (const Value& x : source.items) {
    std::map<std::string, Value, std::less<>> b;
    if (match(*s.kids[0], x, b)) renamingPairs(p, stmt + 1, extend(env, std::move(b)), out);
  }
}

uint32_t ProcessSystem::renaming(const Proc& p, uint32_t env) {
  auto r = std::make_unique<Renaming>();
  renamingPairs(p, 0, env, *r);
  auto [it, fresh] = renamingIds_.emplace(r->pairs, static_cast<uint32_t>(renamings_.size()));
  if (fresh) renamings_.push_back(std::move(r));
  return it->second;
}

bool ProcessSystem::lookupProcess(std::string_view name, uint32_t env, const std::vector<ProcessClause>*& clauses, uint32_t& capture) {
  for (uint32_t id = env;; id = envs_[id].parent) {
    auto it = envs_[id].procs.find(name);
    if (it != envs_[id].procs.end()) {
      clauses = &it->second.clauses;
      capture = id;
      return true;
    }
    if (id == 0) break;
  }
  clauses = lib_.clauses(name);
  capture = 0;
  return clauses != nullptr;
}

uint32_t ProcessSystem::buildCall(const Proc& p, uint32_t env) {
  // A parameter bound to a process (`P__` in the toolkit's `Deadline(P__, d__)`).
  if (!p.hasArgs)
    for (const Frame* f = envs_[env].frame.get(); f; f = f->parent.get())
      if (auto it = f->vars.find(p.name); it != f->vars.end()) {
        uint32_t node = processValue(it->second);
        if (node != kNone) return node;
        error(p.range, "'" + p.name + "' is a value (" + toString(it->second) + "), not a process");
        throw BuildError{};
      }
  std::vector<Value> args;
  for (const ProcArg& a : p.args) {
    if (a.proc) {
      args.push_back(asValue(build(*a.proc, env)));
      continue;
    }
    const Expr& e = *a.value();
    bool isProcess = false;
    if (const Expr* h = headName(e)) {
      bool bound = false;
      for (const Frame* f = envs_[env].frame.get(); f && !bound; f = f->parent.get())
        if (auto it = f->vars.find(h->name); it != f->vars.end()) {
          bound = true;
          isProcess = processValue(it->second) != kNone;
        }
      if (!bound) {
        const std::vector<ProcessClause>* clauses = nullptr;
        uint32_t capture = 0;
        isProcess = lookupProcess(h->name, env, clauses, capture) || lib_.isModelProcess(h->name);
      }
    }
    if (isProcess) {
      ProcPtr made = processOfExpression(e, p.timed, lib_.diags());
      if (!made) {
        ++errors_;
        throw BuildError{};
      }
      owned_.push_back(std::move(made));
      args.push_back(asValue(build(*owned_.back(), env)));
    } else {
      args.push_back(evaluateOrThrow(e, env));
    }
  }
  const std::vector<ProcessClause>* clauses = nullptr;
  uint32_t capture = 0;
  if (lookupProcess(p.name, env, clauses, capture))
    return intern(Node{K::Call, false, capture, valueId(Value::tuple(std::move(args))), 0, 0, clauses});
  if (lib_.isModelProcess(p.name)) return embed(p.name, args, p.range);
  error(p.range, "'" + p.name + "' is not a process" + (lib_.resolver() ? "" : " (no model is available to resolve it)"));
  throw BuildError{};
}

uint32_t ProcessSystem::instantiate(const std::vector<ProcessClause>& clauses, uint32_t capture, const Value& args,
                                    std::string_view name, SourceRange use) {
  for (const ProcessClause& c : clauses) {
    if (c.decl->params.size() != args.items.size()) continue;
    std::map<std::string, Value, std::less<>> b;
    bool ok = true;
    for (size_t i = 0; i < args.items.size() && ok; ++i) ok = match(*c.decl->params[i], args.items[i], b);
    if (!ok) continue;
    return build(*c.body, b.empty() ? capture : extend(capture, std::move(b)));
  }
  std::string shown;
  for (size_t i = 0; i < args.items.size(); ++i) shown += (i ? ", " : "") + toString(args.items[i]);
  error(use.valid() ? use : clauses.front().decl->nameRange,
        "no definition of process '" + std::string(name) + "' with " + std::to_string(args.items.size()) + " argument(s) matches (" + shown + ")");
  throw BuildError{};
}

uint32_t ProcessSystem::unfold(uint32_t call) {
  if (unfolded_[call] != kNone) return unfolded_[call];
  Node n = nodes_[call];
  const auto& clauses = *static_cast<const std::vector<ProcessClause>*>(n.ptr);
  uint32_t body = kNone;
  try {
    body = instantiate(clauses, n.a, values_[n.b], clauses.front().decl->name, clauses.front().decl->nameRange);
  } catch (const BuildError&) {
    body = stop(false);
  }
  unfolded_[call] = body;
  return body;
}

uint32_t ProcessSystem::embed(std::string_view name, const std::vector<Value>& args, SourceRange use) {
  std::string key = std::string(name) + toString(Value::tuple(args));
  auto found = subIds_.find(key);
  uint32_t index;
  if (found != subIds_.end()) {
    index = found->second;
  } else {
    std::string message;
    auto system = lib_.resolver()->process(name, args, &message);
    if (!system) {
      error(use, message.empty() ? "the model element '" + std::string(name) + "' cannot be built" : message);
      throw BuildError{};
    }
    auto sub = std::make_unique<Sub>();
    for (check::EventId e = 0; e < system->eventCount(); ++e) sub->eventMap.push_back(event(system->eventName(e)));
    sub->system = std::move(system);
    index = static_cast<uint32_t>(subs_.size());
    subs_.push_back(std::move(sub));
    subIds_.emplace(key, index);
  }
  Sub& sub = *subs_[index];
  std::string state;
  sub.system->initialState(state);
  auto [it, fresh] = sub.stateIds.emplace(state, static_cast<uint32_t>(sub.states.size()));
  if (fresh) sub.states.push_back(state);
  return intern(Node{K::Model, false, index, it->second});
}

bool ProcessSystem::start(std::string_view name, std::vector<Value> args, SourceRange use) {
  // The alphabet known in advance, so that eventCount() is stable for most explorations.
  for (const Value& e : lib_.allEvents().items) event(eventNameOf(e));
  if (lib_.usesTime()) event("tock");
  const std::vector<ProcessClause>* clauses = nullptr;
  uint32_t capture = 0;
  size_t before = errors_;
  try {
    if (lookupProcess(name, 0, clauses, capture)) {
      initial_ = intern(Node{K::Call, false, 0, valueId(Value::tuple(std::move(args))), 0, 0, clauses});
      unfold(initial_);
    } else if (lib_.isModelProcess(name)) {
      initial_ = embed(name, args, use);
    } else {
      error(use, "'" + std::string(name) + "' is not a process");
      return false;
    }
  } catch (const BuildError&) {
    return false;
  }
  return errors_ == before;
}

// ---- transitions --------------------------------------------------------------------------------

const std::vector<ProcessSystem::Tr>& ProcessSystem::transitions(uint32_t node) {
  if (transState_[node] == 2) return trans_[node];
  if (transState_[node] == 1) {
    error({}, "unguarded recursion: a process reaches itself without an event in between");
    static const std::vector<Tr> kNoTransitions;
    return kNoTransitions;
  }
  transState_[node] = 1;
  std::vector<Tr> out;
  try {
    compute(node, out);
  } catch (const BuildError&) {
    out.clear();
  }
  trans_[node] = std::move(out);
  transState_[node] = 2;
  return trans_[node];
}

void ProcessSystem::compute(uint32_t self, std::vector<Tr>& out) {
  const Node n = nodes_[self];
  const bool timed = n.timed && tock_.has_value();
  auto isTock = [&](check::Label l) { return timed && l == *tock_; };
  auto omega = [&] { return leaf(K::Omega, false); };
  switch (n.kind) {
    case K::Stop:
      if (timed) out.push_back({*tock_, self});
      return;
    case K::Skip:
      out.push_back({check::kTick, omega()});
      if (timed) out.push_back({*tock_, self});
      return;
    case K::Omega:
      return;
    case K::Call:
      out = transitions(unfold(self));
      return;
    case K::Prefix:
      prefixTransitions(n, self, out);
      return;
    case K::Ext: {
      std::vector<Tr> ta = transitions(n.a), tb = transitions(n.b);
      for (const Tr& t : ta) {
        if (t.label == check::kTau) out.push_back({t.label, binaryNode(K::Ext, n.timed, t.target, n.b)});
        else if (!isTock(t.label)) out.push_back(t);
      }
      for (const Tr& t : tb) {
        if (t.label == check::kTau) out.push_back({t.label, binaryNode(K::Ext, n.timed, n.a, t.target)});
        else if (!isTock(t.label)) out.push_back(t);
      }
      if (timed)
        for (const Tr& x : ta)
          if (isTock(x.label))
            for (const Tr& y : tb)
              if (isTock(y.label)) out.push_back({*tock_, binaryNode(K::Ext, true, x.target, y.target)});
      return;
    }
    case K::Int:
      out.push_back({check::kTau, n.a});
      out.push_back({check::kTau, n.b});
      return;
    case K::Seq:
      for (const Tr& t : std::vector<Tr>(transitions(n.a))) {
        if (t.label == check::kTick) out.push_back({check::kTau, n.b});
        else out.push_back({t.label, binaryNode(K::Seq, false, t.target, n.b)});
      }
      return;
    case K::Interrupt: {
      std::vector<Tr> ta = transitions(n.a), tb = transitions(n.b);
      for (const Tr& t : ta) {
        if (t.label == check::kTick) out.push_back({t.label, omega()});
        else if (!isTock(t.label)) out.push_back({t.label, binaryNode(K::Interrupt, n.timed, t.target, n.b)});
      }
      for (const Tr& t : tb) {
        if (t.label == check::kTau) out.push_back({t.label, binaryNode(K::Interrupt, n.timed, n.a, t.target)});
        else if (!isTock(t.label)) out.push_back(t);
      }
      if (timed)
        for (const Tr& x : ta)
          if (isTock(x.label))
            for (const Tr& y : tb)
              if (isTock(y.label)) out.push_back({*tock_, binaryNode(K::Interrupt, true, x.target, y.target)});
      return;
    }
    case K::Timeout:
      for (const Tr& t : std::vector<Tr>(transitions(n.a))) {
        if (t.label == check::kTau) out.push_back({t.label, binaryNode(K::Timeout, false, t.target, n.b)});
        else out.push_back(t);
      }
      out.push_back({check::kTau, n.b});
      return;
    case K::Hide:
      for (const Tr& t : std::vector<Tr>(transitions(n.a))) {
        if (t.label == check::kTick) out.push_back({t.label, omega()});
        else out.push_back({inSet(n.c, t.label) ? check::kTau : t.label, intern(Node{K::Hide, false, t.target, 0, n.c})});
      }
      return;
    case K::Par:
    case K::APar:
      parallelTransitions(n, out);
      return;
    case K::Rename:
      renameTransitions(n, out);
      return;
    case K::Prio:
      prioritiseTransitions(n, out);
      return;
    case K::TimedPrio: {
      std::vector<Tr> ta = transitions(n.a);
      bool urgent = std::any_of(ta.begin(), ta.end(), [](const Tr& t) { return !check::isVisible(t.label); });
      for (const Tr& t : ta) {
        if (t.label == check::kTick) out.push_back({t.label, omega()});
        else if (!(urgent && tock_ && t.label == *tock_)) out.push_back({t.label, intern(Node{K::TimedPrio, false, t.target})});
      }
      return;
    }
    case K::Run:
      for (check::EventId e : sets_[n.c]) out.push_back({e, self});
      if (timed && !inSet(n.c, *tock_)) out.push_back({*tock_, self});
      return;
    case K::Chaos:
      out.push_back({check::kTau, stop(false)});
      out.push_back({check::kTau, intern(Node{K::ChaosReady, false, 0, 0, n.c})});
      return;
    case K::ChaosReady:
      for (check::EventId e : sets_[n.c]) out.push_back({e, intern(Node{K::Chaos, false, 0, 0, n.c})});
      return;
    case K::Wait:
      out.push_back({*tock_, n.a > 1 ? intern(Node{K::Wait, true, n.a - 1}) : leaf(K::Skip, true)});
      return;
    case K::Model:
      modelTransitions(n, out);
      return;
  }
}

void ProcessSystem::prefixTransitions(const Node& n, uint32_t self, std::vector<Tr>& out) {
  const Proc& p = *static_cast<const Proc*>(n.ptr);
  const uint32_t env = n.a;
  Value head = evaluateOrThrow(p.expr(0), env);
  std::vector<Value> given;
  flatten(head, given);
  const std::vector<std::vector<Value>>* events =
      !given.empty() && given[0].kind == Value::Kind::Name ? lib_.channelEvents(given[0].text) : nullptr;
  bool offersTock = false;
  if (!events) {  // an event given whole (a name from an event set), possibly with outputs
    std::string name = eventNameOf(head);
    for (const PrefixField& f : p.fields) {
      if (f.op == '?') {
        error(f.expr->range, "'" + name + "' is not a channel, so it has no inputs");
        throw BuildError{};
      }
      name += '.';
      name += eventNameOf(evaluateOrThrow(*f.expr, env));
    }
    check::EventId id = event(name);
    offersTock = tock_ && id == *tock_;
    out.push_back({id, build(*p.kids[0], env)});
  } else {
    for (const auto& fields : *events) {
      std::vector<Value> comps;
      std::vector<size_t> starts;  // where each field starts in comps
      for (const Value& f : fields) {
        starts.push_back(comps.size());
        flatten(f, comps);
      }
      if (given.size() - 1 > comps.size() || !std::equal(given.begin() + 1, given.end(), comps.begin())) continue;
      size_t pos = given.size() - 1;
      std::map<std::string, Value, std::less<>> bound;
      uint32_t scope = env;
      bool ok = true;
      for (const PrefixField& f : p.fields) {
        if (f.op == '!') {
          std::vector<Value> v;
          flatten(evaluateOrThrow(*f.expr, scope), v);
          if (pos + v.size() > comps.size() || !std::equal(v.begin(), v.end(), comps.begin() + pos)) {
            ok = false;
            break;
          }
          pos += v.size();
          continue;
        }
        // '?': the whole field starting here (or one component inside a dotted field)
        auto at = std::find(starts.begin(), starts.end(), pos);
        if (pos >= comps.size()) {
          ok = false;
          break;
        }
        Value x = at != starts.end() ? fields[at - starts.begin()] : comps[pos];
        size_t next = at != starts.end() && at + 1 != starts.end() ? *(at + 1) : (at != starts.end() ? comps.size() : pos + 1);
        if (f.restriction) {
          Value s = evaluateOrThrow(*f.restriction, scope);
          if (!s.isSet()) {
            error(f.restriction->range, "the restriction of an input must be a set, but it is " + toString(s));
            throw BuildError{};
          }
          if (!s.contains(x)) {
            ok = false;
            break;
          }
        }
        if (!match(*f.expr, x, bound)) {
          ok = false;
          break;
        }
        scope = extend(env, bound);
        pos = next;
      }
      if (!ok || pos != comps.size()) continue;
      std::vector<Value> full = {given[0]};
      full.insert(full.end(), comps.begin(), comps.end());
      check::EventId id = event(eventNameOf(Value::dot(std::move(full))));
      if (tock_ && id == *tock_) offersTock = true;
      out.push_back({id, build(*p.kids[0], scope)});
    }
  }
  if (n.timed && tock_ && !offersTock) out.push_back({*tock_, self});
}

void ProcessSystem::parallelTransitions(const Node& n, std::vector<Tr>& out) {
  const bool alpha = n.kind == K::APar;
  const uint32_t omega = leaf(K::Omega, false);
  std::vector<Tr> ta = transitions(n.a), tb = transitions(n.b);
  // In a timed section a terminated side lets time pass (it no longer takes part otherwise).
  if (n.timed && tock_) {
    if (n.a == omega) ta.push_back({*tock_, omega});
    if (n.b == omega) tb.push_back({*tock_, omega});
  }
  if (n.a == omega && n.b == omega) {
    out.push_back({check::kTick, omega});
    return;
  }
  auto make = [&](uint32_t a, uint32_t b) { return intern(Node{n.kind, n.timed, a, b, n.c, n.d}); };
  auto syncs = [&](check::Label l) { return alpha ? inSet(n.c, l) && inSet(n.d, l) : inSet(n.c, l); };
  for (const Tr& t : ta) {
    if (t.label == check::kTau) out.push_back({t.label, make(t.target, n.b)});
    else if (t.label == check::kTick) out.push_back({check::kTau, make(omega, n.b)});
    else if (alpha && !inSet(n.c, t.label)) continue;
    else if (!syncs(t.label)) out.push_back({t.label, make(t.target, n.b)});
    else
      for (const Tr& u : tb)
        if (u.label == t.label) out.push_back({t.label, make(t.target, u.target)});
  }
  for (const Tr& t : tb) {
    if (t.label == check::kTau) out.push_back({t.label, make(n.a, t.target)});
    else if (t.label == check::kTick) out.push_back({check::kTau, make(n.a, omega)});
    else if (alpha && !inSet(n.d, t.label)) continue;
    else if (!syncs(t.label)) out.push_back({t.label, make(n.a, t.target)});
  }
}

void ProcessSystem::renameTransitions(const Node& n, std::vector<Tr>& out) {
  Renaming& r = *renamings_[n.c];
  for (const Tr& t : std::vector<Tr>(transitions(n.a))) {
    if (t.label == check::kTick) {
      out.push_back({t.label, leaf(K::Omega, false)});
      continue;
    }
    uint32_t target = intern(Node{K::Rename, false, t.target, 0, n.c});
    if (!check::isVisible(t.label)) {
      out.push_back({t.label, target});
      continue;
    }
    auto cached = r.cache.find(t.label);
    if (cached == r.cache.end()) {
      std::vector<check::EventId> images;
      const std::string name = events_[t.label];
      for (const auto& [from, to] : r.pairs) {
        if (name == from) images.push_back(event(to));
        else if (name.size() > from.size() && name.compare(0, from.size(), from) == 0 && name[from.size()] == '.')
          images.push_back(event(to + name.substr(from.size())));
      }
      if (images.empty()) images.push_back(t.label);
      cached = r.cache.emplace(t.label, std::move(images)).first;
    }
    for (check::EventId e : cached->second) out.push_back({e, target});
  }
}

void ProcessSystem::prioritiseTransitions(const Node& n, std::vector<Tr>& out) {
  const auto& groups = priorities_[n.c];
  std::vector<Tr> ta = transitions(n.a);
  auto rank = [&](check::Label l) -> int {
    if (!check::isVisible(l)) return 0;
    for (size_t k = 0; k < groups.size(); ++k)
      if (inSet(groups[k], l)) return static_cast<int>(k);
    return -1;  // in no group: unaffected
  };
  int best = INT32_MAX;
  for (const Tr& t : ta)
    if (int r = rank(t.label); r >= 0) best = std::min(best, r);
  for (const Tr& t : ta) {
    int r = rank(t.label);
    if (r > best) continue;
    if (t.label == check::kTick) out.push_back({t.label, leaf(K::Omega, false)});
    else out.push_back({t.label, intern(Node{K::Prio, false, t.target, 0, n.c})});
  }
}

void ProcessSystem::modelTransitions(const Node& n, std::vector<Tr>& out) {
  Sub& sub = *subs_[n.a];
  const std::string state = sub.states[n.b];
  std::vector<std::pair<check::Label, std::string>> raw;
  sub.system->forEachSuccessor(state, [&](check::Label l, std::string_view target) { raw.emplace_back(l, std::string(target)); });
  for (auto& [l, target] : raw) {
    check::Label mapped = l;
    if (check::isVisible(l)) {
      while (sub.eventMap.size() < sub.system->eventCount())
        sub.eventMap.push_back(event(sub.system->eventName(static_cast<check::EventId>(sub.eventMap.size()))));
      mapped = sub.eventMap[l];
    }
    auto [it, fresh] = sub.stateIds.emplace(target, static_cast<uint32_t>(sub.states.size()));
    if (fresh) sub.states.push_back(target);
    out.push_back({mapped, intern(Node{K::Model, false, n.a, it->second})});
  }
}

// ---- TransitionSystem ---------------------------------------------------------------------------

void ProcessSystem::initialState(std::string& out) {
  out.assign(4, '\0');
  std::memcpy(out.data(), &initial_, 4);
}

void ProcessSystem::forEachSuccessor(std::string_view state, check::SuccessorCallback callback) {
  uint32_t node = 0;
  std::memcpy(&node, state.data(), 4);
  size_t count = transitions(node).size();
  char bytes[4];
  for (size_t i = 0; i < count; ++i) {
    // Indexed, not by reference: a callback that explores other states may grow the tables.
    const Tr t = trans_[node][i];
    std::memcpy(bytes, &t.target, 4);
    callback(t.label, std::string_view(bytes, 4));
  }
}

std::string ProcessSystem::describeState(std::string_view state) const {
  uint32_t node = 0;
  std::memcpy(&node, state.data(), 4);
  std::string out;
  std::vector<std::pair<uint32_t, int>> todo = {{node, 0}};
  // A bounded pre-order print of the term: enough to tell states apart in a counter-example.
  auto print = [&](auto& self, uint32_t id, int depth) -> void {
    if (depth > 6) {
      out += "…";
      return;
    }
    const Node& n = nodes_[id];
    auto two = [&](const char* op) {
      out += "(";
      self(self, n.a, depth + 1);
      out += op;
      self(self, n.b, depth + 1);
      out += ")";
    };
    switch (n.kind) {
      case K::Stop: out += n.timed ? "TSTOP" : "STOP"; break;
      case K::Skip: out += n.timed ? "TSKIP" : "SKIP"; break;
      case K::Omega: out += "Ω"; break;
      case K::Call: {
        const auto& clauses = *static_cast<const std::vector<ProcessClause>*>(n.ptr);
        out += clauses.front().decl->name;
        if (!values_[n.b].items.empty()) out += toString(values_[n.b]);
        break;
      }
      case K::Prefix: out += "prefix@" + std::to_string(static_cast<const Proc*>(n.ptr)->range.begin); break;
      case K::Ext: two(" [] "); break;
      case K::Int: two(" |~| "); break;
      case K::Seq: two(" ; "); break;
      case K::Interrupt: two(" /\\ "); break;
      case K::Timeout: two(" [> "); break;
      case K::Par: two(" || "); break;
      case K::APar: two(" [||] "); break;
      case K::Hide: out += "("; self(self, n.a, depth + 1); out += " \\ …)"; break;
      case K::Rename: self(self, n.a, depth + 1); out += "[[…]]"; break;
      case K::Prio: out += "prioritise("; self(self, n.a, depth + 1); out += ")"; break;
      case K::TimedPrio: out += "timed_priority("; self(self, n.a, depth + 1); out += ")"; break;
      case K::Run: out += "RUN"; break;
      case K::Chaos:
      case K::ChaosReady: out += "CHAOS"; break;
      case K::Wait: out += "WAIT(" + std::to_string(n.a) + ")"; break;
      case K::Model: out += subs_[n.a]->system->describeState(subs_[n.a]->states[n.b]); break;
    }
  };
  print(print, node, 0);
  return out;
}

}  // namespace rc::csp
