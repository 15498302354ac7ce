// Output: what encodePng writes decodes to the image's pixels; a file
// that cannot be written atomically leaves nothing behind; a file option is
// refused when it names a folder or a place no file can be made.
#include "bench/io/output.h"

#include <gtest/gtest.h>
#include <spng.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "reasoning/error.h"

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

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("pegaso_output_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(WriteFileAtomic, AFailedRenameLeavesNoTemporaryFile) {
  const fs::path dir = freshDir("rename");
  fs::create_directories(dir / "taken" / "inside");  // a folder, not empty: no rename onto it
  EXPECT_THROW(writeFileAtomic(dir / "taken", "content"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(dir / "taken" / "inside"));
  EXPECT_FALSE(fs::exists(dir / "taken.tmp"));
  writeFileAtomic(dir / "file.txt", "content");
  std::ifstream in(dir / "file.txt");
  std::string read;
  std::getline(in, read);
  EXPECT_EQ(read, "content");
  EXPECT_FALSE(fs::exists(dir / "file.txt.tmp"));
  fs::remove_all(dir);
}

TEST(CheckOutputFile, AFolderOrAFileOnTheWayIsRefused) {
  const fs::path dir = freshDir("check");
  std::ofstream(dir / "plain") << "x";
  EXPECT_THROW(checkOutputFile(dir, "--junit"), InputError);
  EXPECT_THROW(checkOutputFile(dir / "sub/", "--junit"), InputError);
  EXPECT_THROW(checkOutputFile(dir / "plain" / "report.xml", "--junit"), InputError);
  checkOutputFile(dir / "new" / "report.xml", "--junit");
  checkOutputFile(dir / "plain", "--junit");  // a file is replaced
  EXPECT_FALSE(fs::exists(dir / "new"));
  try {
    checkOutputFile(dir, "--junit");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--junit: expected a file name", 0), 0u) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::io
