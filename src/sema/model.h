// The resolved, typed Model of a project: the parsed files plus side tables that sema fills in.
// The AST stays purely syntactic; every resolution result is found here by node address.
//
// Who fills what:
//   project.cpp   — files (user files first, then the built-in standard packages)
//   resolve.cpp   — packages, qualifiedName, parent, target (every reference), declType
//   typecheck.cpp — exprType (every expression of the model), type diagnostics
//   rules/*.cpp   — only reads the Model and reports well-formedness diagnostics
#pragma once

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "sema/types.h"
#include "syntax/ast.h"
#include "syntax/diagnostics.h"
#include "syntax/source.h"

namespace rc::sema {

struct Package {
  std::string name;                          // "a::b"; "" for elements of files without `package`
  std::vector<const ast::File*> files;
  // Top-level elements by simple name, in file then source order (a name can repeat: Uniq warning).
  std::multimap<std::string, const ast::Decl*> elements;
  bool builtin = false;                      // one of the standard packages shipped with the tool
};

struct Model {
  SourceManager* sources = nullptr;
  std::vector<std::unique_ptr<ast::File>> files;  // every parsed file of the project
  std::vector<const ast::File*> builtinFiles;     // the standard packages (also in `files`)
  TypeTable types;

  std::map<std::string, Package> packages;        // by package name

  // The enclosing item of every item (member → container, top-level → null), and the file of
  // every top-level item.
  std::unordered_map<const ast::Item*, const ast::Item*> parent;
  std::unordered_map<const ast::Item*, const ast::File*> fileOf;
  // Fully qualified name of every named element that has one ("pkg::Stm::S0").
  std::unordered_map<const ast::Decl*, std::string> qualifiedName;

  // What each reference resolved to. Keys are the addresses of the reference nodes:
  // QualifiedNames (types, interface refs, sref/cref/rref/opref targets, callees, NameRef,
  // EnumLit, assertion operands, sinceEntry states, input variables, LValue bases) and Names
  // (transition from/to, events of communications, clocks in resets/since, connection
  // endpoints and their events, with-clause constants). Missing key = not resolved (an error
  // was reported).
  std::unordered_map<const ast::QualifiedName*, const ast::Decl*> qnTarget;
  std::unordered_map<const ast::Name*, const ast::Decl*> nameTarget;

  // Types of declarations that have one (Var, Param, Event (unit when untyped), Field,
  // Function: its result type), and of every expression.
  std::unordered_map<const ast::Decl*, const Type*> declType;
  std::unordered_map<const ast::Expr*, const Type*> exprType;

  // Binders of quantifiers, lambdas, `the`, comprehensions, `let` and communication filters are
  // not Decls: a NameRef naming one maps to the binder's Name node (inside its ast::Binder or
  // ast::LetBinding) here instead of in qnTarget, and the binder's type is in binderType.
  std::unordered_map<const ast::QualifiedName*, const ast::Name*> binderTarget;
  std::unordered_map<const ast::Name*, const Type*> binderType;
  // The type every type expression of the model denotes (casts, binders, declarations).
  std::unordered_map<const ast::TypeExpr*, const Type*> typeExprType;

  const ast::Decl* target(const ast::QualifiedName& qn) const {
    auto it = qnTarget.find(&qn);
    return it == qnTarget.end() ? nullptr : it->second;
  }
  const ast::Decl* target(const ast::Name& n) const {
    auto it = nameTarget.find(&n);
    return it == nameTarget.end() ? nullptr : it->second;
  }
  const Type* typeOf(const ast::Expr& e) const {
    auto it = exprType.find(&e);
    return it == exprType.end() ? nullptr : it->second;
  }
  const Type* typeOf(const ast::TypeExpr& t) const {
    auto it = typeExprType.find(&t);
    return it == typeExprType.end() ? nullptr : it->second;
  }
  const ast::Name* binderOf(const ast::QualifiedName& qn) const {
    auto it = binderTarget.find(&qn);
    return it == binderTarget.end() ? nullptr : it->second;
  }
  const Type* typeOf(const ast::Decl& d) const {
    auto it = declType.find(&d);
    return it == declType.end() ? nullptr : it->second;
  }
  const ast::Item* parentOf(const ast::Item& i) const {
    auto it = parent.find(&i);
    return it == parent.end() ? nullptr : it->second;
  }
  bool isBuiltin(const ast::File* f) const;
};

}  // namespace rc::sema
