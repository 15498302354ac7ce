// A rendered frame as PNG: its pixels encoded as they are, a frame whose
// pixels do not match its size refused.
#include "bench/physics/frame_png.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "bench/io/output.h"

namespace pegaso::physics {
namespace {

TEST(FramePng, IsTheImagesPng) {
  sim::Frame f;
  f.width = 5;
  f.height = 3;
  f.rgb.resize(3 * 5 * 3);
  for (size_t i = 0; i < f.rgb.size(); ++i) f.rgb[i] = static_cast<uint8_t>(i * 13);
  EXPECT_EQ(encodePng(f), io::encodePng(5, 3, f.rgb.data()));
}

TEST(FramePng, AFrameWhosePixelsDoNotMatchItsSizeIsRefused) {
  sim::Frame f;
  f.width = 4;
  f.height = 4;
  f.rgb.resize(3 * 4 * 3);
  EXPECT_THROW(encodePng(f), std::runtime_error);
}

}  // namespace
}  // namespace pegaso::physics
