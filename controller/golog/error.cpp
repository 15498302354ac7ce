#include "controller/golog/error.h"

#include "reasoning/error.h"

namespace pegaso::golog {

void fail(const std::string& file, Pos pos, const std::string& message) {
  if (file.empty()) throw InputError("column " + std::to_string(pos.column) + ": " + message);
  throw InputError(message, file, pos.line, pos.column);
}

}  // namespace pegaso::golog
