// Lines in independent zstd frames, the encoding of runs.jsonl.zst
// (docs/scenario-format.md, "Outputs of mc and merge"): each frame holds
// whole lines and decodes on its own, so frames appended one at a time
// leave a readable file at every moment but one frame's write.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>

struct ZSTD_CCtx_s;

namespace pegaso::mc {

// Compresses texts to zstd frames, each with its content size and a
// checksum of its content.
class FrameCompressor {
 public:
  FrameCompressor();
  ~FrameCompressor();
  FrameCompressor(const FrameCompressor&) = delete;
  FrameCompressor& operator=(const FrameCompressor&) = delete;
  // One frame of `text`; throws std::runtime_error when libzstd fails.
  std::string frame(std::string_view text);

 private:
  ZSTD_CCtx_s* ctx_;
};

// Decodes the frames of `bytes` in order, handing `each` every frame's text
// and number (from 1). Returns the size of the whole frames: less than
// bytes.size() when the last frame is cut short (a write killed midway).
// Throws InputError naming `file`, the frame and its byte offset when the
// data is no zstd frame, fails its checksum, or a frame ends inside a line.
size_t decodeFrames(std::string_view bytes, const std::string& file,
                    const std::function<void(std::string_view text, int frame)>& each);

}  // namespace pegaso::mc
