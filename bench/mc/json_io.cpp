#include "bench/mc/json_io.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pegaso::mc {

std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string plainMessage(const nlohmann::json::exception& e) {
  const std::string m = e.what();
  const size_t tag = m.find("] ");
  return m.rfind("[json.exception", 0) == 0 && tag != std::string::npos ? m.substr(tag + 2) : m;
}

}  // namespace pegaso::mc
