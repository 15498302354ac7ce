// What the rendered vision tests share: a scenario's world, settled, with
// its renderer and perceiver; the shipped scenarios; scenes built in code;
// percepts scored against physics.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bench/physics/arrange_scene.h"
#include "bench/physics/perceive_scene.h"
#include "bench/scenario/yaml.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/fixtures/random_towers.h"
#include "tests/fixtures/world.h"
#include "vision/perceiver.h"
#include "vision/score.h"

namespace pegaso::vision::testing {

// A world of scenario `s` (ground payloads placed by `seed`), settled.
struct Rig {
  explicit Rig(ScenarioFile scenario, uint64_t seed = 1)
      : settled(std::move(scenario), seed),
        s(settled.s),
        world(settled.world),
        renderer(world.model()),
        perceiver(physics::visionScene(s, world)) {}
  // The scenario's cameras now; with rng, its sensor noise from that stream.
  std::vector<View> views(std::mt19937_64* rng = nullptr) {
    return physics::renderViews(renderer, world, s, rng);
  }
  Perception perceive(const State* belief) { return perceiver.perceive(views(), belief); }

  fixtures::SettledWorld settled;
  const ScenarioFile& s;
  sim::World& world;
  sim::Renderer renderer;
  Perceiver perceiver;
};

// Percepts scored against the true state read from physics.
struct Scored {
  Confusion confusion;
  int states = 0, held = 0, lost = 0, ground = 0;
  int arrange_failed = 0;  // draws with no room on the ground or no arm pose

  void add(const Scored& o) {
    confusion.add(o.confusion);
    states += o.states, held += o.held, lost += o.lost, ground += o.ground;
    arrange_failed += o.arrange_failed;
  }
};

// The scenario's initial scene and `draws` random valid rearrangements of
// it (drawn from seeds 1001...), each perceived with the belief of its true
// state; with `noise`, the scenario's vision.noise is added from that stream.
inline Scored scoreScenario(const ScenarioFile& s, int draws, std::mt19937_64* noise = nullptr) {
  Rig rig(s, 1);
  const Domain& d = rig.world.domain();
  Scored out;
  for (int i = 0; i <= draws; ++i) {
    if (i > 0) {
      std::mt19937_64 rng(1000 + i);
      const Towers t = fixtures::randomTowers(s, rng);
      try {
        physics::arrangeScene(rig.world, s, t, 1000 + i);
      } catch (const std::runtime_error&) {
        ++out.arrange_failed;
        continue;
      }
    }
    // Scored against physics, whatever was asked for.
    const State truth = rig.world.trueState();
    out.held += truth.holding() != State::kNone;
    out.lost += truth.ee() == d.lost();
    for (int x = 0; x < d.numPayloads(); ++x) out.ground += truth.support(x) == d.ground();
    ++out.states;
    const Perception p = rig.perceiver.perceive(rig.views(noise), &truth);
    out.confusion.add(pegaso::perceptsOf(d, truth), p.percepts);
  }
  return out;
}

// Every percept type reaches `at_least` in both precision and recall.
inline void expectEveryKindAtLeast(const Confusion& c, double at_least) {
  for (int k = 0; k < 4; ++k) {
    const auto kind = static_cast<PerceptKind>(k);
    EXPECT_GE(c.precision(kind), at_least) << kindName(kind);
    EXPECT_GE(c.recall(kind), at_least) << kindName(kind);
  }
}

// The accuracy bars hold for the shipped scenarios of up to 16 payloads.
// Random rearrangements of thirty_two.yaml's 32 (many on the ground,
// crowded and occluding each other) fall below them: docs/results.md,
// "Sixteen and thirty-two payloads", has the figures; its initial scene is perceived
// exactly (Perceive) and its closed loop runs.
inline constexpr size_t kMostPayloadsScored = 16;

// Every scenario shipped in scenarios/ with at most `max_payloads`
// payloads, in name order.
inline std::vector<std::filesystem::path> shippedScenarios(size_t max_payloads = SIZE_MAX) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(PEGASO_SOURCE_DIR "/scenarios"))
    if (e.path().extension() == ".yaml" && loadScenario(e.path()).payloads.size() <= max_payloads)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The express pallet and its five landmarks, up to the payloads' list.
inline constexpr const char* kFiveLandmarksWorld = R"(world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.40, -0.20]}
    - {name: l2, at: [0.40,  0.00]}
    - {name: l3, at: [0.40,  0.20]}
    - {name: l4, at: [0.60, -0.10]}
    - {name: l5, at: [0.60,  0.10]}
  payloads:
)";

// Every geon, payload colours of several names (white among them), and one
// colour on two geometries of different heights stacked.
inline ScenarioFile geonScenario() {
  return loadScenarioText(std::string("name: geons\n") + kFiveLandmarksWorld + R"(
    - {name: p1, shape: sphere,    size: [0.025],               color: green,   mass: 0.2}
    - {name: p2, shape: ellipsoid, size: [0.035, 0.025, 0.02],  color: yellow,  mass: 0.2}
    - {name: p3, shape: box,       size: [0.03, 0.02, 0.015],   color: magenta, mass: 0.2}
    - {name: p4, shape: cylinder,  size: [0.02, 0.03],          color: cyan,    mass: 0.2}
    - {name: p5, shape: box,       size: [0.025, 0.025, 0.025], color: orange,  mass: 0.2}
    - {name: p6, shape: cylinder,  size: [0.025, 0.02],         color: orange,  mass: 0.2}
    - {name: p7, shape: box,       size: [0.02, 0.02, 0.02],    color: white,   mass: 0.2}
initial:
  l1: [p1]
  l2: [p3, p4]
  l3: [p2]
  l4: [p5, p6]
  ground: [p7]
goal:
  towers: {l5: [p5]}
)",
                          PEGASO_SOURCE_DIR "/scenarios/geons_test.yaml");  // doc_paths: ignore
}

}  // namespace pegaso::vision::testing
