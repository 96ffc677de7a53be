// Robustness: every expression of every corpus model evaluates to a value, Blocked or an
// Error with a message — never a crash — in both domains, with variables at their defaults.
#include "helpers.h"

#include <filesystem>

namespace rc::semantics::test {
namespace {

class DefaultsEnv : public Environment {
 public:
  explicit DefaultsEnv(const Instantiation& inst) : inst_(inst) {}
  bool lookup(const ast::Decl* d, Value& out) override {
    const sema::Type* t = inst_.model().typeOf(*d);
    if (!t) return false;
    out = inst_.domain().defaultValue(t);
    return true;
  }
  std::int64_t since(const ast::Decl*) override { return 1; }
  std::int64_t sinceEntry(const ast::Decl*) override { return 1; }

 private:
  const Instantiation& inst_;
};

void collect(const ast::Expr* e, std::vector<const ast::Expr*>& out) {
  if (e) out.push_back(e);
}
void collect(const ast::Stmt* s, std::vector<const ast::Expr*>& out) {
  if (!s) return;
  collect(s->expr.get(), out);
  collect(s->comm.value.get(), out);
  for (const auto& a : s->args) collect(a.get(), out);
  for (const auto& c : s->children) collect(c.get(), out);
}
void collect(const ast::Item* i, std::vector<const ast::Expr*>& out) {
  if (const auto* vl = ast::as<ast::VarList>(i))
    for (const auto& v : vl->vars) collect(v->init.get(), out);
  if (const auto* t = ast::as<ast::TransitionDecl>(i)) {
    collect(t->condition.get(), out);
    collect(t->deadline.get(), out);
    collect(t->action.get(), out);
    if (t->trigger) collect(t->trigger->value.get(), out);
  }
  if (const auto* a = ast::as<ast::StateAction>(i)) collect(a->body.get(), out);
  if (const auto* c = dynamic_cast<const ast::ContainerDecl*>(i))
    for (const auto& sub : c->items) collect(sub.get(), out);
}

TEST(CorpusEvaluation, EveryExpressionEvaluatesOrReportsWhy) {
  namespace fs = std::filesystem;
  fs::path corpus = fs::path(RC_CORPUS_DIR);
  if (!fs::exists(corpus / "robochart-tests")) GTEST_SKIP() << "corpus not found at " << corpus;
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(corpus / "robochart-tests"))
    if (e.is_directory()) dirs.push_back(e.path());
  dirs.push_back(corpus / "navigation-case-study" / "RoboChart");
  std::sort(dirs.begin(), dirs.end());
  size_t total = 0, ok = 0;
  for (const fs::path& dir : dirs) {
    auto p = sema::checkPaths({dir.string()});
    std::vector<const ast::Expr*> exprs;
    for (const auto& f : p->model.files)
      if (!p->model.isBuiltin(f.get()))
        for (const auto& it : f->items) collect(it.get(), exprs);
    for (DomainKind kind : {DomainKind::Finite, DomainKind::Concrete}) {
      InstantiationRequest req;
      req.domain = kind;
      DiagnosticEngine d;
      auto inst = instantiate(p->model, req, d);
      ASSERT_NE(inst, nullptr);
      ExpressionEvaluator ev(*inst);
      DefaultsEnv env(*inst);
      for (const ast::Expr* e : exprs) {
        Value v;
        EvalStatus s = ev.evaluate(*e, env, v);
        ++total;
        if (s == EvalStatus::Ok) ++ok;
        else EXPECT_FALSE(ev.message().empty()) << dir;
        if (s != EvalStatus::Ok && std::getenv("RC_SHOW_FAILURES"))
          std::printf("%s %s: %s\n", dir.filename().c_str(), kind == DomainKind::Finite ? "finite" : "concrete",
                      ev.message().c_str());
      }
    }
  }
  RecordProperty("evaluated", std::to_string(ok) + " of " + std::to_string(total));
  std::printf("%zu of %zu corpus expressions evaluate\n", ok, total);
  EXPECT_GT(total, 100u);
  EXPECT_GT(ok * 10, total * 8) << ok << " of " << total;  // the vast majority evaluates
}

}  // namespace
}  // namespace rc::semantics::test
