// Accuracy: percepts scored against the true state read from physics, over
// every shipped scenario's initial scene and random valid rearrangements of
// it (towers, payloads on the ground, a held payload, a lost tool), without
// noise. Every percept type must reach precision and recall 0.995.
#include <gtest/gtest.h>

#include <iostream>

#include "bench/arrange_scene.h"
#include "vision/score.h"
#include "vision_fixtures.h"

namespace pegaso::vision {
namespace {

// Random states per shipped scenario, besides its initial scene: enough for
// a few hundred atoms of every type, few enough to run under the sanitizers.
constexpr int kStatesPerScenario = 30;

TEST(Accuracy, EveryPerceptTypeReachesPrecisionAndRecallOf0995) {
  Confusion all;
  int states = 0, held = 0, ground = 0, lost = 0, arrange_failed = 0;
  for (const auto& path : testing::shippedScenarios()) {
    const Scenario s = loadScenario(path);
    testing::Rig rig(s, 1);
    const Domain& d = rig.world.domain();
    Confusion mine;
    for (int i = 0; i <= kStatesPerScenario; ++i) {
      if (i > 0) {
        std::mt19937_64 rng(1000 + i);
        const Towers t = randomTowers(s, rng);
        try {
          arrangeScene(rig.world, s, t, 1000 + i);
        } catch (const std::runtime_error&) {
          ++arrange_failed;  // no room on the ground, or no arm pose: draw again
          continue;
        }
      }
      // Scored against physics, whatever was asked for.
      const State truth = rig.world.trueState();
      held += truth.holding() != State::kNone;
      lost += truth.ee() == d.lost();
      for (int x = 0; x < d.numPayloads(); ++x) ground += truth.support(x) == d.ground();
      ++states;
      const Perception p = rig.perceive(&truth);
      mine.add(pegaso::perceptsOf(d, truth), p.percepts);
      all.add(pegaso::perceptsOf(d, truth), p.percepts);
    }
    std::cout << path.filename().string() << ":\n" << mine.table();
  }
  std::cout << "all " << states << " states (" << held << " holding, " << lost << " lost tool, "
            << ground << " payloads on the ground; " << arrange_failed << " draws not arranged):\n"
            << all.table();
  // The draws must cover what the test claims to cover.
  EXPECT_GE(held, 10);
  EXPECT_GE(lost, 10);
  EXPECT_GE(ground, 20);
  for (int k = 0; k < 4; ++k) {
    const auto kind = static_cast<PerceptKind>(k);
    EXPECT_GE(all.precision(kind), 0.995) << kindName(kind);
    EXPECT_GE(all.recall(kind), 0.995) << kindName(kind);
  }
}

}  // namespace
}  // namespace pegaso::vision
