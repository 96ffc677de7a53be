#include "verify/build.h"

#include <fmt/format.h>

#include <algorithm>

namespace rc::verify {

std::string diagnosticLine(const SourceManager& sources, const Diagnostic& d) {
  if (!d.range.valid() || d.range.file >= sources.fileCount()) return d.message;
  const LineCol at = sources.lineCol(d.range.file, d.range.begin);
  return fmt::format("{}:{}:{}: {}", sources.path(d.range.file), at.line, at.column, d.message);
}

std::vector<std::string> outOfBoundsWarnings(const SourceManager& sources, const semantics::ValueDomain& domain) {
  return outOfBoundsWarnings(sources, std::vector<const semantics::ValueDomain*>{&domain});
}

std::vector<std::string> outOfBoundsWarnings(const SourceManager& sources,
                                             const std::vector<const semantics::ValueDomain*>& domains) {
  // One note per place (per text without a place), the one met first; in the order they were
  // met. With one domain that is its own list; with the domains of several threads, the notes
  // one thread would have kept (each domain keeps the first note per place that it met, and
  // its notes are stamped with the position of the state whose expansion met them).
  std::vector<semantics::OutOfBoundsNote> notes;
  for (const semantics::ValueDomain* domain : domains)
    for (auto& note : domain->outOfBoundsNotes()) {
      auto same = std::find_if(notes.begin(), notes.end(), [&](const semantics::OutOfBoundsNote& kept) {
        return note.where.valid() ? kept.where.valid() && kept.where.file == note.where.file &&
                                        kept.where.begin == note.where.begin
                                  : !kept.where.valid() && kept.what == note.what;
      });
      if (same == notes.end()) notes.push_back(std::move(note));
      else if (note.order < same->order) *same = std::move(note);
    }
  std::stable_sort(notes.begin(), notes.end(),
                   [](const semantics::OutOfBoundsNote& a, const semantics::OutOfBoundsNote& b) { return a.order < b.order; });
  if (notes.size() > semantics::ValueDomain::kMaxNotes) notes.resize(semantics::ValueDomain::kMaxNotes);
  std::vector<std::string> out;
  for (const auto& note : notes) {
    Diagnostic d;
    d.range = note.where;
    d.message = note.what;
    std::string line = "warning: " + diagnosticLine(sources, d);
    if (std::find(out.begin(), out.end(), line) == out.end()) out.push_back(std::move(line));
  }
  return out;
}

void collectOutOfBoundsWarnings(const SourceManager& sources, const std::vector<BuiltSystem>& built,
                                std::vector<std::string>& out,
                                const std::vector<std::unique_ptr<ThreadedBuild>>* threads) {
  for (const BuiltSystem& b : built) {
    if (!b.instantiation) continue;
    std::vector<const semantics::ValueDomain*> domains{&b.instantiation->domain()};
    if (threads)
      for (const auto& t : *threads)
        if (auto d = t->domains(); !d.empty() && d.front() == domains.front()) domains = d;
    for (auto& w : outOfBoundsWarnings(sources, domains))
      if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(std::move(w));
  }
}

std::string withOutOfBoundsSummary(const std::string& message, const std::vector<std::string>& warnings) {
  if (warnings.empty()) return message;
  std::string first = warnings.front().substr(std::string_view("warning: ").size());
  std::string more = warnings.size() > 1 ? fmt::format(" (and {} more)", warnings.size() - 1) : std::string();
  const std::string summary = "warning: " + first + more;
  return message.empty() ? summary : message + "; " + summary;
}

namespace {

// Moves the diagnostics into `built`: warnings as lines, the first error as the error.
void collect(const SourceManager& sources, const DiagnosticEngine& diags, BuiltSystem& built) {
  for (const auto& d : diags.all()) {
    if (d.severity == Severity::Warning) built.warnings.push_back("warning: " + diagnosticLine(sources, d));
    else if (built.error.empty()) built.error = diagnosticLine(sources, d);
  }
}

}  // namespace

BuiltSystem buildElementSystem(const sema::Project& project, const BuildRequest& request) {
  BuiltSystem built;
  semantics::InstantiationRequest ir;
  ir.domain = request.domain;
  ir.timed = request.timed;
  ir.assertionsFile = request.assertionsFile;
  ir.with = request.with;
  ir.sets = request.sets;
  ir.roots = request.roots;
  DiagnosticEngine instDiags;
  built.instantiation = semantics::instantiate(project.model, ir, instDiags);
  collect(project.sources, instDiags, built);
  if (!built.instantiation) {
    if (built.error.empty()) built.error = "the finite instantiation failed";
    return built;
  }
  // An instantiation problem that still left a usable instantiation (e.g. one bad --set) is
  // an error all the same: the verdict would not be about the values the user asked for.
  if (!built.error.empty()) return built;
  semantics::SystemOptions options;
  options.timed = request.timed;
  options.observedClock = request.observedClock;
  options.visibleStates = request.visibleStates;
  options.replay = request.replay;
  options.chaseLocalSteps = request.chaseLocalSteps;
  options.cacheLocalMoves = request.cacheLocalMoves;
  DiagnosticEngine buildDiags;
  built.system = semantics::buildSystem(project.model, *request.element, *built.instantiation, options, buildDiags);
  collect(project.sources, buildDiags, built);
  if (!built.system && built.error.empty()) built.error = "the semantics of this element could not be built";
  if (built.system) built.error.clear();
  return built;
}


// The instances: `built`'s (index 0, not owned) and the ones built for other threads.
struct ThreadedBuild::Pool {
  const sema::Project& project;
  BuildRequest request;
  semantics::RoboChartSystem* first;
  const semantics::ValueDomain* firstDomain;
  std::vector<std::unique_ptr<BuiltSystem>> more;
  std::vector<bool> busy;  // per instance of `more`
  bool failed = false;     // building one more failed once: no more tries
};

// A check::TransitionSystem over one instance; a clone takes an idle instance of the pool (or
// builds one) and gives it back when destroyed.
class ThreadedBuild::View final : public check::TransitionSystem {
 public:
  View(std::shared_ptr<Pool> pool, semantics::RoboChartSystem& system, const semantics::ValueDomain* domain,
       std::size_t slot)
      : pool_(std::move(pool)), system_(system), domain_(domain), slot_(slot) {}
  ~View() override {
    if (slot_ != kPrimary) pool_->busy[slot_] = false;
  }

  std::size_t eventCount() const override { return system_.eventCount(); }
  std::string_view eventName(check::EventId event) const override { return system_.eventName(event); }
  std::optional<check::EventId> tockEvent() const override { return system_.tockEvent(); }
  std::size_t stateWidth() const override { return system_.stateWidth(); }
  bool splitState(std::string_view state, std::vector<std::string_view>& parts) const override {
    return system_.splitState(state, parts);
  }
  void initialState(std::string& out) override { system_.initialState(out); }
  void forEachSuccessor(std::string_view state, check::SuccessorCallback callback) override {
    system_.forEachSuccessor(state, callback);
  }
  std::string describeState(std::string_view state) const override { return system_.describeState(state); }
  const std::optional<std::string>& runtimeError() const override { return system_.runtimeError(); }
  void expansionOrder(std::uint64_t order) override {
    if (domain_) domain_->setNoteOrder(order);
  }
  // Forwarded, and remembered for clones: an instance taken from the pool may still have the
  // mode of an earlier search, so a clone is always given this view's.
  bool persistentSets(bool on, bool keepDivergences) override {
    persistent_ = {on, keepDivergences};
    return system_.persistentSets(on, keepDivergences);
  }
  void persistentObserved(std::vector<std::uint32_t> parts) override {
    observed_ = parts;
    system_.persistentObserved(std::move(parts));
  }
  bool reducedLastExpansion() const override { return system_.reducedLastExpansion(); }
  void forEachSuccessorSkipping(std::string_view state, unsigned skip, check::SuccessorCallback callback) override {
    system_.forEachSuccessorSkipping(state, skip, callback);
  }
  const semantics::RoboChartSystem& inner() const { return system_; }

  std::unique_ptr<check::TransitionSystem> clone() override {
    auto view = takeClone();
    if (view) {
      view->persistentObserved(observed_);
      view->persistentSets(persistent_.first, persistent_.second);
    }
    return view;
  }

 private:
  std::unique_ptr<View> takeClone() {
    Pool& pool = *pool_;
    for (std::size_t i = 0; i < pool.more.size(); ++i)
      if (!pool.busy[i]) {
        pool.busy[i] = true;
        return std::make_unique<View>(pool_, *pool.more[i]->system, &pool.more[i]->instantiation->domain(), i);
      }
    if (pool.failed) return nullptr;
    auto built = std::make_unique<BuiltSystem>(buildElementSystem(pool.project, pool.request));
    // The same request built the first instance; if it fails now, stay on one thread.
    if (!built->system || built->system->eventCount() != pool.first->eventCount()) {
      pool.failed = true;
      return nullptr;
    }
    pool.more.push_back(std::move(built));
    pool.busy.push_back(true);
    return std::make_unique<View>(pool_, *pool.more.back()->system, &pool.more.back()->instantiation->domain(),
                                  pool.more.size() - 1);
  }

 private:
  static constexpr std::size_t kPrimary = static_cast<std::size_t>(-1);
  std::pair<bool, bool> persistent_{false, false};  // the last persistentSets call
  std::vector<std::uint32_t> observed_;             // the last persistentObserved call

 public:
  static constexpr std::size_t kPrimaryIndex() { return kPrimary; }

 private:
  std::shared_ptr<Pool> pool_;
  semantics::RoboChartSystem& system_;
  const semantics::ValueDomain* domain_;  // its instantiation's: the value notes
  std::size_t slot_;
};

ThreadedBuild::ThreadedBuild(const sema::Project& project, BuildRequest request, BuiltSystem& built)
    : pool_(std::make_shared<Pool>(Pool{project, std::move(request), built.system.get(),
                                        built.instantiation ? &built.instantiation->domain() : nullptr, {}, {}})),
      primary_(std::make_unique<View>(pool_, *built.system, pool_->firstDomain, View::kPrimaryIndex())) {}

ThreadedBuild::~ThreadedBuild() = default;

check::TransitionSystem& ThreadedBuild::system() { return *primary_; }

const semantics::RoboChartSystem* asRoboChartSystem(const check::TransitionSystem& system) {
  if (const auto* rc = dynamic_cast<const semantics::RoboChartSystem*>(&system)) return rc;
  if (const auto* view = dynamic_cast<const ThreadedBuild::View*>(&system)) return &view->inner();
  return nullptr;
}

bool ThreadedBuild::runtimeErrorMet() const {
  if (pool_->first->runtimeError()) return true;
  for (const auto& b : pool_->more)
    if (b->system->runtimeError()) return true;
  return false;
}

std::vector<const semantics::ValueDomain*> ThreadedBuild::domains() const {
  std::vector<const semantics::ValueDomain*> out;
  if (pool_->firstDomain) out.push_back(pool_->firstDomain);
  for (const auto& b : pool_->more)
    if (b->instantiation) out.push_back(&b->instantiation->domain());
  return out;
}

}  // namespace rc::verify
