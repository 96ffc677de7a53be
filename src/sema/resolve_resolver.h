// Private to resolve*.cpp: the resolver's state and its passes.
#pragma once

#include <unordered_map>
#include <functional>

#include "sema/resolve_internal.h"

namespace rc::sema::detail {

class Resolver {
 public:
  Resolver(Model& m, DiagnosticEngine& d) : model_(m), diags_(d) {}
  void run();

 private:
  // --- resolve.cpp: indexing, file scopes, top-level lookups, reporting
  void indexFiles();
  void indexMember(const ast::Item& item, const ast::Item* parent, const ast::File* file,
                   const std::string& prefix);
  void buildFileScopes();
  void warnNonUnique();
  const FileScope& scopeOf(const ast::File* f) const { return scopes_.at(f); }
  const FileScope& scopeOfItem(const ast::Item* item) const;

  // All declarations named `name` that the file sees at top level, from the nearest level
  // that has any that satisfy `w`.
  std::vector<const ast::Decl*> lookupTop(const FileScope& fs, const std::string& name, Want w) const;
  // A (possibly qualified) name of a top-level element or of something inside one.
  // Reports L0 / Ambiguous with `code` unless `quiet`.
  const ast::Decl* resolveQN(const ast::QualifiedName& qn, const FileScope& fs, Want w,
                             const std::string& code, bool quiet = false);
  // Candidates for `qn` (no reporting): follows package prefixes, then members.
  std::vector<const ast::Decl*> candidatesQN(const ast::QualifiedName& qn, const FileScope& fs, Want w) const;
  std::vector<std::string> topNames(const FileScope& fs, Want w) const;

  // "Couldn't resolve reference to <kind> '<name>'" with a did-you-mean note and a hint.
  Diagnostic& unresolved(const std::string& code, SourceRange range, const std::string& kind,
                         const std::string& name, const std::vector<std::string>& candidates,
                         const std::string& hint = "");
  void ambiguous(SourceRange range, const std::string& name, const std::vector<const ast::Decl*>& decls);
  // Two declarations of the same kind and name whose text is the same after whitespace (and
  // comment) normalisation: the same declaration repeated in two files, or a copied file.
  bool identical(const ast::Decl* a, const ast::Decl* b) const;
  // When every candidate is identical to the earliest one (project order), keeps that one:
  // uses resolve to the first declaration. Each dropped declaration is warned about once
  // (`Uniq`, with a note), unless warnNonUnique already did so.
  void preferFirstIdentical(std::vector<const ast::Decl*>& cands);
  // Is `d` inside a declaration already warned about as a repetition?
  bool insideWarnedRepeat(const ast::Decl* d) const;
  mutable std::map<const ast::Decl*, std::string> normalText_;
  std::set<const ast::Decl*> warnedIdentical_;
  void bind(const ast::QualifiedName& qn, const ast::Decl* d) { if (d) model_.qnTarget[&qn] = d; }
  void bind(const ast::Name& n, const ast::Decl* d) { if (d) model_.nameTarget[&n] = d; }

  // --- resolve_elements.cpp: top-level elements and architecture
  void resolveHeaders();  // interface refs and reference targets, everywhere
  void resolveHeadersIn(const ast::Item& item, const FileScope& fs);
  void resolveBodies();
  void resolveElement(const ast::Item& item, const FileScope& fs);
  void resolveContainerDecls(const ast::ContainerDecl& c, const FileScope& fs, const MemberScope& ms);
  void resolveConnection(const ast::ConnectionDecl& cn, const ast::ContainerDecl& owner, const FileScope& fs);
  MemberScope membersOf(const ast::ContainerDecl& c) const;
  std::vector<const ast::Decl*> eventsOfEndpoint(const ast::Decl* endpoint) const;

  // --- resolve_machine.cpp: machine bodies, statements, expressions
 public:
  // Where a name inside a body is looked up.
  struct Ctx {
    const FileScope* fs = nullptr;
    const MemberScope* ms = nullptr;
    const ast::ContainerDecl* machine = nullptr;    // stm or operation, for sinceEntry
    const ast::ContainerDecl* container = nullptr;  // the innermost node container (stm, operation, state)
    std::vector<const ast::Name*> binders;        // innermost last
  };

 private:
  void resolveMachine(const ast::ContainerDecl& machine, const FileScope& fs);
  void resolveNodeContainer(const ast::ContainerDecl& c, Ctx& ctx);
  // The nodes of one container, and by name (resolveNodeContainer builds it once).
  struct NodeIndex {
    std::vector<const ast::Decl*> all;
    std::unordered_map<std::string, std::vector<const ast::Decl*>> byName;
    const std::vector<const ast::Decl*>& named(const std::string& name) const {
      static const std::vector<const ast::Decl*> kNone;
      auto it = byName.find(name);
      return it == byName.end() ? kNone : it->second;
    }
  };
  void resolveTransition(const ast::TransitionDecl& t, const ast::ContainerDecl& c, const NodeIndex& nodes, Ctx& ctx);
  void resolveComm(const ast::Communication& comm, Ctx& ctx);
  void resolveStmt(const ast::Stmt* s, Ctx& ctx);
  void resolveVariableRef(const ast::QualifiedName& qn, Ctx& ctx, const char* what);
  void resolveClock(const ast::Name& n, SourceRange range, Ctx& ctx);
  void resolveClockQN(const ast::QualifiedName& qn, Ctx& ctx);
  void resolveSinceEntry(const ast::QualifiedName& qn, Ctx& ctx);
  void resolveExpr(const ast::Expr* e, Ctx& ctx);
  void resolveType(const ast::TypeExpr* t, Ctx& ctx);
  void resolveVarList(const ast::VarList& vl, Ctx& ctx);
  void resolveNameRef(const ast::Expr& e, Ctx& ctx);
  void resolveEnumLit(const ast::Expr& e, Ctx& ctx);
  void pushBinders(const std::vector<ast::Binder>& bs, Ctx& ctx);
  std::vector<const ast::Decl*> visibleEnumLiterals(const FileScope& fs, const std::string& name) const;

  // --- resolve_assertions.cpp
  void resolveAssertionFile(const ast::File& f);
  const ast::Decl* resolveAssertionName(const ast::QualifiedName& qn, const ast::File& f, const std::string& what);
  void resolveWith(const ast::WithParam& w, const ast::File& f);

  // --- resolve_types.cpp
  void computeDeclTypes();

  Model& model_;
  DiagnosticEngine& diags_;
  std::unordered_map<const ast::File*, FileScope> scopes_;
  // Declarations that carry a type expression, for computeDeclTypes.
  std::vector<std::pair<const ast::Decl*, const ast::TypeExpr*>> typedDecls_;
  std::vector<std::pair<const ast::Name*, const ast::TypeExpr*>> typedBinders_;
  std::vector<const ast::TypeExpr*> typeExprs_;
  std::vector<const ast::FunctionDecl*> functions_;
  std::vector<const ast::Decl*> allDecls_;  // every named declaration, in file and source order
};

}  // namespace rc::sema::detail
