#pragma once
// Shared by the tests/csp/process_*.cpp tests: a script loaded into a ProcessLibrary, and a
// trace enumerator over any TransitionSystem (subset construction over τ-closures, so
// nondeterminism and τ loops are handled).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "check/transition_system.h"
#include "csp/evaluator.h"
#include "csp/parser.h"
#include "csp/process_library.h"
#include "csp/process_system.h"
#include "syntax/diagnostics.h"
#include "syntax/source.h"

namespace rc::csp::test {

using StateSet = std::set<std::string>;

inline StateSet tauClosure(check::TransitionSystem& sys, StateSet states) {
  std::vector<std::string> todo(states.begin(), states.end());
  while (!todo.empty()) {
    std::string s = todo.back();
    todo.pop_back();
    sys.forEachSuccessor(s, [&](check::Label l, std::string_view t) {
      if (l == check::kTau && states.insert(std::string(t)).second) todo.emplace_back(t);
    });
  }
  return states;
}

inline void collectTraces(check::TransitionSystem& sys, const StateSet& now, const std::string& trace, size_t left,
                          std::set<std::string>& out) {
  out.insert(trace.empty() ? "<>" : trace);
  if (left == 0) return;
  std::map<check::Label, StateSet> next;
  for (const auto& s : now)
    sys.forEachSuccessor(s, [&](check::Label l, std::string_view t) {
      if (l != check::kTau) next[l].insert(std::string(t));
    });
  for (auto& [l, targets] : next) {
    std::string t = trace.empty() ? check::labelName(sys, l) : trace + "," + check::labelName(sys, l);
    if (l == check::kTick) out.insert(t);
    else collectTraces(sys, tauClosure(sys, targets), t, left - 1, out);
  }
}

// Every trace of at most `maxLength` events, sorted, joined by " | "; "<>" is the empty trace.
inline std::string traces(check::TransitionSystem& sys, size_t maxLength) {
  std::string init;
  sys.initialState(init);
  std::set<std::string> out;
  collectTraces(sys, tauClosure(sys, {init}), "", maxLength, out);
  std::string joined;
  for (const auto& t : out) joined += (joined.empty() ? "" : " | ") + t;
  return joined;
}

// All reachable states (bounded).
inline std::vector<std::string> reachable(check::TransitionSystem& sys, size_t limit = 100000) {
  std::string init;
  sys.initialState(init);
  std::set<std::string> seen = {init};
  std::vector<std::string> order = {init};
  for (size_t i = 0; i < order.size() && order.size() < limit; ++i)
    sys.forEachSuccessor(std::string(order[i]), [&](check::Label, std::string_view t) {
      if (seen.insert(std::string(t)).second) order.emplace_back(t);
    });
  return order;
}

inline bool stable(check::TransitionSystem& sys, const std::string& s) {
  bool tau = false;
  sys.forEachSuccessor(s, [&](check::Label l, std::string_view) { tau = tau || l == check::kTau; });
  return !tau;
}

// Can some reachable state start an infinite sequence of τ (a τ cycle)?
inline bool divergent(check::TransitionSystem& sys) {
  for (const auto& s : reachable(sys)) {
    StateSet after;
    sys.forEachSuccessor(s, [&](check::Label l, std::string_view t) {
      if (l == check::kTau) after.insert(std::string(t));
    });
    if (!after.empty() && tauClosure(sys, after).count(s)) return true;
  }
  return false;
}

struct ProcessFixture {
  SourceManager sm;
  DiagnosticEngine diags;
  FileId file = kNoFile;
  Script script;
  Evaluator eval{diags};
  std::unique_ptr<ProcessLibrary> lib;

  explicit ProcessFixture(std::string text, ModelResolver* resolver = nullptr) {
    file = sm.addBuffer("test.csp", std::move(text));
    script = parseScript(file, sm.text(file), 0, diags);
    lib = std::make_unique<ProcessLibrary>(eval, diags, resolver);
    lib->load(script);
  }
  std::unique_ptr<ProcessSystem> compile(const std::string& name, std::vector<Value> args = {}) {
    auto sys = lib->compile(name, std::move(args));
    EXPECT_TRUE(sys) << "cannot compile " << name << ": " << messages();
    return sys;
  }
  std::string traces(const std::string& name, size_t maxLength) {
    auto sys = compile(name);
    if (!sys) return "<error>";
    std::string t = test::traces(*sys, maxLength);
    EXPECT_EQ(sys->errors(), 0u) << messages();
    return t;
  }
  // "line:col message" of every diagnostic.
  std::string messages() const {
    std::string out;
    for (const auto& d : diags.all()) {
      LineCol lc = d.range.valid() ? sm.lineCol(d.range.file, d.range.begin) : LineCol{};
      out += std::to_string(lc.line) + ":" + std::to_string(lc.column) + " " + d.message + "\n";
    }
    return out;
  }
};

}  // namespace rc::csp::test
