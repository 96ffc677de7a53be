#include "verify/checks.h"

#include <fmt/format.h>

#include <chrono>

#include "check/checks.h"
#include "verify/behaviour.h"
#include "verify/build.h"
#include "verify/csp_assert.h"
#include "verify/refinement.h"
#include "verify/target.h"

namespace rc::verify {

namespace {

using ast::AssertionKind;

constexpr const char* kPart2 = "checked by part 2 (the CSP refinement checker), which is not built yet";

// The words of a unary property as the assertion spells it, for messages.
const char* propertyWords(AssertionKind kind) {
  switch (kind) {
    case AssertionKind::DeadlockFree: return "deadlock-free";
    case AssertionKind::DivergenceFree: return "divergence-free";
    case AssertionKind::Deterministic: return "deterministic";
    case AssertionKind::TimelockFree: return "timelock-free";
    case AssertionKind::Terminates: return "terminating";
    case AssertionKind::DoesNotTerminate: return "non-terminating";
    default: return "";
  }
}

const char* semanticsWord(bool timed) { return timed ? "timed" : "untimed"; }

std::string nameOf(const sema::Model& model, const ast::Decl* decl) {
  auto it = model.qualifiedName.find(decl);
  return it != model.qualifiedName.end() ? it->second : decl->name.text;
}

// The machine or operation a clock belongs to: the element whose semantics observes it.
const ast::Decl* ownerOfClock(const sema::Model& model, const ast::Decl* clock) {
  for (const ast::Item* item = model.parentOf(*clock); item; item = model.parentOf(*item))
    if (item->kind == ast::ItemKind::StateMachine || item->kind == ast::ItemKind::Operation)
      return static_cast<const ast::Decl*>(item);
  return nullptr;
}

// What one assertion asks, with every name resolved.
struct Plan {
  const ast::AssertionDecl* assertion = nullptr;
  const ast::Decl* subject = nullptr;  // the element whose semantics is built
  const ast::Decl* state = nullptr;    // Reachable: the state
  const ast::Decl* clock = nullptr;    // ClockInitialised: the clock
  std::string subjectName, stateName, clockName;
};

class SemanticsRun {
 public:
  SemanticsRun(const sema::Project& project, const AssertionEntry& entry, const Plan& plan,
               const VerifySettings& settings, bool timed)
      : project_(project), entry_(entry), plan_(plan), settings_(settings), timed_(timed) {
    result_.semantics = semanticsWord(timed);
  }

  SemanticsResult run() {
    const auto start = std::chrono::steady_clock::now();
    runChecks();
    result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (built_.instantiation) {
      const auto notes = threaded_ ? outOfBoundsWarnings(project_.sources, threaded_->domains())
                                   : outOfBoundsWarnings(project_.sources, built_.instantiation->domain());
      result_.message = withOutOfBoundsSummary(result_.message, notes);
      if (settings_.warnings) settings_.warnings->insert(settings_.warnings->end(), notes.begin(), notes.end());
    }
    return std::move(result_);
  }

 private:
  void runChecks() {
    if (settings_.cancel && settings_.cancel->load()) return error("interrupted");
    BuildRequest request;
    request.element = plan_.subject;
    request.timed = timed_;
    request.assertionsFile = entry_.file;
    request.with = &plan_.assertion->with;
    request.sets = settings_.sets;
    request.roots = settings_.roots;
    request.observedClock = plan_.clock;
    request.cacheLocalMoves = settings_.cacheMoves;
    // Reachability asks about states themselves, which a chase may step over.
    request.chaseLocalSteps = settings_.reduce && plan_.assertion->assertionKind != AssertionKind::Reachable &&
                              plan_.assertion->assertionKind != AssertionKind::ClockInitialised;
    built_ = buildElementSystem(project_, request);
    BuiltSystem& built = built_;
    if (settings_.warnings)
      settings_.warnings->insert(settings_.warnings->end(), built.warnings.begin(), built.warnings.end());
    if (!built.system) return error(built.error);
    system_ = built.system.get();
    threaded_ = std::make_unique<ThreadedBuild>(project_, request, built);
    options_.maxStates = settings_.maxStates;
    options_.threads = settings_.threads;
    options_.compactStates = settings_.compactStates;
    options_.persistentSets = settings_.reduce && settings_.persistentSets;
    if (settings_.minParallelBatch != 0) options_.minParallelBatch = settings_.minParallelBatch;
    options_.maxMemoryBytes = settings_.maxMemoryBytes;
    options_.cancel = settings_.cancel;
    if (settings_.progress) {
      settings_.progress->begin(fmt::format("{} ({})", entry_.name, result_.semantics));
      options_.progress = [progress = settings_.progress](const check::Statistics& s) { progress->update(s); };
    }
    switch (plan_.assertion->assertionKind) {
      case AssertionKind::Reachable: reachable(); break;
      case AssertionKind::ClockInitialised: clockInitialised(); break;
      default: property(); break;
    }
    if (settings_.progress) settings_.progress->end();
  }

  void error(const std::string& message) {
    result_.verdict = AssertionVerdict::Error;
    result_.message = message;
    result_.counterexample.reset();
    result_.witness.reset();
  }

  // Runs one search and adds its statistics; false when the search did not decide (the result
  // is then `error` with the reason).
  bool decided(const check::CheckResult& r) {
    result_.states += r.stats.states;
    result_.transitions += r.stats.transitions;
    // A runtime error stops the search with it as the message (on several threads, the one of
    // the earliest state, which need not be this instance's).
    if (r.verdict == check::Verdict::Error && (!settings_.cancel || !settings_.cancel->load()) &&
        anyRuntimeError()) {
      error(r.message);
      return false;
    }
    if (const auto& runtime = system_->runtimeError()) {
      error(*runtime);
      return false;
    }
    if (r.verdict == check::Verdict::Error) {
      error(settings_.cancel && settings_.cancel->load() ? "interrupted" : r.message);
      return false;
    }
    return true;
  }

  RenderedBehaviour behaviour(const check::CheckResult& r, const std::string& failure = {}) {
    if (!r.counterExample) return noBehaviour(result_.semantics, failure.empty() ? r.message : failure);
    RenderedBehaviour b = renderBehaviour(*system_, *r.counterExample, result_.semantics);
    if (!failure.empty()) b.failure = failure;
    return b;
  }

  void holds() { result_.verdict = AssertionVerdict::Holds; }
  void fails(RenderedBehaviour b) {
    result_.verdict = AssertionVerdict::Fails;
    result_.counterexample = std::move(b);
  }

  check::CheckResult runProperty() {
    check::TransitionSystem& sys = threaded_->system();
    const auto kind = plan_.assertion->assertionKind;
    switch (kind) {
      case AssertionKind::DeadlockFree: {
        if (timed_) return check::checkTimedDeadlockFree(sys, options_);
        const auto model = plan_.assertion->model;
        const bool failuresOnly = model && (*model == ast::SemanticModel::Failures || *model == ast::SemanticModel::Traces);
        return check::checkDeadlockFree(sys, options_,
                                        failuresOnly ? check::Model::Failures : check::Model::FailuresDivergences);
      }
      case AssertionKind::DivergenceFree: return check::checkDivergenceFree(sys, options_);
      case AssertionKind::Deterministic: return check::checkDeterministic(sys, options_);
      case AssertionKind::TimelockFree: return check::checkTimelockFree(sys, options_);
      case AssertionKind::Terminates: return check::checkTerminates(sys, options_);
      case AssertionKind::DoesNotTerminate: return check::checkDoesNotTerminate(sys, options_);
      default: break;
    }
    check::CheckResult r;
    r.verdict = check::Verdict::Error;
    r.message = "internal error: no check for this assertion form";
    return r;
  }

  // A holding result counted on persistent sets says so: the count can be far below the model's.
  void saySearchWasReduced(const check::CheckResult& r) {
    if (r.stats.persistentSets && result_.message.empty())
      result_.message = "states of persistent sets (--no-persistent-sets counts every state)";
  }

  // The unary forms: `negated` flips the verdict; the counter-example of the plain form is the
  // witness of the negated one.
  void property() {
    const check::CheckResult r = runProperty();
    if (!decided(r)) return;
    const bool propertyHolds = r.verdict == check::Verdict::Holds;
    if (!plan_.assertion->negated) {
      if (propertyHolds) {
        holds();
        saySearchWasReduced(r);
      } else {
        fails(behaviour(r));
      }
      return;
    }
    if (propertyHolds) {
      fails(noBehaviour(result_.semantics,
                        fmt::format("{} is {} in the {} semantics ({} states explored)", plan_.subjectName,
                                    propertyWords(plan_.assertion->assertionKind), result_.semantics, r.stats.states)));
    } else {
      holds();
      result_.witness = behaviour(r);
    }
  }

  void reachable() {
    const ast::Decl* state = plan_.state;
    semantics::RoboChartSystem& sys = *system_;
    const check::CheckResult r = check::checkNoReachableStateObserving(
        threaded_->system(), [&](std::string_view s) { return sys.isEntered(s, state); }, sys.instancesWith(state),
        options_);
    if (!decided(r)) return;
    const bool found = r.verdict == check::Verdict::Fails;
    const std::string entered = fmt::format("state {} is entered", plan_.stateName);
    if (!plan_.assertion->negated) {
      if (found) {
        holds();
        result_.witness = behaviour(r, entered);
      } else {
        fails(noBehaviour(result_.semantics,
                          fmt::format("state {} is never entered in {} ({} {}explored)", plan_.stateName,
                                      plan_.subjectName, r.stats.states,
                                      r.stats.persistentSets ? "states of persistent sets " : "states ")));
      }
    } else {
      if (found) {
        fails(behaviour(r, entered));
      } else {
        holds();
        saySearchWasReduced(r);
      }
    }
  }

  // decisions.md §5: initialised iff some #C is reachable and no since(C) is read before a #C.
  void clockInitialised() {
    semantics::RoboChartSystem& sys = *system_;
    const check::CheckResult readEarly = check::checkNoReachableState(
        threaded_->system(), [&](std::string_view s) { return sys.clockReadBeforeReset(s); }, options_);
    if (!decided(readEarly)) return;
    std::optional<RenderedBehaviour> why;  // why the clock is not initialised
    std::optional<RenderedBehaviour> resetWitness;
    if (readEarly.verdict == check::Verdict::Fails) {
      why = behaviour(readEarly, fmt::format("since({}) is evaluated before any #{}", plan_.clockName, plan_.clockName));
    } else {
      const check::CheckResult reset = check::checkNoReachableState(
          threaded_->system(), [&](std::string_view s) { return sys.clockResetSeen(s); }, options_);
      if (!decided(reset)) return;
      if (reset.verdict == check::Verdict::Holds)
        why = noBehaviour(result_.semantics, fmt::format("clock {} is never reset (no #{} is reachable)",
                                                         plan_.clockName, plan_.clockName));
      else
        resetWitness = behaviour(reset, fmt::format("#{} happens, and no since({}) is evaluated before a #{}",
                                                    plan_.clockName, plan_.clockName, plan_.clockName));
    }
    const bool initialised = !why;
    if (!plan_.assertion->negated) {
      if (initialised) holds();
      else fails(std::move(*why));
      return;
    }
    if (initialised) {
      fails(noBehaviour(result_.semantics, fmt::format("a #{} is reachable and every since({}) comes after one",
                                                       plan_.clockName, plan_.clockName)));
    } else {
      holds();
      if (!why->steps.empty()) result_.witness = std::move(*why);
      else result_.message = why->failure.substr(std::string("no such behaviour exists: ").size());
    }
  }

  const sema::Project& project_;
  const AssertionEntry& entry_;
  const Plan& plan_;
  const VerifySettings& settings_;
  bool timed_;
  BuiltSystem built_;  // alive until the result is rendered (its domain holds the value notes)
  semantics::RoboChartSystem* system_ = nullptr;
  std::unique_ptr<ThreadedBuild> threaded_;  // system_ and its instances for other threads
  bool anyRuntimeError() const { return threaded_ && threaded_->runtimeErrorMet(); }
  check::CheckOptions options_;
  SemanticsResult result_;
};

AssertionResult baseResult(const AssertionEntry& entry) {
  AssertionResult r;
  r.name = entry.name;
  r.file = entry.path;
  r.line = entry.line;
  return r;
}

AssertionResult finished(AssertionResult r, AssertionVerdict verdict, std::string message) {
  r.verdict = verdict;
  r.message = std::move(message);
  return r;
}

bool isState(const ast::Decl* d) {
  return d && (d->kind == ast::ItemKind::State || d->kind == ast::ItemKind::Final);
}

}  // namespace

AssertionResult skippedAssertion(const AssertionEntry& entry) {
  AssertionResult r = baseResult(entry);
  r.semantics = entry.assertion ? timingWord(entry.assertion->timing) : timingWord(entry.block->timing);
  return finished(std::move(r), AssertionVerdict::Error, "interrupted: not checked");
}

AssertionResult verifyAssertion(const sema::Project& project, const AssertionEntry& entry,
                                const VerifySettings& settings) {
  const sema::Model& model = project.model;
  AssertionResult result = baseResult(entry);
  if (!entry.assertion) return verifyCspAssert(project, entry, settings);
  const ast::AssertionDecl& a = *entry.assertion;
  result.semantics = timingWord(a.timing);
  if (needsProcesses(model, a)) {
    // Refinement and csp-process subjects (part 2): each semantics the timing asks for.
    std::vector<bool> semantics;
    if (a.timing != ast::Timing::Timed) semantics.push_back(false);
    if (a.timing != ast::Timing::Untimed) semantics.push_back(true);
    // Timelock freedom is about time: unprefixed, it is checked timed only (as for elements).
    if (a.assertionKind == AssertionKind::TimelockFree && a.timing == ast::Timing::Default) {
      semantics = {true};
      result.semantics = "timed";
      result.message = "checked in the timed semantics only (timelock freedom is about time)";
    }
    for (const bool timed : semantics) result.results.push_back(verifyWithProcesses(project, entry, settings, timed));
    combineResults(result);
    return result;
  }

  Plan plan;
  plan.assertion = &a;
  const ast::QualifiedName& subjectName = a.assertionKind == AssertionKind::Reachable ? a.rhs : a.lhs;
  const ast::Decl* named = model.target(subjectName);
  if (!named)
    return finished(std::move(result), AssertionVerdict::Error,
                    fmt::format("'{}' does not name an element of the project", subjectName.str()));
  if (a.assertionKind == AssertionKind::ClockInitialised) {
    if (named->kind != ast::ItemKind::Clock)
      return finished(std::move(result), AssertionVerdict::Error, fmt::format("'{}' is not a clock", subjectName.str()));
    plan.clock = named;
    plan.clockName = named->name.text;
    plan.subject = ownerOfClock(model, named);
    if (!plan.subject)
      return finished(std::move(result), AssertionVerdict::Error,
                      fmt::format("clock '{}' belongs to no state machine or operation", subjectName.str()));
  } else {
    plan.subject = named;
  }
  if (plan.subject->kind == ast::ItemKind::CspBlock)
    return finished(std::move(result), AssertionVerdict::Unsupported,
                    fmt::format("'{}' is a process of a csp block: {}", subjectName.str(), kPart2));
  if (!isBehaviouralElement(*plan.subject))
    return finished(std::move(result), AssertionVerdict::Error,
                    fmt::format("'{}' is a {}, not a state machine, operation, controller or module",
                                subjectName.str(), ast::kindName(plan.subject->kind)));
  plan.subjectName = nameOf(model, plan.subject);
  if (a.assertionKind == AssertionKind::Reachable) {
    plan.state = model.target(a.lhs);
    if (!isState(plan.state))
      return finished(std::move(result), AssertionVerdict::Error,
                      fmt::format("'{}' is not a state of {}", a.lhs.str(), plan.subjectName));
    plan.stateName = a.lhs.str();
  }

  std::vector<bool> semantics;
  switch (a.timing) {
    case ast::Timing::Timed: semantics = {true}; break;
    case ast::Timing::Untimed: semantics = {false}; break;
    case ast::Timing::Default: semantics = {false, true}; break;
  }
  if (a.assertionKind == AssertionKind::TimelockFree) {
    if (a.timing == ast::Timing::Untimed)
      return finished(std::move(result), AssertionVerdict::Error,
                      "timelock freedom is a property of the timed semantics: an untimed process has no tock "
                      "(write 'timed assertion' or leave out 'untimed')");
    if (a.timing == ast::Timing::Default) {
      semantics = {true};
      result.semantics = "timed";
      result.message = "checked in the timed semantics only (timelock freedom is about time)";
    }
  }
  // Clocks count tocks, and the untimed semantics drops every since(C) (semantics.md §6.6), so
  // there an unprefixed `clock C is [not] initialised` would only ever see resets: check it in
  // the timed semantics alone, as timelock freedom (clocks2 and clocks3 expect exactly that).
  if (a.assertionKind == AssertionKind::ClockInitialised && a.timing == ast::Timing::Default) {
    semantics = {true};
    result.semantics = "timed";
    result.message = "checked in the timed semantics only (the untimed semantics has no clocks)";
  }
  for (const bool timed : semantics) {
    result.results.push_back(SemanticsRun(project, entry, plan, settings, timed).run());
  }
  combineResults(result);
  return result;
}

}  // namespace rc::verify
