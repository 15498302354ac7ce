// PNG output: what encodePng writes decodes to the image's pixels.
#include "bench/io/output.h"

#include <gtest/gtest.h>
#include <spng.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace pegaso::io {
namespace {

// The PNG's RGB8 pixels, its width and height; fails the test if it does not decode.
struct Decoded {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgb;
};
Decoded decode(const std::string& png) {
  std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(0), spng_ctx_free);
  Decoded d;
  EXPECT_EQ(spng_set_png_buffer(ctx.get(), png.data(), png.size()), 0);
  spng_ihdr ihdr{};
  EXPECT_EQ(spng_get_ihdr(ctx.get(), &ihdr), 0);
  d.width = ihdr.width;
  d.height = ihdr.height;
  size_t size = 0;
  EXPECT_EQ(spng_decoded_image_size(ctx.get(), SPNG_FMT_RGB8, &size), 0);
  d.rgb.resize(size);
  EXPECT_EQ(spng_decode_image(ctx.get(), d.rgb.data(), size, SPNG_FMT_RGB8, 0), 0);
  return d;
}

TEST(EncodePng, DecodesToTheImagesPixels) {
  const int width = 37;  // odd, so rows are not a multiple of 4 bytes
  const int height = 11;
  std::vector<uint8_t> rgb(3 * width * height);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>((i * 7919) % 251);
  const std::string png = encodePng(width, height, rgb.data());
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const Decoded d = decode(png);
  EXPECT_EQ(d.width, 37u);
  EXPECT_EQ(d.height, 11u);
  EXPECT_EQ(d.rgb, rgb);
}

TEST(EncodePng, AnEmptyImageIsRefused) {
  const std::vector<uint8_t> rgb(3 * 4 * 4);
  EXPECT_THROW(encodePng(0, 4, rgb.data()), std::runtime_error);
  EXPECT_THROW(encodePng(4, 0, rgb.data()), std::runtime_error);
}

}  // namespace
}  // namespace pegaso::io
