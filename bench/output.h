// Writing results: atomically (temporary file, then rename), never half.
#pragma once

#include <filesystem>
#include <string>

namespace pegaso {

// Writes `content` to `path` through `path.tmp` and a rename; creates the
// parent folders. Throws std::runtime_error naming the path on failure.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

}  // namespace pegaso
