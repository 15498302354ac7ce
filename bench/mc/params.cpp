#include "bench/mc/params.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "bench/mc/json_io.h"
#include "reasoning/error.h"

namespace pegaso::mc {
namespace {

namespace fs = std::filesystem;

void fnv1a(uint64_t& h, const std::string& bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
}

}  // namespace

bool McParams::sameMc(const McParams& o) const { return difference(*this, o).empty(); }

std::string contentHash(const ScenarioFile& s) {
  uint64_t h = 0xcbf29ce484222325ULL;
  fnv1a(h, readBytes(s.file));
  fnv1a(h, std::string(1, '\0'));
  fnv1a(h, readBytes(s.tasks_path));
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

nlohmann::ordered_json toJson(const McParams& p) {
  nlohmann::ordered_json j;
  j["scenario"] = p.scenario;
  j["file"] = p.file;
  j["hash"] = p.hash;
  j["seed"] = p.seed;
  j["runs"] = p.runs;
  j["world"] = p.world;
  j["shard"] = p.shard.text();
  return j;
}

McParams paramsFromJson(const nlohmann::json& j, const std::string& what) {
  try {
    McParams p;
    p.scenario = j.at("scenario").get<std::string>();
    p.file = j.at("file").get<std::string>();
    p.hash = j.at("hash").get<std::string>();
    p.seed = j.at("seed").get<uint64_t>();
    p.runs = j.at("runs").get<int64_t>();
    p.world = j.at("world").get<std::string>();
    p.shard = parseShard(j.at("shard").get<std::string>(), what + ": shard");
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
