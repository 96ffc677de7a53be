// The standard packages. Only the names and signatures matter to the tool (the toolkit
// functions are uninterpreted for checking; code generation implements them natively), so the
// functions carry no postconditions here. The signatures follow RoboTool's library so that
// models written against it type-check the same way.
#include "sema/stdlib.h"

namespace rc::sema {

namespace {

const char* kCore = R"(package core
// The primitive types, visible in every file without an import.
type nat
type int
type real
type boolean
type string
)";

const char* kSetToolkit = R"(package set_toolkit
// Operations on finite sets.
function notin(m : ?X, s : Set(?X)) : boolean { }
function subseteq(ss : Set(?X), s : Set(?X)) : boolean { }
function subset(ss : Set(?X), s : Set(?X)) : boolean { }
function union(s1 : Set(?X), s2 : Set(?X)) : Set(?X) { }
function inter(s1 : Set(?X), s2 : Set(?X)) : Set(?X) { }
function diff(s1 : Set(?X), s2 : Set(?X)) : Set(?X) { }
function symetric_diff(s1 : Set(?X), s2 : Set(?X)) : Set(?X) { }
function Union(A : Set(Set(?X))) : Set(?X) { }
function Inter(A : Set(Set(?X))) : Set(?X) { }
)";

const char* kRelationToolkit = R"(package relation_toolkit
import set_toolkit::*
// Pairs and relations.
function first(p : ?X * ?Y) : ?X { }
function second(p : ?X * ?Y) : ?Y { }
function maplet(x : ?X, y : ?Y) : ?X * ?Y { }
function dom(r : ?X <-> ?Y) : Set(?X) { }
function ran(r : ?X <-> ?Y) : Set(?Y) { }
function id() : ?X <-> ?X { }
function relcomp(r : ?X <-> ?Y, s : ?Y <-> ?Z) : ?X <-> ?Z { }
function funcomp(s : ?Y -> ?Z, r : ?X -> ?Y) : ?X <-> ?Z { }
function dres(a : Set(?X), r : ?X <-> ?Y) : ?X <-> ?Y { }
function rres(r : ?X <-> ?Y, b : Set(?Y)) : ?X <-> ?Y { }
function dsub(a : Set(?X), r : ?X <-> ?Y) : ?X <-> ?Y { }
function rsub(r : ?X <-> ?Y, b : Set(?Y)) : ?X <-> ?Y { }
function rinv(r : ?X <-> ?Y) : ?Y <-> ?X { }
function rimage(r : ?X <-> ?Y, a : Set(?X)) : Set(?Y) { }
function override(r : ?X <-> ?Y, s : ?X <-> ?Y) : ?X <-> ?Y { }
function tr_closure(r : ?X <-> ?X) : ?X <-> ?X { }
function refl_tr_closure(r : ?X <-> ?X) : ?X <-> ?X { }
)";

const char* kFunctionToolkit = R"(package function_toolkit
import relation_toolkit::*
import set_toolkit::*
// Properties of functions.
function isTotal(f : ?X -> ?Y) : boolean { }
function isInjection(f : ?X -> ?Y) : boolean { }
function isTotalInjection(f : ?X -> ?Y) : boolean { }
function isSurjection(f : ?X -> ?Y) : boolean { }
function isTotalSurjection(f : ?X -> ?Y) : boolean { }
function isBijection(f : ?X -> ?Y) : boolean { }
function isFinite(s : Set(?X)) : boolean { }
function isFiniteFunction(f : ?X -> ?Y) : boolean { }
function isFiniteInjection(f : ?X -> ?Y) : boolean { }
function disjoint(f : ?L <-> Set(?X)) : boolean { }
function partitions(f : ?L <-> Set(?X), a : Set(?X)) : boolean { }
)";

const char* kSequenceToolkit = R"(package sequence_toolkit
import function_toolkit::*
import relation_toolkit::*
import set_toolkit::*
// Sequences (1-indexed) and a few set helpers.
function range(x : int, y : int) : Seq(int) { }
function iter(n : int, r : ?X <-> ?X) : ?X <-> ?X { }
function size(a : Set(?X)) : nat { }
function hasMin(a : Set(int)) : boolean { }
function hasMax(a : Set(int)) : boolean { }
function min(a : Set(int)) : int { }
function max(a : Set(int)) : int { }
function isNonEmpty(s : Seq(?X)) : boolean { }
function isInjectiveSequence(s : Seq(?X)) : boolean { }
function concat(s : Seq(?X), t : Seq(?X)) : Seq(?X) { }
function reverse(s : Seq(?X)) : Seq(?X) { }
function head(s : Seq(?X)) : ?X { }
function last(s : Seq(?X)) : ?X { }
function tail(s : Seq(?X)) : Seq(?X) { }
function front(s : Seq(?X)) : Seq(?X) { }
function squash(f : int -> ?X) : Seq(?X) { }
function extract(a : Set(int), s : Seq(?X)) : Seq(?X) { }
function filter(s : Seq(?X), a : Set(?X)) : Seq(?X) { }
function prefix(s : Seq(?X), t : Seq(?X)) : boolean { }
function suffix(s : Seq(?X), t : Seq(?X)) : boolean { }
function infix(s : Seq(?X), t : Seq(?X)) : boolean { }
function dconcat(s : Seq(Seq(?X))) : Seq(?X) { }
)";

}  // namespace

const std::vector<BuiltinSource>& builtinSources() {
  static const std::vector<BuiltinSource> sources = {
      {"core", "<builtin>/core.rct", kCore},
      {"set_toolkit", "<builtin>/set_toolkit.rct", kSetToolkit},
      {"relation_toolkit", "<builtin>/relation_toolkit.rct", kRelationToolkit},
      {"function_toolkit", "<builtin>/function_toolkit.rct", kFunctionToolkit},
      {"sequence_toolkit", "<builtin>/sequence_toolkit.rct", kSequenceToolkit},
  };
  return sources;
}

}  // namespace rc::sema
