// WebM clips (bench/io/clip.h): what the encoder writes, the decoder reads
// back as the same number of frames, at their times, for the stated
// duration, close to the frames given.
#include "bench/io/clip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace pegaso::io {
namespace {

constexpr int kWidth = 96, kHeight = 64;

// A dark background, a light gradient band, and a red square that moves
// four pixels a frame: motion the codec has to follow.
std::vector<uint8_t> scene(int k) {
  std::vector<uint8_t> rgb(3 * kWidth * kHeight);
  for (int r = 0; r < kHeight; ++r)
    for (int c = 0; c < kWidth; ++c) {
      uint8_t* p = &rgb[3 * (r * kWidth + c)];
      const bool square = c >= 4 * k && c < 4 * k + 16 && r >= 20 && r < 36;
      p[0] = square ? 220 : static_cast<uint8_t>(40 + c);
      p[1] = square ? 30 : static_cast<uint8_t>(40 + r);
      p[2] = square ? 30 : 60;
    }
  return rgb;
}

double meanAbsError(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::abs(int(a[i]) - int(b[i]));
  return sum / a.size();
}

TEST(Clip, DecodesToTheFramesItWasGivenAtTheirTimes) {
  constexpr int kFrames = 17;
  constexpr int64_t kFrameUs = 80000;
  ClipEncoder e(kWidth, kHeight, kFrameUs);
  for (int k = 0; k < kFrames; ++k) e.add(scene(k).data());
  EXPECT_EQ(e.frames(), kFrames);
  const std::string webm = e.finish();
  ASSERT_GT(webm.size(), 100u);
  EXPECT_EQ(webm.substr(0, 4), std::string("\x1a\x45\xdf\xa3", 4));  // EBML, as WebM begins

  const DecodedClip d = decodeClip(webm);
  EXPECT_EQ(d.width, kWidth);
  EXPECT_EQ(d.height, kHeight);
  ASSERT_EQ(d.rgb.size(), static_cast<size_t>(kFrames));
  ASSERT_EQ(d.times.size(), static_cast<size_t>(kFrames));
  EXPECT_NEAR(d.duration, kFrames * kFrameUs * 1e-6, 1e-3);
  for (int k = 0; k < kFrames; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_NEAR(d.times[k], k * kFrameUs * 1e-6, 1e-3);
    // Lossy, but close: 4 levels of 255 on average. Frame k is closer to
    // the scene of frame k than to its neighbours' (the square has moved).
    const double own = meanAbsError(d.rgb[k], scene(k));
    EXPECT_LT(own, 4.0);
    if (k > 0) {
      EXPECT_LT(own, meanAbsError(d.rgb[k], scene(k - 1)));
    }
  }
}

TEST(Clip, TheSameFramesGiveTheSameBytes) {
  std::string bytes[2];
  for (std::string& b : bytes) {
    ClipEncoder e(kWidth, kHeight, 100000);
    for (int k = 0; k < 5; ++k) e.add(scene(k).data());
    b = e.finish();
  }
  EXPECT_EQ(bytes[0], bytes[1]);
}

TEST(Clip, BadSizesAndBytesAreRefused) {
  EXPECT_THROW(ClipEncoder(95, 64, 80000), std::runtime_error);
  EXPECT_THROW(ClipEncoder(96, 64, 0), std::runtime_error);
  EXPECT_THROW(decodeClip("not a clip at all"), std::runtime_error);
  EXPECT_THROW(decodeClip(""), std::runtime_error);
  ClipEncoder e(kWidth, kHeight, 80000);
  e.add(scene(0).data());
  const std::string webm = e.finish();
  EXPECT_THROW(e.add(scene(1).data()), std::runtime_error);
  EXPECT_THROW(e.finish(), std::runtime_error);
  // A clip cut in its header is no clip.
  EXPECT_THROW(decodeClip(webm.substr(0, 20)), std::runtime_error);
}

}  // namespace
}  // namespace pegaso::io
