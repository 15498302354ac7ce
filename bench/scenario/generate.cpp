#include "bench/scenario/generate.h"

#include <algorithm>
#include <sstream>

#include "bench/scenario/generate_draw.h"
#include "bench/scenario/yaml.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso {
namespace {

using generate::Draw;
using generate::Towers;

constexpr int kMaxDraws = 1000;
constexpr const char* kTasks = "tasks/express_pallet.golog";

constexpr Shape kShapes[] = {Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kEllipsoid};

// v / 10^digits as a plain decimal, trailing zeros dropped: 25, 3 -> "0.025".
std::string decimal(int64_t v, int digits) {
  std::string sign = v < 0 ? "-" : "";
  std::string s = std::to_string(v < 0 ? -v : v);
  if (s.size() <= static_cast<size_t>(digits)) s.insert(0, digits + 1 - s.size(), '0');
  s.insert(s.size() - digits, ".");
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return sign + s;
}

std::string listOf(const std::vector<int>& items, const char* prefix) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i)
    out += (i ? ", " : "") + std::string(prefix) + std::to_string(items[i] + 1);
  return out + "]";
}

std::string shapeList(const GenerateSpec& spec) {
  std::string out;
  for (Shape s : spec.shapes.empty() ? std::vector<Shape>(std::begin(kShapes), std::end(kShapes))
                                     : spec.shapes)
    out += (out.empty() ? "" : ",") + std::string(shapeName(s));
  return out;
}

void writeWorld(std::ostream& o, const Draw& d) {
  o << "world:\n  pallet: {at: [0.5, 0], size: [0.7, 0.6]}\n  landmarks:\n";
  for (size_t l = 0; l < d.landmarks_mm.size(); ++l)
    o << "    - {name: l" << l + 1 << ", at: [" << decimal(d.landmarks_mm[l][0], 3) << ", "
      << decimal(d.landmarks_mm[l][1], 3) << "]}\n";
  o << "  payloads:\n";
  for (size_t i = 0; i < d.payloads.size(); ++i) {
    const auto& p = d.payloads[i];
    o << "    - {name: p" << i + 1 << ", shape: " << shapeName(p.shape) << ", size: [";
    for (size_t k = 0; k < 3 && p.size_mm[k] > 0; ++k)
      o << (k ? ", " : "") << decimal(p.size_mm[k], 3);
    o << "], color: " << generate::kColorNames[p.color] << ", mass: " << decimal(p.mass_g, 3)
      << "}\n";
  }
}

void writeTowers(std::ostream& o, const Towers& towers, const char* indent) {
  for (size_t l = 0; l < towers.size(); ++l)
    if (!towers[l].empty()) o << indent << "l" << l + 1 << ": " << listOf(towers[l], "p") << "\n";
}

std::string render(const GenerateSpec& spec, const std::string& name, int index, int draw,
                   const Draw& d) {
  std::ostringstream o;
  o << "name: " << name << "\n"
    << "description: \"pegaso generate --payloads " << spec.payloads << " --landmarks "
    << spec.landmarks << " --shapes " << shapeList(spec) << " --seed " << spec.seed << ", scenario "
    << index << ", draw " << draw << "\"\n"
    << "seed: " << d.world_seed << "\n\n";
  writeWorld(o, d);
  o << "\ninitial:\n";
  writeTowers(o, d.initial, "  ");
  if (!d.ground.empty()) o << "  ground: " << listOf(d.ground, "p") << "\n";
  o << "\ngoal:\n  towers:\n";
  writeTowers(o, d.goal, "    ");
  o << "\ntasks: " << kTasks << "\n"
    << "controller: {max_tasks: " << std::max(20, 4 * spec.payloads) << "}\n";
  if (d.rgb_sigma_milli > 0 || d.depth_sigma_tenth_mm > 0)
    o << "vision: {noise: {rgb_sigma: " << decimal(d.rgb_sigma_milli, 3)
      << ", depth_sigma: " << decimal(d.depth_sigma_tenth_mm, 4) << "}}\n";
  return o.str();
}

// The engine's seed for scenario `index`: splitmix64 of the spec's seed and
// the index, so that each scenario's draws are its own.
uint64_t engineSeed(uint64_t seed, int index) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * static_cast<uint64_t>(index);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<Shape> parseShapes(const std::string& list) {
  std::vector<Shape> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const Shape* s = std::find_if(std::begin(kShapes), std::end(kShapes),
                                  [&](Shape k) { return name == shapeName(k); });
    if (s == std::end(kShapes))
      throw InputError("--shapes: unknown shape " + pegaso::quoted(name) +
                       " (expected a comma-separated list of box, cylinder, sphere, ellipsoid)");
    if (std::find(out.begin(), out.end(), *s) != out.end())
      throw InputError("--shapes: " + name + " is listed twice");
    out.push_back(*s);
  }
  if (out.empty() || list.back() == ',')
    throw InputError(
        "--shapes: expected a comma-separated list of box, cylinder, sphere, "
        "ellipsoid, got " +
        pegaso::quoted(list));
  return out;
}

void checkGenerateSpec(const GenerateSpec& spec) {
  const int l = spec.landmarks, n = spec.payloads;
  if (l < 1 || l > kGenerateMaxLandmarks)
    throw InputError("--landmarks: expected a whole number in [1, " +
                     std::to_string(kGenerateMaxLandmarks) + "], got " + std::to_string(l));
  if (n < 1 || n > kGenerateMaxTower * l)
    throw InputError("--payloads: expected a whole number in [1, " +
                     std::to_string(kGenerateMaxTower * l) + "] (towers of at most " +
                     std::to_string(kGenerateMaxTower) + " on " + std::to_string(l) +
                     " landmarks), got " + std::to_string(n));
  const bool flat =
      spec.shapes.empty() || std::any_of(spec.shapes.begin(), spec.shapes.end(),
                                         [](Shape s) { return !generate::isRound(s); });
  if (!flat && n > l)
    throw InputError("--payloads: " + std::to_string(n) +
                     " round payloads need as many landmarks " +
                     "(a sphere or ellipsoid only stands on top of a tower), got --landmarks " +
                     std::to_string(l));
  if (spec.count < 1 || spec.count > kGenerateMaxCount)
    throw InputError("--count: expected a whole number in [1, " +
                     std::to_string(kGenerateMaxCount) + "], got " + std::to_string(spec.count));
}

GeneratedScenario generateScenario(const GenerateSpec& spec, int index,
                                   const std::filesystem::path& folder) {
  checkGenerateSpec(spec);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(folder / kTasks, ec))
    throw InputError("task library " + pegaso::quoted((folder / kTasks).string()) + " not found");
  GeneratedScenario g;
  g.name = "gen_" + std::to_string(spec.seed) + "_" + std::to_string(index);
  const std::filesystem::path file = folder / (g.name + ".yaml");
  generate::Draws r(engineSeed(spec.seed, index));
  std::string refusal = "no room for the landmarks or no goal apart from the initial state";
  for (g.draws = 1; g.draws <= kMaxDraws; ++g.draws) {
    const auto d = generate::drawScenario(spec, r);
    if (!d) continue;
    g.yaml = render(spec, g.name, index, g.draws, *d);
    try {
      g.scenario = loadScenarioText(g.yaml, file, false);
      const golog::Reachability& r = g.scenario.reach;
      if (r.verdict == golog::Reach::kReached && !r.with_fallbacks) return g;
      refusal =
          "the goal is not proven reachable within controller.max_tasks by the tasks "
          "that are not fallbacks";
    } catch (const InputError& e) {
      // Named by the file's name alone: `folder` may be a scratch folder.
      refusal = e.what();
      if (refusal.rfind(file.string(), 0) == 0)
        refusal.replace(0, file.string().size(), file.filename().string());
    }
  }
  throw InputError(g.name + ": " + std::to_string(kMaxDraws) +
                   " draws, none valid (fewer payloads or more landmarks may do); the last "
                   "refused: " +
                   refusal);
}

std::vector<GeneratedScenario> generateScenarios(const GenerateSpec& spec,
                                                 const std::filesystem::path& folder) {
  std::vector<GeneratedScenario> out;
  for (int i = 1; i <= spec.count; ++i) out.push_back(generateScenario(spec, i, folder));
  return out;
}

}  // namespace pegaso
