// Reading task libraries (docs/task-language.md) from text: every error is reported
// as InputError "file:line:column: message" before anything runs.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "controller/golog/ast.h"

namespace pegaso::golog {

// Parses a task library for the objects of `d` and checks it: syntax, unknown
// fluents, predicates, actions, procedures, sorts and objects, arities,
// definitions given twice, and recursion (check.h).
Library parseLibrary(std::string_view text, const Domain& d, const std::string& file);

// Reads and parses a task file; a file that cannot be read is an InputError too.
Library loadLibrary(const std::filesystem::path& path, const Domain& d);

}  // namespace pegaso::golog
