#include "bench/io/output.h"

#include <spng.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::io {

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
  std::error_code made;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), made);
  if (made)
    throw std::runtime_error("cannot create the folder " + path.parent_path().string() + ": " +
                             made.message());
  auto tmp = path;
  tmp += ".tmp";
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + why);
  }
}

void checkOutputFolder(const std::filesystem::path& dir, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path folder = dir.empty() ? fs::path(".") : dir;
  // The nearest part of the path that exists must be a folder we may write in.
  fs::path existing = folder;
  while (!fs::exists(fs::symlink_status(existing, ec)) && existing.has_relative_path() &&
         existing.has_parent_path() && existing.parent_path() != existing)
    existing = existing.parent_path();
  if (!fs::exists(existing, ec)) existing = ".";
  if (!fs::is_directory(existing, ec)) {
    std::string why = existing == folder ? " exists and is not a folder"
                                         : ": " + existing.string() + " is not a folder";
    throw InputError(what + ": " + folder.string() + why);
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError(what + ": cannot write in " + existing.string());
}

void checkOutputFile(const std::filesystem::path& file, const std::string& what) {
  if (file.filename().empty() || std::filesystem::is_directory(file))
    throw InputError(what + ": expected a file name, got " + quoted(file.string()));
  checkOutputFolder(file.parent_path(), what);
}

std::string encodePng(int width, int height, const uint8_t* rgb) {
  const auto fail = [](int err) {
    throw std::runtime_error(std::string("cannot encode an image as PNG: ") + spng_strerror(err));
  };
  if (width <= 0 || height <= 0) fail(SPNG_EINVAL);
  std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
  if (!ctx) fail(SPNG_EMEM);
  spng_ihdr ihdr{};
  ihdr.width = static_cast<uint32_t>(width);
  ihdr.height = static_cast<uint32_t>(height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
  // Fast deflate, as frames are many and mostly flat colour.
  int err = spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (!err) err = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1);
  if (!err) err = spng_set_ihdr(ctx.get(), &ihdr);
  const size_t bytes = size_t(3) * size_t(width) * size_t(height);
  if (!err) err = spng_encode_image(ctx.get(), rgb, bytes, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  if (err) fail(err);
  size_t size = 0;
  std::unique_ptr<void, void (*)(void*)> png(spng_get_png_buffer(ctx.get(), &size, &err),
                                             std::free);
  if (!png) fail(err ? err : SPNG_EMEM);
  return std::string(static_cast<const char*>(png.get()), size);
}

}  // namespace pegaso::io
