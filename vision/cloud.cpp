#include "vision/cloud.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

namespace pegaso::vision {
namespace {

// Depths beyond this are no surface (m).
constexpr float kFar = 1e6f;

int find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

int64_t voxelKey(int x, int y, int z) {
  return (static_cast<int64_t>(x + (1 << 20)) << 42) | (static_cast<int64_t>(y + (1 << 20)) << 21) |
         static_cast<int64_t>(z + (1 << 20));
}

// The filters' window (pixels, odd).
constexpr int kWindow = 5;
// denoiseColor's window, and the estimated sigma (levels of 255) from
// which it filters: half the classes' tolerance (ColorOptions::max_distance,
// 0.09 of full scale, 23 levels).
constexpr int kColorWindow = 3;
constexpr double kNoisyLevels = 12.0;

// The depth median-filtered within each colour class, so that no depth edge
// between classes blurs: the 5x5 median where the pixel's whole 5x5 window
// has its class, else the median of the window's pixels of its class. Where
// the median moves a pixel by more than the image's noise explains (a
// limb, a corner), its own depth stays: a noiseless image is left as it is.
cv::Mat smoothDepth(const cv::Mat& depth, const cv::Mat& labels) {
  constexpr int h = kWindow / 2;
  if (depth.empty()) return {};
  cv::Mat out, lo, hi;
  cv::medianBlur(depth, out, kWindow);
  const cv::Mat window = cv::getStructuringElement(cv::MORPH_RECT, {kWindow, kWindow});
  cv::erode(labels, lo, window);
  cv::dilate(labels, hi, window);
  std::vector<float> same, change;
  for (int r = 0; r < labels.rows; ++r)
    for (int c = 0; c < labels.cols; ++c) {
      const uint8_t l = labels.at<uint8_t>(r, c);
      if (l == ColorClasses::kNone) continue;
      float& m = out.at<float>(r, c);
      if (lo.at<uint8_t>(r, c) != hi.at<uint8_t>(r, c)) {
        same.clear();
        for (int y = std::max(0, r - h); y <= std::min(labels.rows - 1, r + h); ++y)
          for (int x = std::max(0, c - h); x <= std::min(labels.cols - 1, c + h); ++x)
            if (labels.at<uint8_t>(y, x) == l) same.push_back(depth.at<float>(y, x));
        std::nth_element(same.begin(), same.begin() + same.size() / 2, same.end());
        m = same[same.size() / 2];
      }
      change.push_back(std::abs(m - depth.at<float>(r, c)));
    }
  if (change.empty()) return out;
  // The noise's sigma: the median change, scaled as for Gaussian noise.
  std::nth_element(change.begin(), change.begin() + change.size() / 2, change.end());
  const double limit = 3 * 1.4826 * change[change.size() / 2];
  cv::Mat moved;
  cv::absdiff(out, depth, moved);
  depth.copyTo(out, moved > limit);
  return out;
}

// The box around the pixels of a class, with the filters' margin.
cv::Rect classBox(const cv::Mat& labels) {
  const cv::Rect box = cv::boundingRect(labels != ColorClasses::kNone);
  if (box.empty()) return box;
  constexpr int h = kWindow / 2;
  return (box - cv::Point(h, h) + cv::Size(2 * h, 2 * h)) & cv::Rect({}, labels.size());
}

}  // namespace

cv::Mat denoiseColor(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat median, change;
  cv::medianBlur(bgr, median, kColorWindow);
  cv::absdiff(bgr, median, change);
  std::array<int64_t, 256> histogram{};
  for (int r = 0; r < change.rows; ++r) {
    const uint8_t* v = change.ptr<uint8_t>(r);
    for (int i = 0; i < change.cols * change.channels(); ++i) ++histogram[v[i]];
  }
  const int64_t half = static_cast<int64_t>(change.total() * change.channels()) / 2;
  int m = 0;  // the median change
  for (int64_t seen = histogram[0]; seen <= half && m < 255; seen += histogram[++m]) {
  }
  return 1.4826 * m < kNoisyLevels ? bgr : median;
}

Cloud buildCloud(const std::vector<View>& views, const ColorClasses& classes, const SceneSpec& spec,
                 const CloudOptions& options) {
  const double hx = spec.pallet.size[0] / 2 + options.margin;
  const double hy = spec.pallet.size[1] / 2 + options.margin;
  const double x0 = spec.pallet.at[0] - hx, x1 = spec.pallet.at[0] + hx;
  const double y0 = spec.pallet.at[1] - hy, y1 = spec.pallet.at[1] + hy;
  const double z0 = spec.pallet_top + options.min_height, z1 = spec.pallet_top + options.max_height;
  Cloud cloud;
  for (size_t vi = 0; vi < views.size(); ++vi) {
    const View& view = views[vi];
    const CameraModel& cam = view.camera;
    CV_Assert(view.depth.type() == CV_32F && view.depth.size() == view.bgr.size());
    cv::Mat labels;
    classes.classify(denoiseColor(view.bgr), labels);
    // Only the box around the pixels of a class has points.
    const cv::Rect box = classBox(labels);
    for (int r = box.y; r < box.y + box.height; ++r) {
      uint8_t* lab = labels.ptr<uint8_t>(r);
      const float* depth = view.depth.ptr<float>(r);
      // Pixels that saw nothing belong to no class.
      for (int c = box.x; c < box.x + box.width; ++c)
        if (!(depth[c] > 0 && depth[c] < kFar)) lab[c] = ColorClasses::kNone;
    }
    const cv::Mat smooth = smoothDepth(view.depth(box), labels(box));
    for (int r = box.y; r < box.y + box.height; ++r) {
      uint8_t* lab = labels.ptr<uint8_t>(r);
      const float* depth = smooth.ptr<float>(r - box.y);
      const double yc = (r + 0.5 - cam.cy) / cam.fy;
      for (int c = box.x; c < box.x + box.width; ++c) {
        if (lab[c] == ColorClasses::kNone) continue;
        const float z = depth[c - box.x];
        const cv::Vec3d w =
            cam.rotation * cv::Vec3d((c + 0.5 - cam.cx) / cam.fx * z, yc * z, z) + cam.position;
        if (w[2] < z0 || w[2] > z1 || w[0] < x0 || w[0] > x1 || w[1] < y0 || w[1] > y1) {
          lab[c] = ColorClasses::kNone;
          continue;
        }
        cloud.points.push_back({cv::Vec3f(w), lab[c], static_cast<uint8_t>(vi),
                                static_cast<uint16_t>(c), static_cast<uint16_t>(r)});
      }
    }
    cloud.labels.push_back(labels);
    cloud.origins.push_back(cam.position);
  }
  return cloud;
}

std::vector<std::vector<int>> clusterPoints(const Cloud& cloud, uint8_t color, double voxel) {
  std::vector<int> members, point_cell;
  for (int i = 0; i < static_cast<int>(cloud.points.size()); ++i)
    if (cloud.points[i].color == color) members.push_back(i);
  // Occupied voxels in an open-addressing table (linear probing).
  size_t size = 64;
  while (size < 2 * members.size()) size <<= 1;
  constexpr int64_t kEmpty = -1;
  std::vector<int64_t> table(size, kEmpty);
  std::vector<int> slot_cell(size, -1);
  std::vector<int64_t> cells;
  auto slotOf = [&](int64_t k) {
    // Every bit of the key mixed into the low ones (MurmurHash3's finaliser).
    uint64_t m = static_cast<uint64_t>(k);
    m = (m ^ (m >> 33)) * 0xff51afd7ed558ccdull;
    m = (m ^ (m >> 33)) * 0xc4ceb9fe1a85ec53ull;
    size_t h = static_cast<size_t>(m ^ (m >> 33)) & (size - 1);
    while (table[h] != kEmpty && table[h] != k) h = (h + 1) & (size - 1);
    return h;
  };
  for (int i : members) {
    const auto& p = cloud.points[i].p;
    int64_t k = voxelKey(static_cast<int>(std::floor(p[0] / voxel)),
                         static_cast<int>(std::floor(p[1] / voxel)),
                         static_cast<int>(std::floor(p[2] / voxel)));
    size_t h = slotOf(k);
    if (table[h] == kEmpty) {
      table[h] = k;
      slot_cell[h] = static_cast<int>(cells.size());
      cells.push_back(k);
    }
    point_cell.push_back(slot_cell[h]);
  }
  std::vector<int> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  // Half of the 26 neighbours suffices: each pair is seen from one side.
  constexpr int64_t kX = int64_t{1} << 42, kY = int64_t{1} << 21;
  for (int v = 0; v < static_cast<int>(cells.size()); ++v)
    for (int dx = 0; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0))) continue;
          size_t h = slotOf(cells[v] + dx * kX + dy * kY + dz);
          if (table[h] != kEmpty) parent[find(parent, v)] = find(parent, slot_cell[h]);
        }
  std::vector<int> cluster_of(cells.size(), -1);
  std::vector<std::vector<int>> clusters;
  for (size_t k = 0; k < members.size(); ++k) {
    int root = find(parent, point_cell[k]);
    if (cluster_of[root] < 0) {
      cluster_of[root] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[cluster_of[root]].push_back(members[k]);
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return clusters;
}

}  // namespace pegaso::vision
