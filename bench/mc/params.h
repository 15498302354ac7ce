// The parameters that fix a Monte Carlo's results, kept in its folder as
// mc.json (docs/scenario-format.md, "Outputs of mc and merge"): resuming and merging
// refuse folders whose parameters differ.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/mc/seeds.h"
#include "bench/scenario/scenario_file.h"

namespace pegaso::mc {

struct McParams {
  std::string scenario;  // its name
  std::string file;      // the scenario file as loaded (information only)
  std::string hash;      // contentHash of the scenario and its task library
  uint64_t seed = 0;
  int64_t runs = 0;
  std::string world;  // "physics" or "model"
  Shard shard;
  // Equal when the results would be: everything but the file's path.
  bool sameMc(const McParams& o) const;
  bool operator==(const McParams&) const = default;
};

// "fnv1a64:<16 hex digits>" of the scenario file's bytes and its task
// library's bytes. Throws std::runtime_error when either cannot be read.
std::string contentHash(const ScenarioFile& s);

nlohmann::ordered_json toJson(const McParams& p);
// Throws InputError naming `what` when the JSON is not mc.json's.
McParams paramsFromJson(const nlohmann::json& j, const std::string& what);

// Reads DIR/mc.json; throws InputError naming the file when it is missing or bad.
McParams readParams(const std::filesystem::path& dir);

// The first parameter in which a and b differ, a's value first ("seed 7,
// not 8"), or ""
// when sameMc. `shard` false leaves the shard out of the comparison.
std::string difference(const McParams& a, const McParams& b, bool shard = true);

}  // namespace pegaso::mc
