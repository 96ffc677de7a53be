// The generator on small in-memory models: what it writes, and what it refuses (with a
// diagnostic at the construct, never a crash).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "codegen/codegen.h"
#include "codegen/generated_project.h"
#include "codegen/runtime_files.h"
#include "codegen/trace_replay.h"
#include "sema/driver.h"

namespace rc::testing {
namespace {

const char* kSmall = R"(package P
interface I { event a : nat  event b }
robotic platform R { uses I }
function f(n : nat) : nat { }
stm S {
  uses I
  var x : nat
  initial i0
  state A { entry x = f(x) + 1 }
  transition t0 { from i0 to A }
  transition t1 { from A to A trigger a ? x condition x < 3 action b }
}
controller C { uses I  sref s = S  connection C on a to s on a  connection s on b to C on b }
module M {
  rref r = R  cref c = C
  connection r on a to c on a ( _async )
  connection c on b to r on b ( _async )
}
)";

struct Generated {
  std::unique_ptr<sema::Project> project;
  codegen::GeneratedProject files;
  DiagnosticEngine diags;
  bool ok = false;
  const codegen::GeneratedFile* file(const std::string& path) const {
    for (const auto& f : files.files)
      if (f.path == path) return &f;
    return nullptr;
  }
};

std::unique_ptr<Generated> generate(const std::string& text, codegen::GenerateOptions options = {}) {
  auto g = std::make_unique<Generated>();
  g->project = sema::checkBuffers({{"m.rct", text}});
  EXPECT_FALSE(g->project->diags.hasErrors());
  const ast::Decl* module = findModule(g->project->model, "M");
  EXPECT_NE(module, nullptr);
  if (module) g->ok = codegen::generateModule(g->project->model, *module, options, g->files, g->diags);
  return g;
}

TEST(Generator, WritesTheProjectFiles) {
  auto g = generate(kSmall);
  ASSERT_TRUE(g->ok);
  for (const char* path : {"CMakeLists.txt", "generated/main.cpp", "generated/machines.h", "generated/module.h",
                           "generated/platform.h", "runtime/robochart/machine.h", "runtime/robochart/trace.h"})
    EXPECT_NE(g->file(path), nullptr) << path;
  ASSERT_NE(g->file("platform/user_platform.cpp"), nullptr);
  EXPECT_TRUE(g->file("platform/user_platform.cpp")->writeOnce);
  EXPECT_FALSE(g->file("generated/machines.h")->writeOnce);
  // The visible names of the semantics, and the platform's view of the events.
  const std::string& machines = g->file("generated/machines.h")->text;
  EXPECT_NE(machines.find("\"P::M::a.in\""), std::string::npos);
  EXPECT_NE(machines.find("\"P::M::b.out\""), std::string::npos);
  const std::string& platform = g->file("generated/platform.h")->text;
  EXPECT_NE(platform.find("virtual bool poll_a(std::uint64_t& value) = 0;"), std::string::npos) << platform;
  EXPECT_NE(platform.find("virtual void emit_b(const robochart::Signal& value) = 0;"), std::string::npos) << platform;
}

// Generated code runs an operation called from a composite state's during action on the
// machine's one frame stack, unlike the model (semantics-notes.md): generate says so at the call.
TEST(Generator, WarnsWhereAnOperationCalledFromADuringActionIsSerialised) {
  auto model = [](const std::string& inner) {
    return R"(package P
interface E { event a event b }
interface I { op() }
operation op() { uses E initial i final f transition t { from i to f action a ; a } }
controller C {
  uses E
  opref r = op
  stm S {
    uses E
    requires I
    initial i
    state A {
      during op()
      )" + inner + R"(
    }
    transition t0 { from i to A }
  }
  connection C on b to S on b
  connection S on a to C on a
}
module M { robotic platform RP { uses E } cref c = C
  connection RP on b to c on b ( _async ) connection c on a to RP on a ( _async ) }
)";
  };
  auto count = [](const Generated& g) {
    int n = 0;
    for (const auto& d : g.diags.all())
      if (d.code == "GENDURINGOP") {
        ++n;
        EXPECT_TRUE(d.range.valid());
      }
    return n;
  };
  auto composite = generate(model("initial j state B {} state D {} transition u { from j to B } "
                                  "transition v { from B to D trigger b }"));
  EXPECT_TRUE(composite->ok);
  EXPECT_EQ(count(*composite), 1);
  auto simple = generate(model(""));
  EXPECT_TRUE(simple->ok);
  EXPECT_EQ(count(*simple), 0);
}

TEST(Generator, EmbedsTheRuntimeHeaders) {
  std::vector<std::string> names;
  for (const auto& [name, text] : codegen::runtimeHeaders()) {
    names.emplace_back(name);
    EXPECT_FALSE(text.empty()) << name;
  }
  for (const char* h : {"channels.h", "cycle.h", "machine.h", "script.h", "trace.h"})
    EXPECT_NE(std::find(names.begin(), names.end(), h), names.end()) << h;
}

TEST(Generator, ReportsUnsupportedConstructsWithTheirPlace) {
  std::string text = kSmall;
  text.replace(text.find("var x : nat"), 11, "var x : nat, q : boolean = exists n : nat @ n > 1");
  auto g = generate(text);
  EXPECT_FALSE(g->ok);
  ASSERT_TRUE(g->diags.hasErrors());
  const Diagnostic& d = g->diags.all().front();
  EXPECT_NE(d.message.find("does not support"), std::string::npos) << d.message;
  auto lc = g->project->sources.lineCol(d.range.file, d.range.begin);
  EXPECT_EQ(lc.line, 7u);  // the `var` line
}

// An enumeration whose literals carry its own values (`go(Seq(Cmd))`) has no C++ struct: refused
// at its name, not somewhere in the code that uses it; other enumerations with parameters are
// generated (tests/codegen/constructors_test.cpp).
TEST(Generator, RefusesAnEnumerationThatHoldsItselfAtItsName) {
  std::string text = kSmall;
  text.replace(text.find("function f"), 10, "enumeration Cmd { stop go(Seq(Cmd)) }\nfunction f");
  auto g = generate(text);
  EXPECT_FALSE(g->ok);
  ASSERT_TRUE(g->diags.hasErrors());
  const Diagnostic& d = g->diags.all().front();
  EXPECT_EQ(d.code, "GEN1");
  EXPECT_NE(d.message.find("carry its own values"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("('Cmd')"), std::string::npos) << d.message;
  auto lc = g->project->sources.lineCol(d.range.file, d.range.begin);
  EXPECT_EQ(lc.line, 4u);
  EXPECT_EQ(lc.column, 13u);  // `Cmd`
}

// A function the generator cannot write is reported once, at its first call, by name and type.
// (Every parameter and result type has a C++ form now, relations with type parameters too, but
// a vector whose size the checker cannot know: a constant given only at instantiation.)
TEST(Generator, UnsupportedFunctionIsReportedOnceByName) {
  std::string text = kSmall;
  // A vector whose size is a constant given at instantiation: an unknown size to the checker
  // (an unknown size has no std::array form). The result type has no type parameter, so the
  // message does not say it has one, although it prints a '?'.
  text.replace(text.find("function f(n : nat) : nat { }"), 29,
               "function f(n : nat) : nat { }\ninterface K { const n : nat }\n"
               "function label(r : ?X <-> ?Y) : vector(real, K::n) { }");
  text.replace(text.find("entry x = f(x) + 1"), 18,
               "entry x = if label({(| x, 1 |)}) == label({(| 1, 1 |)}) then 1 else 0 end ; "
               "x = if label({(| 2, 1 |)}) == label({(| 0, 1 |)}) then 1 else 0 end");
  auto g = generate(text);
  EXPECT_FALSE(g->ok);
  int reports = 0;
  for (const Diagnostic& d : g->diags.all())
    if (d.code == "GEN1") {
      ++reports;
      EXPECT_NE(d.message.find("'label' (its result type vector(real, ?)) yet"), std::string::npos) << d.message;
      EXPECT_EQ(d.message.find("type parameter"), std::string::npos) << d.message;
    }
  EXPECT_EQ(reports, 1);
  // A type that has a type parameter is said to have one.
  std::string generic = kSmall;
  generic.replace(generic.find("function f(n : nat) : nat { }"), 29,
                  "function f(n : nat) : nat { }\ninterface K { const n : nat }\n"
                  "function lab(w : vector(?X, K::n)) : nat { }");
  generic.replace(generic.find("entry x = f(x) + 1"), 18, "entry x = lab([| 1, 2 |])");
  auto h = generate(generic);
  EXPECT_FALSE(h->ok);
  std::string message;
  for (const Diagnostic& d : h->diags.all())
    if (d.code == "GEN1") message = d.message;
  EXPECT_NE(message.find("'lab' (its parameter w : vector(?X, ?), with a type parameter)"), std::string::npos)
      << message;
}

// What the generator still refuses of functions and comprehensions, each with a message that
// says what is supported instead (docs/generate.md).
std::string firstGen1(const Generated& g) {
  for (const Diagnostic& d : g.diags.all())
    if (d.code == "GEN1") return d.message;
  return "";
}

TEST(Generator, AComprehensionWithATermIsRefusedSayingWhatIsSupported) {
  std::string text = kSmall;
  text.replace(text.find("entry x = f(x) + 1"), 18, "entry x = if x in {n : nat | n > 1 @ n * 2} then 1 else 0 end");
  auto g = generate(text);
  EXPECT_FALSE(g->ok);
  const std::string m = firstGen1(*g);
  // Over nat in native mode: no carrier to form the set over.
  EXPECT_NE(m.find("a set comprehension with a term over nat (the type nat is infinite"), std::string::npos) << m;
  EXPECT_NE(m.find("only {x : T | P} tested for membership"), std::string::npos) << m;
}

TEST(Generator, AComprehensionUsedAsASetValueIsRefused) {
  std::string text = kSmall;
  text.replace(text.find("var x : nat"), 11, "var x : nat, s : Set(nat)");
  text.replace(text.find("entry x = f(x) + 1"), 18, "entry s = {n : nat | n > 1}");
  auto g = generate(text);
  EXPECT_FALSE(g->ok);
  const std::string m = firstGen1(*g);
  EXPECT_NE(m.find("a set comprehension used as a set value over nat"), std::string::npos) << m;
}

TEST(Generator, AGenericFunctionUsedAsAValueIsRefused) {
  std::string text = kSmall;
  text.replace(text.find("function f(n : nat) : nat { }"), 29,
               "function f(n : nat) : nat { }\nfunction firstOf(s : Seq(?X)) : ?X { }");
  text.replace(text.find("var x : nat"), 11, "var x : nat, g : Seq(nat) -> nat");
  text.replace(text.find("entry x = f(x) + 1"), 18, "entry g = firstOf");
  auto g = generate(text);
  EXPECT_FALSE(g->ok);
  const std::string m = firstGen1(*g);
  EXPECT_NE(m.find("the generic function 'firstOf' as a value"), std::string::npos) << m;
  EXPECT_NE(m.find("pass a lambda that calls it instead"), std::string::npos) << m;
}

// The function_toolkit's totality tests need the carrier of the argument's function type; a
// sequence is no set of pairs in the semantics (squash has no value there).
TEST(Generator, FunctionToolkitCallsWithoutTheEnginesValueAreRefused) {
  struct Case {
    const char* entry;
    const char* message;
  };
  for (const Case& c : {Case{"entry x = if isTotal({(| x, 1 |)}) then 1 else 0 end",
                             "'isTotal' of a value whose type is not a function type (Set(nat * nat))"},
                        Case{"entry x = if isSurjection(r) then 1 else 0 end", "'isSurjection' over nat ("},
                        Case{"entry x = if squash(<1, 2>) == <1> then 1 else 0 end",
                             "'squash' of a value that is not a relation or a function (Seq(nat))"}}) {
    std::string text = kSmall;
    text.replace(text.find("package P\n"), 10, "package P\nimport function_toolkit::*\nimport sequence_toolkit::*\n");
    text.replace(text.find("var x : nat"), 11, "var x : nat, r : nat <-> nat");
    text.replace(text.find("entry x = f(x) + 1"), 18, c.entry);
    auto g = generate(text);
    EXPECT_FALSE(g->ok) << c.entry;
    const std::string m = firstGen1(*g);
    EXPECT_NE(m.find(c.message), std::string::npos) << m;
  }
}

TEST(Generator, ExactTypesUseTheCheckersSaturatingArithmetic) {
  codegen::GenerateOptions options;
  options.types = codegen::TypeMode::Exact;
  auto g = generate(kSmall, options);
  ASSERT_TRUE(g->ok);
  const std::string& machines = g->file("generated/machines.h")->text;
  // f(x) + 1 with x : nat and the default core_nat = {0..3} (2 ∪ the literal 3).
  EXPECT_NE(machines.find("robochart::exact::plus(fn::f(v_x), INT64_C(1), INT64_C(0), INT64_C(3))"), std::string::npos)
      << machines;
  EXPECT_NE(machines.find("std::int64_t v_x{};"), std::string::npos);
}

TEST(Generator, ExactTypesRefuseRealsThatAreNotIntegers) {
  std::string text = kSmall;
  text.replace(text.find("var x : nat"), 11, "var x : nat, y : real = 1.5");
  codegen::GenerateOptions options;
  options.types = codegen::TypeMode::Exact;
  auto g = generate(text, options);
  EXPECT_FALSE(g->ok);
  ASSERT_TRUE(g->diags.hasErrors());
  EXPECT_NE(g->diags.all().front().message.find("real literal"), std::string::npos) << g->diags.all().front().message;
}

TEST(Generator, RewritingKeepsTheUsersPlatformCode) {
  auto g = generate(kSmall);
  ASSERT_TRUE(g->ok);
  const auto dir = testRoot() / "rewrite";
  std::vector<std::string> written, kept, errors;
  ASSERT_TRUE(codegen::writeProject(g->files, dir.string(), written, kept, errors));
  EXPECT_TRUE(kept.empty());
  std::ofstream(dir / "platform" / "user_platform.cpp") << "// mine\n";
  std::ofstream(dir / "generated" / "module.h") << "// stale\n";
  written.clear();
  ASSERT_TRUE(codegen::writeProject(g->files, dir.string(), written, kept, errors));
  EXPECT_EQ(readText(dir / "platform" / "user_platform.cpp"), "// mine\n");
  EXPECT_EQ(readText(dir / "generated" / "module.h"), g->file("generated/module.h")->text);
  EXPECT_EQ(written.size(), 1u);  // only the file that changed
  EXPECT_EQ(kept.size(), 2u);     // user_platform.cpp and functions.cpp
}

TEST(Generator, RefusesAnElementThatIsNotAModule) {
  auto project = sema::checkBuffers({{"m.rct", kSmall}});
  const ast::Decl* machine = nullptr;
  for (const auto& f : project->model.files)
    for (const auto& item : f->items)
      if (item->kind == ast::ItemKind::StateMachine) machine = static_cast<const ast::Decl*>(item.get());
  ASSERT_NE(machine, nullptr);
  codegen::GeneratedProject out;
  DiagnosticEngine diags;
  EXPECT_FALSE(codegen::generateModule(project->model, *machine, {}, out, diags));
  EXPECT_TRUE(diags.hasErrors());
}

// Writes and builds a generated project in testRoot()/name; empty on success, else the output.
std::string buildProject(const Generated& g, const std::string& name) {
  const auto dir = testRoot() / name;
  std::vector<std::string> written, kept, errors;
  if (!codegen::writeProject(g.files, dir.string(), written, kept, errors)) return "cannot write";
  Shell build = shell("cmake -S " + dir.string() + " -B " + (dir / "build").string() +
                      " -DCMAKE_BUILD_TYPE=Debug \"-DCMAKE_CXX_FLAGS=-Wall -Wextra -Werror\" >/dev/null && cmake --build " +
                      (dir / "build").string() + " -j1");
  return build.status == 0 ? std::string() : build.output;
}

Shell runProject(const std::string& name, const std::string& script, const std::string& options) {
  const auto dir = testRoot() / name;
  std::ofstream(dir / "s.script") << script;
  return shell((dir / "build" / "M").string() + " --fast --script " + (dir / "s.script").string() + " " + options);
}

TEST(Generator, SmallModuleBuildsAndRuns) {
  auto g = generate(kSmall);
  ASSERT_TRUE(g->ok);
  ASSERT_EQ(buildProject(*g, "small"), "");
  Shell run = runProject("small", "a.1\na.5\na.2\n", "--trace -");
  EXPECT_EQ(run.status, 0) << run.output;
  // The condition reads the input variable: it is a predicate on the received value (as in the
  // semantics engine). a.1 (1 < 3): b, then x = f(1) + 1 = 1 on re-entry (the skeleton's f is 0,
  // as the semantics' function without a body); a.5 is refused and waits in its buffer until
  // a.2 replaces it (one place, overwriting): b again.
  // The header first (no project line: the library was given no paths), then the events.
  const std::vector<std::string> all = lines(run.output);
  ASSERT_GE(all.size(), 3u) << run.output;
  EXPECT_EQ(std::vector<std::string>(all.begin(), all.begin() + 3),
            (std::vector<std::string>{"# robochart trace", "# module: P::M", "# types: native"}));
  const std::vector<std::string> trace = traceEvents(run.output);
  EXPECT_EQ(trace, (std::vector<std::string>{"P::M::a.in.1", "P::M::b.out", "tock", "tock", "P::M::a.in.2",
                                             "P::M::b.out", "tock"}));
  EXPECT_EQ(replayTrace(g->project->model, *findModule(g->project->model, "M"), {}, trace), "");
}

// An empty script would run for ever, and a trace that cannot be written must not pass for a
// successful run: both are errors (exit 2) that say why.
TEST(Generator, AnEmptyScriptAndAnUnwritableTraceAreErrors) {
  auto g = generate(kSmall);
  ASSERT_TRUE(g->ok);
  ASSERT_EQ(buildProject(*g, "small-errors"), "");
  Shell run = runProject("small-errors", "", "--trace /dev/null");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("has no cycles"), std::string::npos) << run.output;
  run = runProject("small-errors", "", "--trace /dev/null --cycles 3");
  EXPECT_EQ(run.status, 0) << run.output;
  run = runProject("small-errors", "a.1\n", "--trace /dev/full");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("could not be written"), std::string::npos) << run.output;
}

// A machine that never lets time pass: the bound on moves per cycle reports it.
TEST(Generator, LivelockIsReportedNotLooped) {
  auto g = generate(R"(package P
interface I { event a }
robotic platform R { uses I }
stm S {
  uses I
  var k : nat
  initial i0
  state A { entry k = 1 }
  transition t0 { from i0 to A }
  transition t1 { from A to A }
}
controller C { uses I  sref s = S  connection C on a to s on a }
module M { rref r = R  cref c = C  connection r on a to c on a ( _async ) }
)");
  ASSERT_TRUE(g->ok);
  ASSERT_EQ(buildProject(*g, "livelock"), "");
  Shell run = runProject("livelock", "\n\n", "--max-steps 500 --trace /dev/null");
  EXPECT_EQ(run.status, 3) << run.output;
  EXPECT_NE(run.output.find("livelock"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace rc::testing
