// Accuracy: percepts scored against the true state read from physics, over
// every shipped scenario's initial scene (those of up to 16 payloads:
// vision_fixtures.h) and random valid rearrangements of it (towers,
// payloads on the ground, a held payload, a lost tool), without noise.
// Every percept type must reach precision and recall 0.995.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/bench/physics/vision_fixtures.h"

namespace pegaso::vision {
namespace {

// Random states per shipped scenario, besides its initial scene: enough for
// a few hundred atoms of every type, few enough to run under the sanitizers.
constexpr int kStatesPerScenario = 30;

TEST(Accuracy, EveryPerceptTypeReachesPrecisionAndRecallOf0995) {
  testing::Scored all;
  for (const auto& path : testing::shippedScenarios(testing::kMostPayloadsScored)) {
    const testing::Scored mine = testing::scoreScenario(loadScenario(path), kStatesPerScenario);
    std::cout << path.filename().string() << ":\n" << mine.confusion.table();
    all.add(mine);
  }
  std::cout << "all " << all.states << " states (" << all.held << " holding, " << all.lost
            << " lost tool, " << all.ground << " payloads on the ground; " << all.arrange_failed
            << " draws not arranged):\n"
            << all.confusion.table();
  // The draws must cover what the test claims to cover.
  EXPECT_GE(all.held, 10);
  EXPECT_GE(all.lost, 10);
  EXPECT_GE(all.ground, 20);
  testing::expectEveryKindAtLeast(all.confusion, 0.995);
}

}  // namespace
}  // namespace pegaso::vision
