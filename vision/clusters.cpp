#include "vision/clusters.h"

#include <algorithm>
#include <cmath>

namespace pegaso::vision {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Whether two footprint bounds meet (a line of points has empty bounds).
bool meet(const cv::Vec4d& a, const cv::Vec4d& b) {
  return std::min(a[2], b[2]) >= std::max(a[0], b[0]) &&
         std::min(a[3], b[3]) >= std::max(a[1], b[1]);
}

// Whether a view sees through the gap [z0, z1] of the column `box`: points
// inside its footprint, shifted toward each camera, behind which the view
// shows something farther.
bool seenThrough(const std::vector<View>& views, const cv::Vec4d& box, double z0, double z1) {
  const cv::Vec2d c((box[0] + box[2]) / 2, (box[1] + box[3]) / 2);
  const double r = std::min(box[2] - box[0], box[3] - box[1]) / 2;
  for (const View& v : views) {
    cv::Vec2d to(v.camera.position[0] - c[0], v.camera.position[1] - c[1]);
    const double n = cv::norm(to);
    if (n > 1e-9) to /= n;
    for (double f : {0.0, 0.3, 0.6})
      for (double z = z0 + 0.002; z <= z1 - 0.002; z += 0.004) {
        const cv::Vec2d p = c + f * r * to;
        if (see(v, {p[0], p[1], z}, 0.004) == Seen::kThrough) return true;
      }
  }
  return false;
}

}  // namespace

Cluster describeCluster(const Cloud& cloud, int color, std::vector<int> ids) {
  Cluster c;
  c.color = color;
  std::vector<double> z;
  c.box = {1e9, 1e9, -1e9, -1e9};
  for (int i : ids) {
    const auto& p = cloud.points[i].p;
    z.push_back(p[2]);
    c.mean += cv::Vec2d(p[0], p[1]);
    c.box = {std::min<double>(c.box[0], p[0]), std::min<double>(c.box[1], p[1]),
             std::max<double>(c.box[2], p[0]), std::max<double>(c.box[3], p[1])};
  }
  c.mean *= 1.0 / ids.size();
  std::vector<double> r;
  for (int i : ids) {
    const auto& p = cloud.points[i].p;
    r.push_back(std::hypot(p[0] - c.mean[0], p[1] - c.mean[1]));
  }
  // Order statistics a few points in, so that a stray pixel moves nothing.
  const double q = std::min(0.01, 3.0 / ids.size());
  c.zlo = quantile(z, q);
  c.zhi = quantile(z, 1 - q);
  c.radius = quantile(r, 0.95);
  c.ids = std::move(ids);
  return c;
}

std::vector<Cluster> columnClusters(const Cloud& cloud, const std::vector<View>& views,
                                    const std::vector<double>& width, double voxel,
                                    int min_points) {
  std::vector<Cluster> all, out;
  for (int c = 0; c < static_cast<int>(width.size()); ++c)
    for (auto& ids : clusterPoints(cloud, static_cast<uint8_t>(c), voxel))
      all.push_back(describeCluster(cloud, c, std::move(ids)));
  // Join pieces of one column, as long as something is joined.
  for (bool joined = true; joined;) {
    joined = false;
    for (size_t a = 0; a < all.size() && !joined; ++a)
      for (size_t b = a + 1; b < all.size() && !joined; ++b) {
        const Cluster &A = all[a], &B = all[b];
        if (A.color != B.color) continue;
        // Near each other (their bounds within 1 cm), and together no wider than one payload.
        const cv::Vec4d near = A.box + cv::Vec4d(-0.01, -0.01, 0.01, 0.01);
        if (!meet(near, B.box)) continue;
        const cv::Vec4d u(std::min(A.box[0], B.box[0]), std::min(A.box[1], B.box[1]),
                          std::max(A.box[2], B.box[2]), std::max(A.box[3], B.box[3]));
        if (std::max(u[2] - u[0], u[3] - u[1]) > width[A.color]) continue;
        const double g0 = std::min(A.zhi, B.zhi), g1 = std::max(A.zlo, B.zlo);
        bool between = false;
        for (const Cluster& C : all)
          if (C.color != A.color && meet(C.box, A.box) && meet(C.box, B.box) && C.zhi > g0 &&
              C.zlo < g1)
            between = true;
        if (between || (g1 - g0 > 0.004 && seenThrough(views, A.box, g0, g1))) continue;
        std::vector<int> ids = A.ids;
        ids.insert(ids.end(), B.ids.begin(), B.ids.end());
        all[a] = describeCluster(cloud, A.color, std::move(ids));
        all.erase(all.begin() + b);
        joined = true;
      }
  }
  for (auto& c : all)
    if (static_cast<int>(c.ids.size()) >= min_points) out.push_back(std::move(c));
  return out;
}

cv::Vec2d awayFromCameras(const Cloud& cloud, const std::vector<int>& ids) {
  cv::Vec2d s(0, 0);
  for (int i : ids) {
    const CloudPoint& p = cloud.points[i];
    const cv::Vec3d& o = cloud.origins[p.view];
    cv::Vec2d d(p.p[0] - o[0], p.p[1] - o[1]);
    const double n = cv::norm(d);
    if (n > 1e-9) s += d / n;
  }
  return ids.empty() ? s : s / static_cast<double>(ids.size());
}

}  // namespace pegaso::vision
