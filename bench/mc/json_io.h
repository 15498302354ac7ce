// Reading the MC's files back (mc.json, runs.jsonl, summary.json): bytes,
// JSON, and nlohmann's errors as one plain line.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace pegaso::mc {

// A file's bytes; throws std::runtime_error naming it when it cannot be read.
std::string readBytes(const std::filesystem::path& p);

// nlohmann's message without its "[json.exception...] " tag.
std::string plainMessage(const nlohmann::json::exception& e);

// Parses `text`; throws InputError("<what>: not JSON (a syntax error at
// character N)") when it is not JSON.
nlohmann::json parseJson(const std::string& text, const std::string& what);

}  // namespace pegaso::mc
