#pragma once
// Syntax tree of the CSPM subset: declarations and expressions. Processes are kept as raw text
// for now (Decl::Kind::UnparsedProcess); the refinement issue parses them.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "syntax/source.h"

namespace rc::csp {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  enum class Kind {
    Int,         // num
    Bool,        // num = 0/1
    String,      // name holds the contents
    Char,        // num holds the character's byte ('a')
    Name,        // name (possibly qualified a::b)
    Unary,       // name = "-", "not", "#"; kids[0]
    Binary,      // name = operator spelling ("+", "and", "==", "^", ...); kids[0], kids[1]
    Dot,         // kids: the dotted parts, flattened (A.1.x)
    If,          // kids: cond, then, else
    Let,         // decls; kids[0] = body
    Lambda,      // kids: params..., body (last)
    Apply,       // kids[0] = function, kids[1..] = arguments
    Tuple,       // kids (>= 2)
    SetLit,      // kids: elements
    SetRange,    // kids: low, high
    SetCompr,    // kids[0] = element, kids[1..] = statements (Generator or a condition)
    SeqLit,      // kids: elements
    SeqRange,    // kids: low, high
    SeqCompr,    // as SetCompr, for <e | stmts>
    EventSet,    // {| kids |}
    Generator,   // pattern <- set: kids[0] = pattern, kids[1] = set
  };
  Kind kind;
  SourceRange range;
  std::string name;
  int64_t num = 0;
  std::vector<ExprPtr> kids;
  std::vector<struct Decl> decls;  // Let only
  uint32_t height = 0;             // the parsers' cache of treeHeight (0: not computed)

  Expr(Kind k, SourceRange r) : kind(k), range(r) {}
};

struct Constructor {  // of a datatype: Name.T1.T2
  std::string name;
  SourceRange range;
  std::vector<ExprPtr> fields;
};

struct Decl {
  enum class Kind {
    Nametype,         // nametype name = body
    Definition,       // name = body, or name(params) = body (one clause of a function)
    Datatype,         // datatype name = constructors
    Channel,          // channel names : fields   (fields empty for an untyped channel)
    Include,          // include "path" (recorded, not read)
    UnparsedProcess,  // name [params] = <process text>: kept raw for the process parser
    Timed,            // Timed(args) { nested declarations }: args in params, nested in nested
    Other,            // assert / transparent / external ...: kept raw
  };
  Kind kind;
  SourceRange range;      // the whole declaration
  SourceRange nameRange;  // the defined name (first name of a channel declaration)
  std::string name;       // defined name; include path for Include
  std::vector<std::string> names;  // Channel: every declared name
  bool hasParams = false;          // f() = ... has params but an empty list
  std::vector<ExprPtr> params;     // parameter patterns (Definition, UnparsedProcess, Timed)
  ExprPtr body;                    // Nametype, Definition
  std::vector<ExprPtr> fields;     // Channel field types
  std::vector<Constructor> constructors;
  std::string rawText;             // UnparsedProcess / Other: the source text of the right side
  SourceRange rawRange;
  std::vector<Decl> nested;        // Timed
};

struct Script {
  std::vector<Decl> decls;
};

}  // namespace rc::csp
