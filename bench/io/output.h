// Writing results: atomically (temporary file, then rename), never half;
// images as PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace pegaso::io {

// Writes `content` to `path` through `path.tmp` and a rename; creates the
// parent folders. Throws std::runtime_error naming the path on failure,
// leaving neither `path.tmp` nor a half-written `path`.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

// Checks, before anything is computed or written, that `dir` is a folder
// results can be written into: an existing writable folder, or one that
// can be created (its nearest existing ancestor is a writable folder).
// Creates nothing; throws InputError("<what>: ...") otherwise.
void checkOutputFolder(const std::filesystem::path& dir, const std::string& what);
// The same for a file option (`--out FILE`, `--junit FILE`): a file name,
// not a folder, in a folder checkOutputFolder accepts.
void checkOutputFile(const std::filesystem::path& file, const std::string& what);

// An 8-bit RGB image (3 bytes a pixel, R G B, rows from the top, no padding)
// as PNG bytes. Throws std::runtime_error if it cannot be encoded.
std::string encodePng(int width, int height, const uint8_t* rgb);

}  // namespace pegaso::io
