// Accuracy under noise: every shipped scenario's initial scene (those of up
// to 16 payloads: vision_fixtures.h) and random rearrangements of it, seen
// with seeded per-pixel Gaussian noise. Depth noise of sigma 2 mm (real
// RGB-D sensors have 1-5 mm): every percept type keeps precision and recall
// 0.95. Colour noise of sigma 0.1 of full scale (25.5 levels, heavy): 0.8,
// which the colour image's median filter (denoiseColor) is for: without it
// isHolding recall was 0.68 and isOn recall 0.87 (docs/results.md, "Colour
// noise").
#include <gtest/gtest.h>

#include <iostream>

#include "tests/bench/physics/vision_fixtures.h"

namespace pegaso::vision {
namespace {

constexpr int kStatesPerScenario = 20;

// Every shipped scenario of up to 16 payloads scored under `noise`.
testing::Scored scoreUnder(const NoiseSpec& noise_spec) {
  testing::Scored all;
  std::mt19937_64 noise(2024);
  for (const auto& path : testing::shippedScenarios(testing::kMostPayloadsScored)) {
    ScenarioFile s = loadScenario(path);
    s.vision.noise = noise_spec;
    const testing::Scored mine = testing::scoreScenario(s, kStatesPerScenario, &noise);
    std::cout << path.filename().string() << ":\n" << mine.confusion.table();
    all.add(mine);
  }
  std::cout << "all " << all.states << " states:\n" << all.confusion.table();
  return all;
}

TEST(NoisyAccuracy, DepthNoiseOf2MmKeepsEveryPerceptTypeAt095) {
  const testing::Scored all = scoreUnder({0, 0.002});
  EXPECT_GE(all.held, 5);
  testing::expectEveryKindAtLeast(all.confusion, 0.95);
}

TEST(NoisyAccuracy, ColourNoiseOf01KeepsEveryPerceptTypeAt080) {
  const testing::Scored all = scoreUnder({0.1, 0});
  EXPECT_GE(all.held, 5);
  testing::expectEveryKindAtLeast(all.confusion, 0.8);
}

}  // namespace
}  // namespace pegaso::vision
