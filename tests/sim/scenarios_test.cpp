// Every shipped scenario (scenarios/*.yaml) in physics: it settles, and the
// true state read back from physics is the scenario's initial state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bench/scenario/yaml.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "sim_fixtures.h"

namespace pegaso::sim {
namespace {

std::vector<std::string> shippedScenarios() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(PEGASO_SOURCE_DIR "/scenarios"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class Shipped : public ::testing::TestWithParam<std::string> {};

TEST(ShippedScenarios, ThereAreSome) { EXPECT_GE(shippedScenarios().size(), 3u); }

TEST_P(Shipped, SettlesToItsInitialStateWithNoPayloadMovingTwoMillimetres) {
  const ScenarioFile s = loadScenario(GetParam());
  World w(s, s.sim, s.vision, s.seed);
  std::vector<Vec3> before;
  for (int x = 0; x < w.domain().numPayloads(); ++x) before.push_back(w.payloadExtent(x).centre);
  w.settle();
  for (int x = 0; x < w.domain().numPayloads(); ++x) {
    const Vec3 a = before[x], b = w.payloadExtent(x).centre;
    EXPECT_LT(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 0.002) << w.domain().name(x);
  }
  Towers initial;
  initial.towers = s.initial_towers;
  initial.ground = s.initial_ground;
  EXPECT_EQ(w.trueState(), State::fromTowers(w.domain(), initial))
      << w.trueState().toString(w.domain());
  EXPECT_FALSE(w.unstable());
}

TEST_P(Shipped, BothCamerasSeeEveryLandmark) {
  const ScenarioFile s = loadScenario(GetParam());
  World w(s, s.sim, s.vision, s.seed);
  Renderer r(w.model());
  for (const auto& cam : s.vision.cameras) {
    CameraModel c = r.cameraModel(w.data(), cam, s.vision.width, s.vision.height);
    for (const auto& l : s.landmarks)
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0}) {
          auto uv = c.project({l.at[0] + sx * l.size[0], l.at[1] + sy * l.size[1], 0});
          EXPECT_TRUE(uv[0] >= 0 && uv[0] < c.width && uv[1] >= 0 && uv[1] < c.height)
              << cam << " " << l.name;
        }
  }
}

TEST_P(Shipped, ArmReachesAboveEveryLandmarkFromThePalletToAFullTower) {
  const ScenarioFile s = loadScenario(GetParam());
  World w(s, s.sim, s.vision, s.seed);
  // The lowest grasp (2 cm), and above a tower of four 5 cm payloads with a
  // fifth carried on it and the approach clearance.
  for (const auto& l : s.landmarks)
    for (double z : {0.02, 0.20 + 0.05 + kApproachClearance})
      EXPECT_TRUE(testing::toolDownIk(w.model(), {l.at[0], l.at[1], z}, kHomePose))
          << l.name << " at " << z;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Shipped, ::testing::ValuesIn(shippedScenarios()),
                         [](const auto& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

}  // namespace
}  // namespace pegaso::sim
