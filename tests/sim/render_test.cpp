#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/renderer.h"
#include "sim/world.h"
#include "sim_fixtures.h"

namespace pegaso::sim {
namespace {

// Whether the pixel shows colour c under white light of some brightness:
// lit well enough, and its chromaticity that of c (all of c's channels
// are scaled alike by diffuse lighting; materials have no specular).
bool looksLike(const uint8_t* px, const Rgb& c) {
  const double r = px[0] / 255.0, g = px[1] / 255.0, b = px[2] / 255.0;
  const double bright = std::max({r, g, b});
  const double cmax = std::max({c.r, c.g, c.b});
  if (bright < 0.3) return false;
  const double k = bright / cmax;
  return std::max({std::abs(r - k * c.r), std::abs(g - k * c.g), std::abs(b - k * c.b)}) < 0.12;
}

class Render : public ::testing::Test {
 protected:
  void SetUp() override { w.settle(); }
  ScenarioFile s = testing::mixedScenario();
  World w{s, s.sim, s.vision, 3};
  Renderer r{w.model()};
};

TEST_F(Render, FrameHasTheRequestedSizeAndThePinholeIntrinsics) {
  for (auto [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    Frame f = r.render(w, "top", width, height);
    EXPECT_EQ(f.width, width);
    EXPECT_EQ(f.height, height);
    EXPECT_EQ(f.rgb.size(), 3u * width * height);
    EXPECT_EQ(f.depth.size(), 1u * width * height);
    EXPECT_DOUBLE_EQ(f.camera.fy, height / 2.0 / std::tan(M_PI / 8));
    EXPECT_DOUBLE_EQ(f.camera.fx, f.camera.fy);
    EXPECT_DOUBLE_EQ(f.camera.cx, width / 2.0);
    EXPECT_DOUBLE_EQ(f.camera.cy, height / 2.0);
  }
}

TEST_F(Render, TopCameraLooksStraightDownWithImageRightAlongWorldX) {
  CameraModel c = r.cameraModel(w.data(), "top", 640, 480);
  // Columns of the rotation: camera x = world +x, camera y (image down) =
  // world -y, optical axis = world -z.
  const double expected[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(c.rotation[i], expected[i], 1e-9) << i;
  auto uv = c.project({s.pallet.at[0], s.pallet.at[1], 0});
  EXPECT_NEAR(uv[0], 320, 1e-6);
  EXPECT_NEAR(uv[1], 240, 1e-6);
}

TEST_F(Render, EveryPayloadOnTopOfItsStackShowsItsColourWhereItsTopProjects) {
  const State state = w.trueState();
  for (auto [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    Frame f = r.render(w, "top", width, height);
    for (int x = 0; x < w.domain().numPayloads(); ++x) {
      if (!state.clear(x)) continue;
      const PayloadExtent e = w.payloadExtent(x);
      auto uvz = f.camera.project({e.centre[0], e.centre[1], e.top});
      const int col = static_cast<int>(uvz[0]), row = static_cast<int>(uvz[1]);
      ASSERT_TRUE(col >= 0 && col < width && row >= 0 && row < height) << x;
      EXPECT_TRUE(looksLike(f.rgbAt(col, row), s.payloads[x].color))
          << s.payloads[x].name << " at " << col << "," << row << ": " << int(f.rgbAt(col, row)[0])
          << " " << int(f.rgbAt(col, row)[1]) << " " << int(f.rgbAt(col, row)[2]);
      // The depth there is the distance to that top along the optical axis.
      EXPECT_NEAR(f.depthAt(col, row), uvz[2], 0.004) << s.payloads[x].name;
    }
  }
}

TEST_F(Render, EveryPixelThatSeesAPayloadInTheSideViewShowsItsColour) {
  Frame f = r.render(w, "side", 640, 480);
  const int n = w.domain().numPayloads();
  std::vector<int> seen(n, 0), matching(n, 0);
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col) {
      // The surface point this pixel shows, back-projected from its depth:
      // whose box holds it (a millimetre clear of the boxes above and below)?
      auto p = f.camera.unproject(col + 0.5, row + 0.5, f.depthAt(col, row));
      for (int x = 0; x < n; ++x) {
        const PayloadExtent e = w.payloadExtent(x);
        auto [hx, hy] = s.payloads[x].halfFootprint();
        if (std::abs(p[0] - e.centre[0]) > hx + 0.001 ||
            std::abs(p[1] - e.centre[1]) > hy + 0.001 || p[2] < e.bottom + 0.001 ||
            p[2] > e.top - 0.001)
          continue;
        ++seen[x];
        matching[x] += looksLike(f.rgbAt(col, row), s.payloads[x].color);
      }
    }
  // Each payload, the lower ones of the towers too, is in view, and nearly
  // every pixel of it has its colour (edges blend with the background).
  for (int x = 0; x < n; ++x) {
    EXPECT_GT(seen[x], 30) << s.payloads[x].name;
    EXPECT_GE(matching[x], 0.9 * seen[x]) << s.payloads[x].name;
  }
}

TEST_F(Render, UnprojectingEachPixelsDepthLandsOnTheSurfaceItShows) {
  Frame f = r.render(w, "top", 320, 240);
  // Pixels of bare pallet (inside the pallet, outside every slot and
  // payload footprint) back-project onto the plane z = 0.
  int checked = 0;
  for (int row = 0; row < f.height; row += 7)
    for (int col = 0; col < f.width; col += 7) {
      auto p = f.camera.unproject(col + 0.5, row + 0.5, f.depthAt(col, row));
      bool bare = std::abs(p[0] - s.pallet.at[0]) < s.pallet.size[0] / 2 - 0.01 &&
                  std::abs(p[1] - s.pallet.at[1]) < s.pallet.size[1] / 2 - 0.01;
      for (const auto& l : s.landmarks)
        bare = bare && (std::abs(p[0] - l.at[0]) > l.size[0] + 0.01 ||
                        std::abs(p[1] - l.at[1]) > l.size[1] + 0.01);
      for (int x = 0; x < w.domain().numPayloads(); ++x)
        bare = bare && std::hypot(p[0] - w.payloadExtent(x).centre[0],
                                  p[1] - w.payloadExtent(x).centre[1]) > 0.08;
      if (!bare) continue;
      ++checked;
      EXPECT_NEAR(p[2], 0.0, 0.002) << col << "," << row;
    }
  EXPECT_GT(checked, 300);
}

TEST_F(Render, BothCamerasSeeEveryLandmarkAndTheTopOneSeesFreeSlotOutlines) {
  for (const char* cam : {"top", "side"}) {
    CameraModel c = r.cameraModel(w.data(), cam, 640, 480);
    for (const auto& l : s.landmarks)
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0}) {
          auto uv = c.project({l.at[0] + sx * l.size[0], l.at[1] + sy * l.size[1], 0});
          EXPECT_TRUE(uv[0] >= 0 && uv[0] < 640 && uv[1] >= 0 && uv[1] < 480) << cam << l.name;
        }
  }
  // l3 is free: its outline is dark, the pallet inside it is not.
  Frame f = r.render(w, "top", 640, 480);
  const auto& l3 = s.landmarks[2];
  auto edge = f.camera.project({l3.at[0] - l3.size[0] + 0.0025, l3.at[1], 0});
  auto inside = f.camera.project({l3.at[0], l3.at[1], 0});
  auto brightness = [&](const std::array<double, 3>& uv) {
    const uint8_t* p = f.rgbAt(static_cast<int>(uv[0]), static_cast<int>(uv[1]));
    return p[0] + p[1] + p[2];
  };
  EXPECT_LT(brightness(edge) * 1.5, brightness(inside));
}

TEST_F(Render, SideCameraShowsTheToolAtHome) {
  Frame f = r.render(w, "side", 640, 480);
  auto uvz = f.camera.project(w.eePosition());
  ASSERT_TRUE(uvz[0] >= 0 && uvz[0] < 640 && uvz[1] >= 0 && uvz[1] < 480);
  // Just above the tip, the grapple itself (nearer than anything behind).
  const Vec3 ee = w.eePosition();
  auto above = f.camera.project({ee[0], ee[1], ee[2] + 0.02});
  const int col = static_cast<int>(above[0]), row = static_cast<int>(above[1]);
  EXPECT_NEAR(f.depthAt(col, row), above[2], 0.04);
  const uint8_t* px = f.rgbAt(col, row);
  EXPECT_LT(px[0] + px[1] + px[2], 3 * 60);  // the dark end effector
}

TEST_F(Render, ShadowsCanBeAskedFor) {
  Renderer shaded(w.model(), {.shadows = true});
  Frame plain = r.render(w, "side", 320, 240), shadow = shaded.render(w, "side", 320, 240);
  long darker = 0;
  for (size_t i = 0; i < plain.rgb.size(); ++i) darker += shadow.rgb[i] + 8 < plain.rgb[i];
  EXPECT_GT(darker, 50);
}

// The observations' renderer has a buffer of the frame's size: a smaller
// buffer to clear, and the same pixels and depths as the model's buffer.
TEST_F(Render, ABufferOfTheFramesSizeDrawsTheSamePixels) {
  for (auto [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    Renderer fitted(w.model(), {.width = width, .height = height});
    for (const char* cam : {"top", "side"}) {
      Frame a = r.render(w, cam, width, height), b = fitted.render(w, cam, width, height);
      EXPECT_EQ(a.rgb, b.rgb) << cam << " " << width;
      EXPECT_EQ(a.depth, b.depth) << cam << " " << width;
    }
    EXPECT_THROW(fitted.render(w, "top", width + 1, height), std::invalid_argument);
  }
}

TEST_F(Render, RejectsUnknownCamerasAndOversizedFrames) {
  EXPECT_THROW(r.render(w, "nowhere", 64, 48), std::invalid_argument);
  EXPECT_THROW(r.render(w, "top", 100000, 48), std::invalid_argument);
}

}  // namespace
}  // namespace pegaso::sim
