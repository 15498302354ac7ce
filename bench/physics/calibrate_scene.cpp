#include "bench/physics/calibrate_scene.h"

#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "bench/physics/arrange_scene.h"
#include "bench/physics/perceive_scene.h"
#include "bench/physics/random_state.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "vision/perceiver.h"

namespace pegaso::physics {
namespace {

// Draws that find no room or no arm pose are drawn again, this many times
// per sample at most.
constexpr int64_t kDrawsPerSample = 20;

}  // namespace

SceneCalibration calibrateScene(const ScenarioFile& s, int64_t samples, uint64_t seed,
                                std::vector<double> bin_edges) {
  SensorTally tally(std::move(bin_edges));
  sim::World world(s, s.sim, s.vision, seed);
  world.settle();
  sim::Renderer renderer(world.model(), viewRendering(s));
  const vision::Perceiver perceiver(visionScene(s, world));
  std::mt19937_64 draws(seed), noise(seed ^ 0x9e3779b97f4a7c15ULL);
  SceneCalibration c;
  for (int64_t done = 0; done < samples;) {
    if (c.redrawn > kDrawsPerSample * samples)
      throw std::runtime_error("calibrate: " + std::to_string(c.redrawn) +
                               " random arrangements had no room or no arm pose");
    const Towers t = randomTowers(s, draws);
    try {
      arrangeScene(world, s, t, draws());
    } catch (const std::runtime_error&) {
      ++c.redrawn;  // no room on the ground or no arm pose for this draw
      continue;
    }
    const State truth = world.trueState();
    const std::vector<vision::View> views = renderViews(renderer, world, s, &noise);
    tally.add(world.domain(), truth, perceiver.perceive(views, &truth).percepts);
    ++done;
  }
  c.model = tally.estimate();
  for (int k = 0; k < kPerceptKinds; ++k) c.unknown[k] = tally.unknown(static_cast<PerceptKind>(k));
  return c;
}

}  // namespace pegaso::physics
