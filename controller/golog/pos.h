// A position in a source text of the task language.
#pragma once

namespace pegaso::golog {

// A position in a source text, 1-based.
struct Pos {
  int line = 1;
  int column = 1;
};

}  // namespace pegaso::golog
