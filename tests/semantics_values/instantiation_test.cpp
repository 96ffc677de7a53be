// Finite instantiation: defaults, the literal range, the five levels overriding each other,
// RoboTool's constant names, function bodies from CSP, and every corpus assertion file.
#include "helpers.h"

#include <filesystem>
#include <fstream>

namespace rc::semantics::test {
namespace {

const ast::AssertionDecl* firstAssertion(const sema::Project& p) {
  for (const auto& f : p.model.files)
    if (f->isAssertions)
      for (const auto& it : f->items)
        if (const auto* a = ast::as<ast::AssertionDecl>(it.get())) return a;
  return nullptr;
}

TEST(Instantiation, DefaultsAndTheLiteralRange) {
  Fixture small(machineModel("const k : nat\nvar x : nat = 1\n"));
  ASSERT_NE(small.inst, nullptr);
  EXPECT_EQ(small.inst->bounds().natMax, 2);
  EXPECT_EQ(small.inst->bounds().intMin, -2);
  EXPECT_EQ(small.inst->bounds().clockMax, 10);
  EXPECT_EQ(small.constant("k"), "0");
  Fixture wide(machineModel("var x : nat = 7\n"));
  EXPECT_EQ(wide.inst->bounds().natMax, 7);
  EXPECT_EQ(wide.inst->bounds().intMax, 7);
  EXPECT_EQ(wide.inst->bounds().realMax, 7);
  EXPECT_EQ(wide.inst->bounds().intMin, -2);
}

TEST(Instantiation, ConstantInitialisersAreLevelOne) {
  Fixture f(machineModel("const a : nat = 1\nconst b : nat = a + 1\nconst c : boolean\nconst l : Loc\n",
                         "enumeration Loc { left right }\n"));
  EXPECT_EQ(f.constant("b"), "2");
  EXPECT_EQ(f.constant("a"), "1");
  EXPECT_EQ(f.constant("c"), "true");
  EXPECT_EQ(f.constant("l"), "Loc::left");
}

TEST(Instantiation, EachLevelOverridesTheOneBefore) {
  std::string rct = machineModel("const k : nat = 1\nconst m : nat\n");
  std::string assertions =
      "csp Bounds csp-begin\nnametype core_nat = {0..3}\nconst_P_S_k = 3\nconst_P_S_m = 2\ncsp-end\n"
      "assertion A: P::S is deadlock-free with constant k of S set to 2\n";
  // Level 3 over level 1.
  Fixture l3(rct, assertions);
  ASSERT_EQ(errorsOf(*l3.project), "");
  ASSERT_EQ(errorsOf(l3.diags), "");
  EXPECT_EQ(l3.inst->bounds().natMax, 3);
  EXPECT_EQ(l3.constant("k"), "3");
  EXPECT_EQ(l3.constant("m"), "2");
  // Level 4 over level 3.
  InstantiationRequest req;
  {
    auto p = sema::checkBuffers({{"m.rct", rct}, {"a.assertions", assertions}});
    req.with = &firstAssertion(*p)->with;
    for (const auto& f : p->model.files)
      if (f->isAssertions) req.assertionsFile = f.get();
    DiagnosticEngine d;
    auto inst = instantiate(p->model, req, d);
    ASSERT_EQ(errorsOf(d), "");
    const ast::Decl* k = nullptr;
    for (const auto& [decl, q] : p->model.qualifiedName)
      if (q == "P::S::k") k = decl;
    EXPECT_EQ(toSourceString(inst->constant(k)), "2");
    // Level 5 over level 4, for bounds and constants; names in every accepted form.
    req.sets = {{"core_nat", "{0..4}"}, {"S::k", "4"}, {"const_P_S_m", "1"}};
    DiagnosticEngine d5;
    auto inst5 = instantiate(p->model, req, d5);
    ASSERT_EQ(errorsOf(d5), "");
    EXPECT_EQ(inst5->bounds().natMax, 4);
    EXPECT_EQ(toSourceString(inst5->constant(k)), "4");
    bool described = false;
    for (const std::string& line : inst5->describe()) described |= line == "P::S::k = 4 from --set S::k";
    EXPECT_TRUE(described);
  }
}

TEST(Instantiation, TimingOfCspBlocks) {
  std::string rct = machineModel("const k : nat\n");
  std::string assertions =
      "timed csp T csp-begin\nconst_P_S_k = 1\ncsp-end\nuntimed csp U csp-begin\nconst_P_S_k = 2\ncsp-end\n";
  Fixture untimed(rct, assertions);
  EXPECT_EQ(untimed.constant("k"), "2");
  InstantiationRequest req;
  req.timed = true;
  Fixture timed(rct, assertions, req);
  EXPECT_EQ(timed.constant("k"), "1");
}

TEST(Instantiation, InstanceFormOfConstantNames) {
  std::string rct =
      "package P\nstm S { const k : nat\ninitial i0\nstate s0 { }\ntransition t0 { from i0 to s0 } }\n"
      "controller C { sref s1 = S }\n";
  Fixture f(rct, "csp X csp-begin\nconst_P_C_s1_k = 2\ncsp-end\n");
  ASSERT_EQ(errorsOf(f.diags), "");
  EXPECT_EQ(f.constant("k"), "2");
}

TEST(Instantiation, BadSetsAreDiagnostics) {
  InstantiationRequest req;
  req.sets = {{"nosuch", "1"}, {"core_nat", "{"}, {"core_int", "true"}};
  Fixture f(machineModel("const k : nat\n"), "", req);
  ASSERT_NE(f.inst, nullptr);
  EXPECT_GE(f.diags.errorCount(), 3u) << errorsOf(f.diags);
  EXPECT_EQ(f.inst->bounds().intMin, -2);
}

TEST(Instantiation, FunctionBodiesFromCsp) {
  std::string rct = machineModel(
      "const a : nat = addOne(1)\nconst b : nat = addOne(2)\nconst c : nat = noBody(1)\n"
      "const d : Seq(Loc) = flip(<Loc::left>)\n",
      "enumeration Loc { left right }\n"
      "function addOne(n : nat) : nat { }\nfunction noBody(n : nat) : nat { }\n"
      "function flip(s : Seq(Loc)) : Seq(Loc) { }\n");
  std::string assertions =
      "csp F csp-begin\nP_addOne(n) = Plus(n, 1, core_nat)\n"
      "flip(<x>) = <if x == P_Loc_left then P_Loc_right else P_Loc_left>\ncsp-end\n";
  Fixture f(rct, assertions);
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_EQ(errorsOf(f.diags), "");
  EXPECT_EQ(f.value("a"), "2");
  EXPECT_EQ(f.value("b"), "2");  // Plus saturates in CSP too
  EXPECT_EQ(f.value("c"), "0");  // no body: the default
  EXPECT_EQ(f.value("d"), "<Loc::right>");
}

TEST(Instantiation, InstantiationsCspUnderARoot) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("rc_values_inst_" + std::to_string(::getpid()));
  fs::create_directories(dir / "csp-gen" / "timed");
  std::ofstream(dir / "csp-gen" / "instantiations.csp") << "nametype core_int = { -3..3}\nconst_P_S_k = 1\n";
  std::ofstream(dir / "csp-gen" / "timed" / "instantiations.csp") << "nametype core_int = { -4..4}\n";
  InstantiationRequest req;
  req.roots = {dir.string()};
  Fixture untimed(machineModel("const k : nat\n"), "", req);
  EXPECT_EQ(untimed.inst->bounds().intMin, -3);
  EXPECT_EQ(untimed.constant("k"), "1");
  req.timed = true;
  Fixture timed(machineModel("const k : nat\n"), "", req);
  EXPECT_EQ(timed.inst->bounds().intMin, -4);
  EXPECT_EQ(timed.constant("k"), "0");
  // Level 3 (the assertion file's csp blocks) over level 2.
  req.timed = false;
  Fixture both(machineModel("const k : nat\n"), "csp B csp-begin\nnametype core_int = { -1..1}\ncsp-end\n", req);
  EXPECT_EQ(both.inst->bounds().intMin, -1);
  EXPECT_EQ(both.constant("k"), "1");  // still from instantiations.csp
  fs::remove_all(dir);
}

TEST(Instantiation, NavigationCaseStudyInstantiations) {
  std::string root = std::string(RC_CORPUS_DIR) + "/navigation-case-study/RoboChart";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "corpus not found at " << root;
  auto p = sema::checkPaths({root});
  InstantiationRequest req;
  req.roots = {root};
  DiagnosticEngine d;
  auto inst = instantiate(p->model, req, d);
  ASSERT_NE(inst, nullptr);
  EXPECT_EQ(errorsOf(d), "");
  EXPECT_EQ(inst->bounds().natMin, 0);
}

// A bound or constant given with --set (level 5) replaces its instantiations.csp definition,
// which is then not evaluated: the way past a file that does not evaluate. Without --set, the
// failure is reported once, with the command line that gets past it.
TEST(Instantiation, CommandLineReplacesACspDefinitionThatDoesNotEvaluate) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("rc_values_broken_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "instantiations.csp") << "nametype core_nat = {0..undefinedBound}\n"
                                                "const_P_S_k = undefinedValue(1)\nconst_P_S_m = card(core_nat)\n";
  const std::string rct = machineModel("const k : nat\nconst m : nat\n");
  InstantiationRequest req;
  req.roots = {dir.string()};
  Fixture broken(rct, "", req);
  const std::string errors = errorsOf(broken.diags);
  EXPECT_NE(errors.find("core_nat ("), std::string::npos) << errors;
  EXPECT_NE(errors.find("--set 'core_nat={0..2}'"), std::string::npos) << errors;
  const auto once = [&](const std::string& text) {
    const size_t at = errors.find(text);
    return at != std::string::npos && errors.find(text, at + 1) == std::string::npos;
  };
  EXPECT_TRUE(once("'undefinedBound' is not defined")) << errors;
  req.sets = {{"core_nat", "{0..4}"}, {"k", "3"}};
  Fixture fixed(rct, "", req);
  EXPECT_EQ(errorsOf(fixed.diags), "");
  EXPECT_EQ(fixed.inst->bounds().natMax, 4);
  EXPECT_EQ(fixed.constant("k"), "3");
  EXPECT_EQ(fixed.constant("m"), "5");  // CSP sees the command line's core_nat
  fs::remove_all(dir);
}

// Names of RoboTool's CSP library that its instantiations.csp files use, by hand-computed values.
TEST(Instantiation, RoboToolLibraryNamesInCsp) {
  std::string rct = machineModel("const a : nat\nconst b : nat\nconst c : nat\nconst d : nat\nconst e : nat\n");
  std::string assertions =
      "csp L csp-begin\nconst_P_S_a = calc_type_min({3,1,2})\nconst_P_S_b = calc_type_max({3,1,2})\n"
      "const_P_S_c = card(LSeq({0,1},2))\nconst_P_S_d = card(funcToSet(\\ x @ x + 1, {0,1,2}))\n"
      "const_P_S_e = calc_type_max({ -3, -1})\ncsp-end\n";
  Fixture f(rct, assertions);
  ASSERT_EQ(errorsOf(*f.project), "");
  ASSERT_EQ(errorsOf(f.diags), "");
  EXPECT_EQ(f.constant("a"), "1");
  EXPECT_EQ(f.constant("b"), "3");
  EXPECT_EQ(f.constant("c"), "7");  // <>, two of length 1, four of length 2
  EXPECT_EQ(f.constant("d"), "3");
  EXPECT_EQ(f.constant("e"), "0");  // RoboTool's maximum starts at 0
}

TEST(Instantiation, NegativeRangeWithoutASpaceGetsAHint) {
  InstantiationRequest req;
  req.sets = {{"core_int", "{-3..3}"}};
  Fixture f(machineModel("const k : int\n"), "", req);
  const std::string errors = errorsOf(f.diags);
  EXPECT_NE(errors.find("write '{ -3..3}'"), std::string::npos) << errors;
}

// The case studies' timed instantiations.csp define the bounds through themselves and the models'
// given types; with the bounds on the command line, the rest (constants of function type built
// with funcToSet) evaluates.
TEST(Instantiation, CaseStudiesTimedWithBoundsOnTheCommandLine) {
  for (const std::string study : {"navigation-case-study", "laptop-refurbishing-case-study"}) {
    std::string root = std::string(RC_CORPUS_DIR) + "/" + study + "/RoboChart";
    if (!std::filesystem::exists(root)) GTEST_SKIP() << "corpus not found at " << root;
    auto p = sema::checkPaths({root});
    InstantiationRequest req;
    req.roots = {root};
    req.timed = true;
    DiagnosticEngine without;
    instantiate(p->model, req, without);
    EXPECT_NE(errorsOf(without).find("INST10"), std::string::npos) << study;
    req.sets = {{"core_nat", "{0..2}"}, {"core_int", "{ -2..2}"}, {"core_real", "{ -2..2}"}};
    DiagnosticEngine with;
    auto inst = instantiate(p->model, req, with);
    ASSERT_NE(inst, nullptr);
    EXPECT_EQ(errorsOf(with), "") << study;
  }
}

// Every robochart-tests project with each of its assertion files, timed and untimed.
TEST(Instantiation, CorpusAssertionFilesInstantiateWithoutErrors) {
  namespace fs = std::filesystem;
  fs::path corpus = fs::path(RC_CORPUS_DIR) / "robochart-tests";
  if (!fs::exists(corpus)) GTEST_SKIP() << "corpus not found at " << corpus;
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(corpus))
    if (e.is_directory()) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  size_t files = 0;
  for (const fs::path& dir : dirs) {
    auto p = sema::checkPaths({dir.string()});
    for (const auto& f : p->model.files) {
      if (!f->isAssertions) continue;
      for (bool timed : {false, true}) {
        InstantiationRequest req;
        req.timed = timed;
        req.assertionsFile = f.get();
        req.roots = {dir.string()};
        DiagnosticEngine d;
        auto inst = instantiate(p->model, req, d);
        ASSERT_NE(inst, nullptr) << dir;
        EXPECT_EQ(errorsOf(d), "") << dir << (timed ? " (timed)" : " (untimed)");
        for (const auto& it : f->items)
          if (const auto* a = ast::as<ast::AssertionDecl>(it.get()); a && !a->with.empty()) {
            req.with = &a->with;
            DiagnosticEngine dw;
            auto withInst = instantiate(p->model, req, dw);
            EXPECT_EQ(errorsOf(dw), "") << dir << " assertion " << a->name.text;
          }
      }
      ++files;
    }
  }
  EXPECT_GT(files, 40u);
}

}  // namespace
}  // namespace rc::semantics::test

namespace rc::semantics::test {
namespace {

// The corpus's uninterpreted functions with CSP bodies, called as the engine would.
TEST(Instantiation, CorpusFunctionBodies) {
  namespace fs = std::filesystem;
  fs::path corpus = fs::path(RC_CORPUS_DIR) / "robochart-tests";
  if (!fs::exists(corpus)) GTEST_SKIP() << "corpus not found at " << corpus;
  struct Case {
    const char* dir;
    const char* function;
    std::vector<Value> args;
    const char* expected;
  };
  std::vector<Case> cases = {
      {"FunctionToolkitCallTest", "FunctionToolkitCallTest::addOne", {Value::integer(1)}, "2"},
      {"FunctionToolkitCallTest", "FunctionToolkitCallTest::addOne", {Value::integer(2)}, "2"},
      {"FunctionToolkitCallMultiArgTest", "FunctionToolkitCallMultiArgTest::add", {Value::integer(1), Value::integer(1)}, "2"},
  };
  for (const Case& c : cases) {
    auto p = sema::checkPaths({(corpus / c.dir).string()});
    InstantiationRequest req;
    for (const auto& f : p->model.files)
      if (f->isAssertions) req.assertionsFile = f.get();
    DiagnosticEngine d;
    auto inst = instantiate(p->model, req, d);
    ASSERT_NE(inst, nullptr);
    const ast::FunctionDecl* fn = nullptr;
    for (const auto& [decl, q] : p->model.qualifiedName)
      if (q == c.function) fn = ast::as<ast::FunctionDecl>(decl);
    ASSERT_NE(fn, nullptr) << c.function;
    Value out;
    std::string why;
    ASSERT_EQ(inst->callFunction(fn, c.args, out, &why), EvalStatus::Ok) << why;
    EXPECT_EQ(toSourceString(out), c.expected) << c.function;
  }
}

}  // namespace
}  // namespace rc::semantics::test

namespace rc::semantics::test {
namespace {

TEST(Instantiation, UserFunctionAsAValueIsItsGraph) {
  std::string rct = machineModel(
      "const a : nat = (override(addOne, {(| 0, 2 |)}) as nat -> nat)(0)\n"
      "const b : nat = (override(addOne, {(| 0, 2 |)}) as nat -> nat)(1)\n",
      "function addOne(n : nat) : nat { }\n");
  Fixture f(rct, "csp F csp-begin\nP_addOne(n) = Plus(n, 1, core_nat)\ncsp-end\n");
  ASSERT_EQ(errorsOf(*f.project), "");
  EXPECT_EQ(f.value("a"), "2");
  EXPECT_EQ(f.value("b"), "2");
}

}  // namespace
}  // namespace rc::semantics::test
