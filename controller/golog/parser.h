// Reading task libraries (docs/task-language.md) from text: every error is reported
// as InputError "file:line:column: message" before anything runs.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "controller/golog/ast.h"

namespace pegaso::golog {

// The deepest nesting a text may have: brackets, `!`, the right side of `->`,
// the bodies of pi, if and while, and tests each nest one level, and so does
// each variable of a quantifier or pi (`forall x, y in Place:` is two).
// Chains do not nest: `a; b; c` and `x & y & z` are one level however long.
// A deeper text is an InputError "file:line:column: nesting deeper than 256"
// at the token that goes too deep; the limit keeps every pass over the syntax
// tree (checking, evaluation, printing, destruction) within the stack.
constexpr int kMaxNesting = 256;

// Parses a task library for the objects of `d` and checks it: syntax, unknown
// fluents, predicates, actions, procedures, sorts and objects, arities,
// definitions given twice, and recursion (check.h).
Library parseLibrary(std::string_view text, const Domain& d, const std::string& file);

// parseLibrary and parseFormula (goal.h) take any text, however malformed:
// they return or throw InputError, nothing else, for every input.

// Reads and parses a task file; a file that cannot be read is an InputError too.
Library loadLibrary(const std::filesystem::path& path, const Domain& d);

}  // namespace pegaso::golog
