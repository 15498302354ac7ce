// Errors of the task language: every one names file, line and column.
#pragma once

#include <string>

#include "controller/golog/pos.h"

namespace pegaso::golog {

// Throws InputError(message, file, line, column). A text without a file (a
// formula from the command line) gets "column N: " in front of the message.
[[noreturn]] void fail(const std::string& file, Pos pos, const std::string& message);

}  // namespace pegaso::golog
