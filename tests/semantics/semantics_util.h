// Helpers for semantics tests: build a system from model text and enumerate its behaviour.
#pragma once

#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "check/transition_system.h"
#include "sema/driver.h"
#include "semantics/instantiation.h"
#include "semantics/system.h"

namespace rc::semantics::testing {

struct Built {
  std::unique_ptr<sema::Project> project;
  std::unique_ptr<Instantiation> instantiation;
  std::unique_ptr<RoboChartSystem> system;
  std::string errors;  // rendered diagnostics, when something failed
};

inline const ast::Decl* findElement(const sema::Model& m, const std::string& qualified) {
  for (const auto& [decl, name] : m.qualifiedName)
    if (name == qualified) return decl;
  return nullptr;
}

// `replay`: the system conform builds (SystemOptions::replay), not the checker's. `chase`:
// SystemOptions::chaseLocalSteps, as verify builds it for most checks.
inline Built build(const std::string& rct, const std::string& element, bool timed,
                   std::vector<std::pair<std::string, std::string>> sets = {}, bool replay = false,
                   bool chase = false) {
  Built b;
  b.project = sema::checkBuffers({{"model.rct", rct}});
  auto render = [&] {
    for (const auto& d : b.project->diags.all())
      if (d.severity == Severity::Error) b.errors += renderText(b.project->sources, d) + "\n";
  };
  if (b.project->diags.hasErrors()) {
    render();
    return b;
  }
  const ast::Decl* decl = findElement(b.project->model, element);
  if (!decl) {
    b.errors = "no element " + element;
    return b;
  }
  InstantiationRequest req;
  req.timed = timed;
  req.sets = std::move(sets);
  b.instantiation = instantiate(b.project->model, req, b.project->diags);
  if (!b.instantiation) {
    render();
    return b;
  }
  SystemOptions opts;
  opts.timed = timed;
  opts.replay = replay;
  opts.chaseLocalSteps = chase;
  b.system = buildSystem(b.project->model, *decl, *b.instantiation, opts, b.project->diags);
  if (!b.system) render();
  return b;
}

// Every visible trace of at most `maxLength` events (τ closed; ✓ written "✓"), each as the
// event names joined by ", ".
inline std::set<std::string> traces(check::TransitionSystem& ts, std::size_t maxLength) {
  std::set<std::string> out;
  std::set<std::pair<std::string, std::string>> seen;  // (state, trace)
  std::deque<std::pair<std::string, std::vector<std::string>>> queue;
  std::string init;
  ts.initialState(init);
  queue.push_back({init, {}});
  auto join = [](const std::vector<std::string>& t) {
    std::string s;
    for (std::size_t i = 0; i < t.size(); ++i) s += (i ? ", " : "") + t[i];
    return s;
  };
  std::size_t steps = 0;
  while (!queue.empty() && ++steps < 200000) {
    auto [state, trace] = queue.front();
    queue.pop_front();
    std::string key = join(trace);
    if (!seen.insert({state, key}).second) continue;
    out.insert(key);
    std::vector<std::pair<check::Label, std::string>> succ;
    ts.forEachSuccessor(state, [&](check::Label l, std::string_view s) { succ.emplace_back(l, std::string(s)); });
    for (auto& [label, next] : succ) {
      if (label == check::kTau) {
        queue.push_back({next, trace});
      } else if (trace.size() < maxLength) {
        auto t = trace;
        t.push_back(check::labelName(ts, label));
        if (label == check::kTick) {
          out.insert(join(t));
          continue;
        }
        queue.push_back({next, t});
      }
    }
  }
  return out;
}

// Number of reachable states and transitions.
inline std::pair<std::size_t, std::size_t> countStates(check::TransitionSystem& ts, std::size_t limit = 1000000) {
  std::set<std::string> seen;
  std::deque<std::string> queue;
  std::string init;
  ts.initialState(init);
  seen.insert(init);
  queue.push_back(init);
  std::size_t transitions = 0;
  while (!queue.empty() && seen.size() < limit) {
    std::string s = queue.front();
    queue.pop_front();
    ts.forEachSuccessor(s, [&](check::Label, std::string_view n) {
      ++transitions;
      if (seen.insert(std::string(n)).second) queue.push_back(std::string(n));
    });
  }
  return {seen.size(), transitions};
}

}  // namespace rc::semantics::testing
