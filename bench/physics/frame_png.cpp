#include "bench/physics/frame_png.h"

#include <cstddef>
#include <stdexcept>

#include "bench/io/output.h"

namespace pegaso::physics {

std::string encodePng(const sim::Frame& f) {
  if (f.rgb.size() != size_t(3) * size_t(f.width) * size_t(f.height))
    throw std::runtime_error("cannot encode a frame as PNG: its size does not match its pixels");
  return io::encodePng(f.width, f.height, f.rgb.data());
}

}  // namespace pegaso::physics
