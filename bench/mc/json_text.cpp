#include "bench/mc/json_text.h"

#include <charconv>
#include <cmath>

namespace pegaso::mc {
namespace {

template <class I>
void appendInteger(std::string& out, I v) {
  char buf[24];
  const char* end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  out.append(buf, static_cast<size_t>(end - buf));
}

// Whether nlohmann writes s as it is between its quotes: printable ASCII
// with neither quote nor backslash.
bool plain(std::string_view s) {
  for (const char c : s)
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') return false;
  return true;
}

}  // namespace

void appendJson(std::string& out, bool v) { out += v ? "true" : "false"; }

void appendJson(std::string& out, int64_t v) { appendInteger(out, v); }

void appendJson(std::string& out, uint64_t v) { appendInteger(out, v); }

void appendJson(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[64];  // nlohmann's number buffer
  const char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, static_cast<size_t>(end - buf));
}

void appendString(std::string& out, std::string_view v) {
  if (!plain(v)) {
    out += nlohmann::ordered_json(std::string(v)).dump();
    return;
  }
  out += '"';
  out += v;
  out += '"';
}

void appendKey(std::string& out, std::string_view name) {
  if (out.back() != '{') out += ',';
  appendString(out, name);
  out += ':';
}

}  // namespace pegaso::mc
