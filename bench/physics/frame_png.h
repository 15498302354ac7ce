// A rendered frame's colour image as PNG bytes (bench/io/output.h encodes).
#pragma once

#include <string>

#include "sim/frame.h"

namespace pegaso::physics {

// Throws std::runtime_error if the frame's pixels do not match its size or
// cannot be encoded.
std::string encodePng(const sim::Frame& f);

}  // namespace pegaso::physics
