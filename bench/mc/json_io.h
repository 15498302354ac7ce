// Reading the MC's files back (mc.json, runs.jsonl, summary.json): bytes,
// nlohmann's errors as one plain line, and the keys of the records' objects,
// each listed once for writing and reading. Their text is parsed by
// parseJson (bench/scenario/state_json.h).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>

#include "bench/scenario/state_json.h"

namespace pegaso::mc {

// A file's bytes; throws std::runtime_error naming it when it cannot be read.
std::string readBytes(const std::filesystem::path& p);

// nlohmann's message without its "[json.exception...] " tag.
std::string plainMessage(const nlohmann::json::exception& e);

namespace detail {
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
}  // namespace detail

// The value of `key` in the object `j` as a T, checked: nlohmann's
// out_of_range ("key 'k' not found") when the key is missing, its type_error
// when the value is no T. A std::optional is none for null.
template <class T, class Json>
T field(const Json& j, const std::string& key) {
  const Json& v = j.at(key);
  if constexpr (detail::IsOptional<T>::value) {
    if (v.is_null()) return std::nullopt;
    return v.template get<typename T::value_type>();
  } else {
    return v.template get<T>();
  }
}

// A value as the files write it: a std::optional's none as null.
template <class T>
nlohmann::ordered_json value(const T& v) {
  if constexpr (detail::IsOptional<T>::value)
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  else
    return nlohmann::ordered_json(v);
}

// One key of a record's object and the member of S that holds its value.
template <class S, class M>
struct Key {
  const char* name;
  M S::*member;
};
template <class S, class M>
Key(const char*, M S::*) -> Key<S, M>;

// Sets the keys' values in `j` from s, in the order listed.
template <class S, class... M>
void writeKeys(nlohmann::ordered_json& j, const S& s, const std::tuple<Key<S, M>...>& keys) {
  std::apply([&](const auto&... k) { ((j[k.name] = value(s.*k.member)), ...); }, keys);
}

// Reads the keys' values from `j` into s, in the order listed; throws as
// `field` does at the first that is missing or of another type.
template <class Json, class S, class... M>
void readKeys(const Json& j, S& s, const std::tuple<Key<S, M>...>& keys) {
  std::apply([&](const auto&... k) { ((s.*k.member = field<M>(j, k.name)), ...); }, keys);
}

}  // namespace pegaso::mc
