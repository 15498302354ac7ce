// The recursion rules of the task language, checked before anything runs.
//
// Procedures. Every path of a body is classified by what it meets first: a
// primitive action, the end of the body, or a call. A call to a procedure
// that has a base counts as what that procedure meets first; a call to any
// other procedure is "recursing". A procedure has a base when some path of
// its body meets an action or the end before recursing (the least fixed
// point over the library; `while` and `*` may always stop at once). A
// recursive procedure without a base "recurses without a base".
//
// Predicates. A predicate has a base when some alternative of its body (the
// operands of its top-level `|`) calls only predicates that have a base (a
// least fixed point again). Every call to a predicate of the same recursive
// group (predicates that call each other) must moreover be guarded: not
// under `!` nor left of `->`, and after a positive atom `on(u, v)` or
// `on(v, u)` in the same conjunction (or left of `->`) where v is a variable
// of an enclosing exists/forall that the call receives. Such recursion walks
// a tower one payload at a time, and `on` is acyclic in every state. (The
// evaluator detects any remaining cycle anyway: eval.h.)
#pragma once

#include "controller/golog/ast.h"

namespace pegaso::golog {

// Throws InputError "file:line:column: ..." at the first definition or call
// that breaks a rule above.
void checkRecursion(const Library& lib);

}  // namespace pegaso::golog
