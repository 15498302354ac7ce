// Writing results: atomically (temporary file, then rename), never half;
// frames as PNG.
#pragma once

#include <filesystem>
#include <string>

#include "sim/frame.h"

namespace pegaso {

// Writes `content` to `path` through `path.tmp` and a rename; creates the
// parent folders. Throws std::runtime_error naming the path on failure.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

// A frame's colour image as PNG bytes. Throws std::runtime_error if OpenCV
// cannot encode it.
std::string encodePng(const sim::Frame& f);

}  // namespace pegaso
