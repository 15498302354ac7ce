// JSON text written straight into a string, byte for byte as nlohmann's
// dump() (no indent) writes the same values: a Monte Carlo writes a line of
// runs.jsonl per run, thousands a second, and building nlohmann's tree for
// each cost a third of a model-world run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "bench/mc/json_io.h"

namespace pegaso::mc {

void appendJson(std::string& out, bool v);
void appendJson(std::string& out, int64_t v);
void appendJson(std::string& out, uint64_t v);
inline void appendJson(std::string& out, int v) { appendJson(out, static_cast<int64_t>(v)); }
// nlohmann's shortest round-trip form ("0.1", "1.0", "1e-05"); null when not finite.
void appendJson(std::string& out, double v);
// Quoted and escaped as nlohmann escapes; throws its type_error on invalid UTF-8.
void appendString(std::string& out, std::string_view v);
inline void appendJson(std::string& out, const std::string& v) { appendString(out, v); }

template <class T>
void appendJson(std::string& out, const std::vector<T>& v) {
  out += '[';
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0) out += ',';
    appendJson(out, v[i]);
  }
  out += ']';
}

template <class T>
void appendJson(std::string& out, const std::optional<T>& v) {
  if (v)
    appendJson(out, *v);
  else
    out += "null";
}

// `"name":`, after a comma unless it opens its object.
void appendKey(std::string& out, std::string_view name);

// The keys' values from s, as writeKeys sets them (json_io.h), in the
// object being written.
template <class S, class... M>
void appendKeys(std::string& out, const S& s, const std::tuple<Key<S, M>...>& keys) {
  std::apply(
      [&](const auto&... k) { ((appendKey(out, k.name), appendJson(out, s.*k.member)), ...); },
      keys);
}

// {keys of s}.
template <class S, class Keys>
void appendObject(std::string& out, const S& s, const Keys& keys) {
  out += '{';
  appendKeys(out, s, keys);
  out += '}';
}

}  // namespace pegaso::mc
