// Random scenario files (`pegaso generate`, docs/scenario-format.md,
// "Generated scenarios"): landmarks on the default pallet within the arm's
// reach, payloads of the listed shapes, random initial and goal towers with
// a round payload (sphere, ellipsoid) only ever on top, sometimes a payload
// on the ground and mild camera noise. Each draw is rendered as YAML and
// loaded by the real loader; a refused draw is replaced by the next one.
// The same spec gives the same bytes on every platform: the draws come
// from std::mt19937_64's integers alone.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/scenario/scenario_file.h"
#include "reasoning/scenario.h"

namespace pegaso {

struct GenerateSpec {
  int payloads = 1;
  int landmarks = 1;
  std::vector<Shape> shapes;  // distinct, in the order given; empty: every shape
  int count = 1;
  uint64_t seed = 1;
};

// The bounds a spec must keep (checkGenerateSpec).
constexpr int kGenerateMaxLandmarks = 8;
constexpr int kGenerateMaxTower = 4;  // payloads in one tower (sim::kArmReachHeight)
constexpr int kGenerateMaxCount = 100000;

// --shapes: comma-separated shape names (box, cylinder, sphere, ellipsoid),
// each once. Throws InputError("--shapes: ...") otherwise.
std::vector<Shape> parseShapes(const std::string& list);

// Throws InputError naming the option when no scenario can be drawn from
// `spec`: landmarks outside [1, 8], payloads outside [1, 4 a landmark],
// only round shapes and more payloads than landmarks, count outside
// [1, 100000].
void checkGenerateSpec(const GenerateSpec& spec);

struct GeneratedScenario {
  std::string name;       // gen_<seed>_<index>
  std::string yaml;       // the file's bytes
  ScenarioFile scenario;  // as the loader read them
  int draws = 0;          // the draws it took, the accepted one included
};

// Scenario `index` (1, 2, ...) of `spec`, loaded as if it were
// folder/<name>.yaml: its `tasks` is tasks/express_pallet.golog beside it,
// which must exist. A spec failing checkGenerateSpec throws its error; a
// scenario whose draws the loader refuses 1000 times over throws
// InputError with the last refusal.
GeneratedScenario generateScenario(const GenerateSpec& spec, int index,
                                   const std::filesystem::path& folder);

// Scenarios 1..spec.count.
std::vector<GeneratedScenario> generateScenarios(const GenerateSpec& spec,
                                                 const std::filesystem::path& folder);

}  // namespace pegaso
