#include "bench/mc/params.h"

#include <sstream>
#include <stdexcept>

#include "bench/mc/json_io.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::mc {
namespace {

namespace fs = std::filesystem;

void fnv1a(uint64_t& h, const std::string& bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
}

// The keys of mc.json before "shard", in the order written
// (docs/scenario-format.md, "Outputs of mc and merge").
constexpr std::tuple kKeys{Key{"scenario", &McParams::scenario}, Key{"file", &McParams::file},
                           Key{"hash", &McParams::hash},         Key{"seed", &McParams::seed},
                           Key{"runs", &McParams::runs},         Key{"world", &McParams::world}};

}  // namespace

bool McParams::sameMc(const McParams& o) const { return difference(*this, o).empty(); }

std::string contentHash(const ScenarioFile& s) {
  uint64_t h = 0xcbf29ce484222325ULL;
  fnv1a(h, readBytes(s.file));
  fnv1a(h, std::string(1, '\0'));
  fnv1a(h, readBytes(s.tasks_path));
  return "fnv1a64:" + hex(h, 16);
}

nlohmann::ordered_json toJson(const McParams& p) {
  nlohmann::ordered_json j;
  writeKeys(j, p, kKeys);
  j["shard"] = p.shard.text();
  return j;
}

McParams paramsFromJson(const nlohmann::json& j, const std::string& what) {
  try {
    McParams p;
    readKeys(j, p, kKeys);
    p.shard = parseShard(field<std::string>(j, "shard"), what + ": shard");
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(what + ": not the parameters of pegaso mc (" + plainMessage(e) + ")");
  }
}

McParams readParams(const fs::path& dir) {
  const fs::path file = dir / "mc.json";
  if (!fs::exists(file))
    throw InputError(file.string() + ": missing; the folder holds no Monte Carlo of pegaso mc");
  return paramsFromJson(parseJson(readBytes(file), file.string()), file.string());
}

std::string difference(const McParams& a, const McParams& b, bool shard) {
  const auto differ = [](const std::string& what, const auto& x, const auto& y) {
    std::ostringstream o;
    o << what << " " << x << ", not " << y;
    return o.str();
  };
  if (a.hash != b.hash) return differ("scenario content", a.hash, b.hash);
  if (a.scenario != b.scenario) return differ("scenario", a.scenario, b.scenario);
  if (a.seed != b.seed) return differ("seed", a.seed, b.seed);
  if (a.runs != b.runs) return differ("runs", a.runs, b.runs);
  if (a.world != b.world) return differ("world", a.world, b.world);
  if (shard && a.shard != b.shard) return differ("shard", a.shard.text(), b.shard.text());
  return "";
}

}  // namespace pegaso::mc
