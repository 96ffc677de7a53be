// The generator on the modules of ../shared/corpus (skipped when it is absent; a long run, only
// with RC_CODEGEN_CORPUS=1): each module the generator accepts is built with -Wall -Wextra
// -Werror and run on random scripts over its input events; every trace of a run that met its
// deadlines must be a trace of the module's semantics (finite instantiation), generated with --types exact.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "codegen/generated_project.h"
#include "codegen/random_scripts.h"
#include "codegen/trace_replay.h"
#include "semantics/system_build.h"

namespace rc::testing {
namespace {

// Script tokens for every value of every directional channel (at most 4 values each).
std::vector<std::string> inputTokens(const BuiltProject& p) {
  DiagnosticEngine diags;
  semantics::InstantiationRequest request;
  request.timed = true;
  auto inst = semantics::instantiate(p.project->model, request, diags);
  std::vector<std::string> out;
  if (!inst) return out;
  auto s = semantics::buildStructure(p.project->model, *p.module, *inst, true, diags);
  if (!s) return out;
  for (const auto& c : s->channels) {
    if (!c.directional || c.components.size() > 1) continue;
    std::string name = c.name.substr(c.name.rfind("::") + 2);
    if (c.components.empty()) {
      out.push_back(name);
      continue;
    }
    const auto* values = inst->domain().carrier(c.components[0], nullptr);
    if (!values) continue;
    for (std::size_t k = 0; k < values->size() && k < 4; ++k)
      out.push_back(name + "." + semantics::toEventString((*values)[k], p.project->model));
  }
  return out;
}

TEST(Corpus, GeneratedModulesGiveTracesOfTheirSemantics) {
  if (!std::getenv("RC_CODEGEN_CORPUS")) GTEST_SKIP() << "set RC_CODEGEN_CORPUS=1 for the corpus run";
  const std::filesystem::path corpus = RC_CORPUS_DIR;
  if (!std::filesystem::exists(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
  int modules = 0, generated = 0, runs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus / "robochart-tests")) {
    if (!entry.is_directory()) continue;
    auto project = sema::checkPaths({entry.path().string()});
    if (project->diags.hasErrors()) continue;
    std::vector<std::string> names;
    for (const auto& f : project->model.files)
      for (const auto& item : f->items)
        if (item->kind == ast::ItemKind::Module) names.push_back(static_cast<const ast::Decl*>(item.get())->name.text);
    for (const std::string& name : names) {
      ++modules;
      // Exact types: the finite semantics the traces are replayed on saturates the same way.
      const BuiltProject& p = builtModel(entry.path().string(), name, {}, true);
      if (p.error.rfind("generation failed", 0) == 0) continue;  // not supported yet
      ++generated;
      ASSERT_TRUE(p.error.empty()) << entry.path() << " " << name << ": " << p.error;
      std::mt19937 rng(1);
      const auto tokens = inputTokens(p);
      for (int k = 0; k < 10; ++k) {
        const std::string script = tokens.empty() ? std::string("\n\n\n\n\n\n") : randomScript(rng, tokens, 10);
        auto r = p.run("corpus", script, "--cycles 10 --max-steps 10000");
        if (r.status != 0) continue;  // a missed deadline or a livelock was reported
        ++runs;
        EXPECT_EQ(replayTrace(p.project->model, *p.module, p.sets, r.trace), "")
            << entry.path() << " " << name << "\nscript:\n" << script;
      }
    }
  }
  std::printf("corpus: %d modules, %d generated, %d runs replayed\n", modules, generated, runs);
}

}  // namespace
}  // namespace rc::testing
