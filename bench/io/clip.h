// Video clips: 8-bit RGB frames at a fixed rate encoded as VP9 in a WebM
// file, and WebM files decoded back to RGB frames, with FFmpeg's libraries
// (libavcodec's libvpx-vp9 encoder and VP9 decoder, libavformat's WebM
// muxer and demuxer, libswscale's colour conversion).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pegaso::io {

// One clip being encoded, in memory. Frames are width x height RGB (3 bytes
// a pixel, rows from the top, no padding); width and height are even. Frame
// k is shown from k x frame_us microseconds on, so a clip of n frames lasts
// n x frame_us. Every failure throws std::runtime_error starting "clip:".
class ClipEncoder {
 public:
  ClipEncoder(int width, int height, int64_t frame_us);
  ~ClipEncoder();
  ClipEncoder(const ClipEncoder&) = delete;
  ClipEncoder& operator=(const ClipEncoder&) = delete;

  void add(const uint8_t* rgb);
  int frames() const;
  int width() const;
  int height() const;
  // The WebM file's bytes (its duration and cues written); the encoder takes
  // no frame afterwards.
  std::string finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A WebM clip decoded: its size, the duration its container states, and
// every frame with its presentation time.
struct DecodedClip {
  int width = 0, height = 0;
  double duration = 0;                    // s
  std::vector<double> times;              // s, one a frame
  std::vector<std::vector<uint8_t>> rgb;  // 3 bytes a pixel, rows from the top
};

// Decodes WebM bytes; throws std::runtime_error starting "clip:" when they
// are not a clip of one video stream.
DecodedClip decodeClip(const std::string& webm);

}  // namespace pegaso::io
