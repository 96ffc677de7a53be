#include "cli/verify_refinement.h"

#include <fmt/format.h>

#include <chrono>
#include <memory>

#include "check/checks.h"
#include "check/refinement.h"
#include "check/renamed_system.h"
#include "cli/verify_behaviour.h"
#include "cli/verify_build.h"
#include "cli/verify_model_resolver.h"
#include "cli/verify_target.h"
#include "csp/evaluator.h"
#include "csp/parser.h"
#include "csp/process_library.h"
#include "csp/process_system.h"

namespace rc::cli {

using ast::AssertionKind;

bool needsProcesses(const sema::Model& model, const ast::AssertionDecl& a) {
  switch (a.assertionKind) {
    case AssertionKind::Refines:
    case AssertionKind::DoesNotRefine:
    case AssertionKind::Equals:
    case AssertionKind::NotEqual:
      return true;
    case AssertionKind::Reachable:
    case AssertionKind::ClockInitialised:
      return false;
    default: {
      const ast::Decl* d = model.target(a.lhs);
      return d && d->kind == ast::ItemKind::CspBlock;
    }
  }
}

namespace {

csp::Value rangeSet(std::int64_t lo, std::int64_t hi) {
  std::vector<csp::Value> v;
  for (std::int64_t n = lo; n <= hi; ++n) v.push_back(csp::Value::integer(n));
  return csp::Value::set(std::move(v));
}

check::RefinementModel refinementModel(const ast::AssertionDecl& a) {
  if (!a.model) return check::RefinementModel::FailuresDivergences;
  switch (*a.model) {
    case ast::SemanticModel::Traces: return check::RefinementModel::Traces;
    case ast::SemanticModel::Failures: return check::RefinementModel::Failures;
    case ast::SemanticModel::FailuresDivergences: return check::RefinementModel::FailuresDivergences;
    case ast::SemanticModel::TickTock: return check::RefinementModel::TickTock;
  }
  return check::RefinementModel::FailuresDivergences;
}

// Everything one semantics of one assertion needs, alive until the check is rendered.
class ProcessRun {
 public:
  ProcessRun(const sema::Project& project, const AssertionEntry& entry, const VerifySettings& settings, bool timed)
      : project_(project), entry_(entry), settings_(settings), timed_(timed), evaluator_(cspDiags_) {
    result_.semantics = timed ? "timed" : "untimed";
    base_.timed = timed;
    base_.assertionsFile = entry.file;
    base_.with = &entry.assertion->with;
    base_.sets = settings.sets;
    base_.roots = settings.roots;
  }

  SemanticsResult run() {
    const auto start = std::chrono::steady_clock::now();
    check();
    result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (resolver_ && settings_.warnings)
      settings_.warnings->insert(settings_.warnings->end(), resolver_->warnings().begin(), resolver_->warnings().end());
    return std::move(result_);
  }

 private:
  void error(std::string message) {
    result_.verdict = AssertionVerdict::Error;
    result_.message = std::move(message);
  }

  // The first CSP diagnostic since `mark`, as "file:line:col: message".
  std::string cspError(std::size_t mark, const std::string& fallback) {
    for (std::size_t i = mark; i < cspDiags_.all().size(); ++i)
      if (cspDiags_.all()[i].severity == Severity::Error)
        return diagnosticLine(project_.sources, cspDiags_.all()[i]);
    return fallback;
  }

  bool prepareCsp() {
    resolver_ = std::make_unique<ModelResolver>(project_, base_);
    // Bounds as the instantiation computed them, so `core_nat` etc. mean the same on both sides.
    DiagnosticEngine instDiags;
    auto inst = semantics::instantiate(project_.model, instantiationRequest(), instDiags);
    if (inst) {
      const auto& b = inst->bounds();
      evaluator_.define("core_nat", rangeSet(b.natMin, b.natMax));
      evaluator_.define("core_int", rangeSet(b.intMin, b.intMax));
      evaluator_.define("core_real", rangeSet(b.realMin, b.realMax));
      evaluator_.define("core_clock_type", rangeSet(0, b.clockMax));
    }
    evaluator_.define("core_boolean", csp::Value::set({csp::Value::boolean(false), csp::Value::boolean(true)}));
    library_ = std::make_unique<csp::ProcessLibrary>(evaluator_, cspDiags_, resolver_.get());
    std::size_t mark = cspDiags_.all().size();
    bool ok = true;
    for (const auto& item : entry_.file->items) {
      const auto* b = ast::as<ast::CspBlock>(item.get());
      if (!b) continue;
      if ((b->timing == ast::Timing::Timed && !timed_) || (b->timing == ast::Timing::Untimed && timed_)) continue;
      scripts_.push_back(std::make_unique<csp::Script>(
          csp::parseScript(b->textRange.file, b->text, b->textRange.begin, cspDiags_)));
      ok = library_->load(*scripts_.back()) && ok;
    }
    if (!ok || cspDiags_.hasErrors()) {
      error(cspError(mark, "a csp block of this file does not parse"));
      return false;
    }
    return true;
  }

  semantics::InstantiationRequest instantiationRequest() const {
    semantics::InstantiationRequest r;
    r.timed = timed_;
    r.assertionsFile = entry_.file;
    r.with = &entry_.assertion->with;
    r.sets = settings_.sets;
    r.roots = settings_.roots;
    return r;
  }

  // One side of the assertion: a model element or a process of a csp block.
  check::TransitionSystem* side(const ast::QualifiedName& qn, std::string* elementName) {
    const ast::Decl* d = project_.model.target(qn);
    if (!d) {
      error(fmt::format("'{}' names neither a model element nor a csp process", qn.str()));
      return nullptr;
    }
    if (d->kind == ast::ItemKind::CspBlock) {
      if (!library_ && !prepareCsp()) return nullptr;
      std::string name = qn.last().text;
      if (!library_->definesProcess(name)) {
        error(fmt::format("csp block '{}' defines no process '{}' for the {} semantics", d->name.text, name,
                          result_.semantics));
        return nullptr;
      }
      std::size_t mark = cspDiags_.all().size();
      auto ps = library_->compile(name, {}, qn.range);
      if (!ps) {
        error(cspError(mark, fmt::format("process '{}' does not compile", name)));
        return nullptr;
      }
      processes_.push_back(std::move(ps));
      return processes_.back().get();
    }
    if (!isBehaviouralElement(*d)) {
      error(fmt::format("'{}' is a {}, not a state machine, operation, controller, module or csp process",
                        qn.str(), ast::kindName(d->kind)));
      return nullptr;
    }
    BuildRequest request = base_;
    request.element = d;
    built_.push_back(buildElementSystem(project_, request));
    BuiltSystem& b = built_.back();
    if (settings_.warnings) settings_.warnings->insert(settings_.warnings->end(), b.warnings.begin(), b.warnings.end());
    if (!b.system) {
      error(b.error);
      return nullptr;
    }
    if (elementName) *elementName = b.system->elementName();
    return b.system.get();
  }

  bool runtimeErrors() {
    for (const auto& b : built_)
      if (b.system && b.system->runtimeError()) {
        error(*b.system->runtimeError());
        return true;
      }
    for (const auto& p : processes_)
      if (p->errors() > 0) {
        error(cspError(0, "the CSP process met an evaluation error"));
        return true;
      }
    return false;
  }

  check::CheckOptions options() const {
    check::CheckOptions o;
    o.maxStates = settings_.maxStates;
    o.maxMemoryBytes = settings_.maxMemoryBytes;
    o.cancel = settings_.cancel;
    return o;
  }

  void check() {
    const ast::AssertionDecl& a = *entry_.assertion;
    switch (a.assertionKind) {
      case AssertionKind::Refines:
      case AssertionKind::DoesNotRefine:
      case AssertionKind::Equals:
      case AssertionKind::NotEqual:
        return refinement();
      default:
        return unary();
    }
  }

  void refinement() {
    const ast::AssertionDecl& a = *entry_.assertion;
    std::string lhsName, rhsName;
    check::TransitionSystem* lhs = side(a.lhs, &lhsName);
    if (!lhs) return;
    check::TransitionSystem* rhs = side(a.rhs, &rhsName);
    if (!rhs) return;
    // Two model elements compared: the left one's events are renamed onto the right one's
    // (RoboTool does the same, semantics.md §10.2).
    std::unique_ptr<check::RenamedSystem> renamed;
    if (!lhsName.empty() && !rhsName.empty() && lhsName != rhsName) {
      renamed = std::make_unique<check::RenamedSystem>(
          *lhs, [&](std::string_view n) { return check::replacePrefix(n, lhsName, rhsName); });
      lhs = renamed.get();
    }
    const check::RefinementModel model = refinementModel(a);
    const bool negated = a.assertionKind == AssertionKind::DoesNotRefine || a.assertionKind == AssertionKind::NotEqual;
    check::CheckResult r;
    const check::TransitionSystem* impl = lhs;
    if (a.assertionKind == AssertionKind::Refines || a.assertionKind == AssertionKind::DoesNotRefine) {
      r = check::checkRefinement(*rhs, *lhs, model, options());
    } else {
      check::EquivalenceResult e = check::checkEquivalence(*lhs, *rhs, model, options());
      r = std::move(e.result);
      if (e.failed == check::EquivalenceResult::Failed::FirstDoesNotRefineSecond) impl = lhs;
      if (e.failed == check::EquivalenceResult::Failed::SecondDoesNotRefineFirst) impl = rhs;
    }
    result_.states += r.stats.states;
    result_.transitions += r.stats.transitions;
    if (runtimeErrors()) return;
    if (r.verdict == check::Verdict::Error) {
      return error(settings_.cancel && settings_.cancel->load() ? "interrupted" : r.message);
    }
    const bool refines = r.verdict == check::Verdict::Holds;
    const std::string what = fmt::format("in the {} model", check::refinementModelName(model));
    if (refines != negated) {
      result_.verdict = AssertionVerdict::Holds;
      if (!refines && r.counterExample) result_.witness = renderBehaviour(*impl, *r.counterExample, result_.semantics);
      if (refines) result_.message = what;
      return;
    }
    result_.verdict = AssertionVerdict::Fails;
    if (r.counterExample) {
      result_.counterexample = renderBehaviour(*impl, *r.counterExample, result_.semantics);
    } else {
      result_.counterexample = noBehaviour(
          result_.semantics, fmt::format("the refinement holds {} ({} pairs explored)", what, r.stats.states));
    }
  }

  void unary() {
    const ast::AssertionDecl& a = *entry_.assertion;
    check::TransitionSystem* sys = side(a.lhs, nullptr);
    if (!sys) return;
    check::CheckOptions o = options();
    check::CheckResult r;
    switch (a.assertionKind) {
      case AssertionKind::DeadlockFree:
        r = timed_ ? check::checkTimedDeadlockFree(*sys, o) : check::checkDeadlockFree(*sys, o);
        break;
      case AssertionKind::DivergenceFree: r = check::checkDivergenceFree(*sys, o); break;
      case AssertionKind::Deterministic: r = check::checkDeterministic(*sys, o); break;
      case AssertionKind::TimelockFree:
        if (!timed_) return error("timelock freedom is a property of the timed semantics");
        r = check::checkTimelockFree(*sys, o);
        break;
      case AssertionKind::Terminates: r = check::checkTerminates(*sys, o); break;
      case AssertionKind::DoesNotTerminate: r = check::checkDoesNotTerminate(*sys, o); break;
      default: return error("this assertion form does not apply to a csp process");
    }
    result_.states += r.stats.states;
    result_.transitions += r.stats.transitions;
    if (runtimeErrors()) return;
    if (r.verdict == check::Verdict::Error) return error(r.message);
    const bool propertyHolds = r.verdict == check::Verdict::Holds;
    if (propertyHolds != a.negated) {
      result_.verdict = AssertionVerdict::Holds;
      if (!propertyHolds && r.counterExample) result_.witness = renderBehaviour(*sys, *r.counterExample, result_.semantics);
      return;
    }
    result_.verdict = AssertionVerdict::Fails;
    if (r.counterExample) result_.counterexample = renderBehaviour(*sys, *r.counterExample, result_.semantics);
    else result_.counterexample = noBehaviour(result_.semantics, "the property holds");
  }

  const sema::Project& project_;
  const AssertionEntry& entry_;
  const VerifySettings& settings_;
  bool timed_;
  BuildRequest base_;
  DiagnosticEngine cspDiags_;
  csp::Evaluator evaluator_;
  std::unique_ptr<ModelResolver> resolver_;
  std::vector<std::unique_ptr<csp::Script>> scripts_;
  std::unique_ptr<csp::ProcessLibrary> library_;
  // Destroyed before the library and resolver they refer to.
  std::vector<BuiltSystem> built_;
  std::vector<std::unique_ptr<csp::ProcessSystem>> processes_;
  SemanticsResult result_;
};

}  // namespace

SemanticsResult verifyWithProcesses(const sema::Project& project, const AssertionEntry& entry,
                                    const VerifySettings& settings, bool timed) {
  ProcessRun run(project, entry, settings, timed);
  return run.run();
}

}  // namespace rc::cli
