#include "reasoning/error.h"

namespace pegaso {

std::string InputError::format(const std::string& m, const std::string& f, int line, int col) {
  if (f.empty()) return m;
  std::string s = f;
  if (line > 0) s.append(":").append(std::to_string(line));
  if (line > 0 && col > 0) s.append(":").append(std::to_string(col));
  s.append(": ").append(m);
  return s;
}

}  // namespace pegaso
