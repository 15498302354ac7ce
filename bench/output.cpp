#include "bench/output.h"

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "reasoning/error.h"

namespace pegaso {

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
  std::error_code made;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), made);
  if (made)
    throw std::runtime_error("cannot create the folder " + path.parent_path().string() + ": " +
                             made.message());
  auto tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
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

std::string encodePng(const sim::Frame& f) {
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);  // OpenCV writes BGR
  std::vector<uchar> png;
  if (!cv::imencode(".png", bgr, png)) throw std::runtime_error("cannot encode a frame as PNG");
  return std::string(png.begin(), png.end());
}

}  // namespace pegaso
