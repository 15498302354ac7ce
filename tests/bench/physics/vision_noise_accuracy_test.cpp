// Accuracy under depth noise: every shipped scenario's initial scene and
// random rearrangements of it, seen with seeded per-pixel Gaussian depth
// noise of sigma 2 mm (real RGB-D sensors have 1-5 mm). Every percept type
// must keep precision and recall 0.95.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/bench/physics/vision_fixtures.h"

namespace pegaso::vision {
namespace {

constexpr int kStatesPerScenario = 20;

TEST(NoisyAccuracy, DepthNoiseOf2MmKeepsEveryPerceptTypeAt095) {
  testing::Scored all;
  std::mt19937_64 noise(2024);
  for (const auto& path : testing::shippedScenarios()) {
    ScenarioFile s = loadScenario(path);
    s.vision.noise = {0, 0.002};
    const testing::Scored mine = testing::scoreScenario(s, kStatesPerScenario, &noise);
    std::cout << path.filename().string() << ":\n" << mine.confusion.table();
    all.add(mine);
  }
  std::cout << "all " << all.states << " states:\n" << all.confusion.table();
  EXPECT_GE(all.held, 5);
  testing::expectEveryKindAtLeast(all.confusion, 0.95);
}

}  // namespace
}  // namespace pegaso::vision
