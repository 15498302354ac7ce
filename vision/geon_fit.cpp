#include "vision/geon_fit.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace pegaso::vision {
namespace {

// A mean distance of the points to the surface this small is a fit (m).
constexpr double kGoodFit = 0.0003;
// A later start must cost less than this share of the best so far: depth
// noise leaves near-equal costs for the pose behind the seen faces (the
// first start's side) and its mirror in front of them.
constexpr double kClearlyBetter = 0.8;

// The turn of the points' footprint (minimum-area rectangle), radians.
double footprintYaw(const std::vector<cv::Vec3d>& pts) {
  if (pts.size() < 5) return 0;
  std::vector<cv::Point2f> xy;
  for (const auto& p : pts) xy.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]));
  return cv::minAreaRect(xy).angle * CV_PI / 180;
}

// The centre of the circle nearest the points' footprint (algebraic fit).
std::optional<cv::Vec2d> circleCentre(const std::vector<cv::Vec3d>& pts) {
  if (pts.size() < 6) return std::nullopt;
  cv::Mat A(static_cast<int>(pts.size()), 3, CV_64F), b(static_cast<int>(pts.size()), 1, CV_64F);
  for (size_t i = 0; i < pts.size(); ++i) {
    A.at<double>(i, 0) = pts[i][0];
    A.at<double>(i, 1) = pts[i][1];
    A.at<double>(i, 2) = 1;
    b.at<double>(i) = -(pts[i][0] * pts[i][0] + pts[i][1] * pts[i][1]);
  }
  cv::Mat s;
  if (!cv::solve(A, b, s, cv::DECOMP_SVD)) return std::nullopt;
  return cv::Vec2d(-s.at<double>(0) / 2, -s.at<double>(1) / 2);
}

}  // namespace

GeonFit fitPose(const Geon& g, const std::vector<cv::Vec3d>& pts, const cv::Vec2d& away,
                double centre_z, bool fit_z) {
  cv::Vec3d mean(0, 0, 0);
  for (const auto& p : pts) mean += p;
  if (!pts.empty()) mean *= 1.0 / pts.size();
  const double reach = 0.6 * std::hypot(g.half[0], g.half[1]);
  std::vector<cv::Vec2d> starts{cv::Vec2d(mean[0], mean[1]) + reach * away, {mean[0], mean[1]}};
  if (!g.hasYaw())
    if (auto c = circleCentre(pts);
        c && std::hypot((*c)[0] - mean[0], (*c)[1] - mean[1]) < 2 * reach)
      starts.push_back(*c);
  const double yaw = g.hasYaw() ? footprintYaw(pts) : 0;
  GeonFit best;
  best.cost = std::numeric_limits<double>::infinity();
  for (const auto& s : starts)
    for (double turn : g.hasYaw() ? std::vector<double>{0, CV_PI / 4} : std::vector<double>{0}) {
      GeonFit start;
      start.centre = {s[0], s[1], centre_z};
      start.yaw = yaw + turn;
      GeonFit f = fitGeon(g, pts, start, fit_z);
      if (f.cost < kClearlyBetter * best.cost || !std::isfinite(best.cost)) best = f;
      // The points lie on its surface: no other start can do much better.
      if (best.cost < kGoodFit) return best;
    }
  return best;
}

// Whether most of the top face of a fitted geon is covered by points seen
// at its top (nothing stands on it).
bool topFaceSeen(const Geon& g, const GeonFit& f, const std::vector<cv::Vec3d>& pts, double top) {
  const double cell = 0.004;
  const int nx = std::max(1, static_cast<int>(2 * g.half[0] / cell));
  const int ny = std::max(1, static_cast<int>(2 * g.half[1] / cell));
  std::vector<uint8_t> hit(nx * ny, 0);
  const double cs = std::cos(f.yaw), sn = std::sin(f.yaw);
  const bool flat = g.shape == Shape::kBox || g.shape == Shape::kCylinder;
  const double band = flat ? 0.002 : 0.3 * g.half[2];
  for (const auto& p : pts) {
    if (p[2] < top - band) continue;
    double dx = p[0] - f.centre[0], dy = p[1] - f.centre[1];
    double lx = cs * dx + sn * dy, ly = -sn * dx + cs * dy;
    int ix = static_cast<int>((lx + g.half[0]) / cell),
        iy = static_cast<int>((ly + g.half[1]) / cell);
    if (ix >= 0 && ix < nx && iy >= 0 && iy < ny) hit[iy * nx + ix] = 1;
  }
  // Cells inside the top face (its inner part: the rim is seen edge-on).
  int inside = 0, covered = 0;
  const double scale = flat ? 1.0 : 0.6;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      double lx = (ix + 0.5) * cell - g.half[0], ly = (iy + 0.5) * cell - g.half[1];
      double ax = g.half[0] * scale - cell, ay = g.half[1] * scale - cell;
      bool in = g.shape == Shape::kBox ? std::abs(lx) <= ax && std::abs(ly) <= ay
                                       : (lx * lx) / (ax * ax) + (ly * ly) / (ay * ay) <= 1;
      if (!in) continue;
      ++inside;
      covered += hit[iy * nx + ix];
    }
  return inside > 0 && covered >= 0.5 * inside;
}

}  // namespace pegaso::vision
