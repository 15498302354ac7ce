#include "bench/mc/zstd_frames.h"

#include <zstd.h>
#include <zstd_errors.h>

#include <stdexcept>

#include "reasoning/error.h"

namespace pegaso::mc {
namespace {

// Level 6 writes half the bytes of zstd's default (3) at no cost a model MC
// notices; 9 slows it (docs/results.md, "Runs files").
constexpr int kLevel = 6;
// A zstd frame's first four bytes, little-endian 0xFD2FB528.
constexpr std::string_view kMagic("\x28\xb5\x2f\xfd", 4);

[[noreturn]] void corrupt(const std::string& file, int frame, size_t at, const std::string& why) {
  throw InputError("frame " + std::to_string(frame) + " (byte " + std::to_string(at) + "): " + why +
                       "; the file is damaged",
                   file);
}

// The text of the frame of `size` bytes at `at`.
std::string decode(std::string_view bytes, size_t at, size_t size, const std::string& file,
                   int frame, ZSTD_DCtx* ctx) {
  ZSTD_DCtx_reset(ctx, ZSTD_reset_session_only);
  std::string text;
  ZSTD_inBuffer in{bytes.data() + at, size, 0};
  char chunk[1 << 16];
  size_t left = 1;
  while (left != 0) {
    ZSTD_outBuffer out{chunk, sizeof chunk, 0};
    left = ZSTD_decompressStream(ctx, &out, &in);
    if (ZSTD_isError(left)) corrupt(file, frame, at, ZSTD_getErrorName(left));
    text.append(chunk, out.pos);
    if (left != 0 && in.pos == in.size && out.pos < out.size)
      corrupt(file, frame, at, "the frame ends early");
  }
  return text;
}

}  // namespace

FrameCompressor::FrameCompressor() : ctx_(ZSTD_createCCtx()) {
  if (!ctx_) throw std::runtime_error("zstd: cannot make a compression context");
  ZSTD_CCtx_setParameter(ctx_, ZSTD_c_compressionLevel, kLevel);
  ZSTD_CCtx_setParameter(ctx_, ZSTD_c_checksumFlag, 1);
}

FrameCompressor::~FrameCompressor() { ZSTD_freeCCtx(ctx_); }

std::string FrameCompressor::frame(std::string_view text) {
  std::string out(ZSTD_compressBound(text.size()), '\0');
  const size_t n = ZSTD_compress2(ctx_, out.data(), out.size(), text.data(), text.size());
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

size_t decodeFrames(std::string_view bytes, const std::string& file,
                    const std::function<void(std::string_view, int)>& each) {
  std::unique_ptr<ZSTD_DCtx, size_t (*)(ZSTD_DCtx*)> ctx(ZSTD_createDCtx(), ZSTD_freeDCtx);
  if (!ctx) throw std::runtime_error("zstd: cannot make a decompression context");
  size_t at = 0;
  for (int frame = 1; at < bytes.size(); ++frame) {
    const size_t size = ZSTD_findFrameCompressedSize(bytes.data() + at, bytes.size() - at);
    if (ZSTD_isError(size)) {
      // Cut short: the last frame, and no frame starts after its own start.
      if (ZSTD_getErrorCode(size) == ZSTD_error_srcSize_wrong &&
          bytes.find(kMagic, at + 1) == std::string_view::npos)
        return at;
      corrupt(file, frame, at, ZSTD_getErrorName(size));
    }
    const std::string text = decode(bytes, at, size, file, frame, ctx.get());
    if (!text.empty() && text.back() != '\n')
      corrupt(file, frame, at, "the frame ends inside a line");
    each(text, frame);
    at += size;
  }
  return at;
}

}  // namespace pegaso::mc
