#include "vision/geon.h"

#include <algorithm>
#include <cmath>

namespace pegaso::vision {
namespace {

constexpr double kHuber = 0.002;  // m
// A point this far off counts as an outlier (m): loose first, so that a
// start far from the answer still feels every point, then tight.
constexpr double kCaps[] = {0.03, 0.012, 0.006};

double boxDistance(const cv::Vec3d& p, const cv::Vec3d& h) {
  cv::Vec3d q(std::abs(p[0]) - h[0], std::abs(p[1]) - h[1], std::abs(p[2]) - h[2]);
  cv::Vec3d out(std::max(q[0], 0.0), std::max(q[1], 0.0), std::max(q[2], 0.0));
  return cv::norm(out) + std::min(std::max({q[0], q[1], q[2]}), 0.0);
}

double cylinderDistance(const cv::Vec3d& p, double r, double h) {
  const double qx = std::sqrt(p[0] * p[0] + p[1] * p[1]) - r, qz = std::abs(p[2]) - h;
  const double ox = std::max(qx, 0.0), oz = std::max(qz, 0.0);
  return std::sqrt(ox * ox + oz * oz) + std::min(std::max(qx, qz), 0.0);
}

double ellipsoidDistance(const cv::Vec3d& p, const cv::Vec3d& s) {
  cv::Vec3d a(p[0] / s[0], p[1] / s[1], p[2] / s[2]);
  cv::Vec3d b(a[0] / s[0], a[1] / s[1], a[2] / s[2]);
  double k0 = cv::norm(a), k1 = cv::norm(b);
  return k1 > 0 ? k0 * (k0 - 1) / k1 : -std::min({s[0], s[1], s[2]});
}

// The mean of the residuals' magnitudes, each capped at cap.
double robustCost(const std::vector<double>& r, double cap) {
  double s = 0;
  for (double e : r) s += std::min(std::abs(e), cap);
  return s / r.size();
}

// The least squares of fitGeon: the signed distances of the points to g
// posed by a parameter vector v (x, y, then v[iz] the height when iz >= 0,
// then v[iyaw] the yaw when iyaw >= 0; n parameters).
class PoseProblem {
 public:
  PoseProblem(const Geon& g, const std::vector<cv::Vec3d>& pts, double z, int n, int iz, int iyaw)
      : g_(g), pts_(pts), z_(z), n_(n), iz_(iz), iyaw_(iyaw), J_(n) {}

  // The points' signed distances to g posed by v.
  void residuals(const cv::Vec4d& v, std::vector<double>& r) const {
    const cv::Vec3d c(v[0], v[1], iz_ >= 0 ? v[iz_] : z_);
    const double a = iyaw_ >= 0 ? v[iyaw_] : 0, cs = std::cos(a), sn = std::sin(a);
    r.resize(pts_.size());
    for (size_t i = 0; i < pts_.size(); ++i) {
      const cv::Vec3d d = pts_[i] - c;
      r[i] = g_.distance({cs * d[0] + sn * d[1], -sn * d[0] + cs * d[1], d[2]});
    }
  }

  // The Huber-weighted normal equations H dx = b at v, whose residuals are
  // r, from forward-difference derivatives; residuals past cap count not.
  void normalEquations(const cv::Vec4d& v, const std::vector<double>& r, double cap, cv::Matx44d& H,
                       cv::Vec4d& b) {
    for (int k = 0; k < n_; ++k) {
      const double e = k == iyaw_ ? 1e-4 : 1e-5;
      cv::Vec4d w = v;
      w[k] += e;
      residuals(w, rk_);
      J_[k].resize(pts_.size());
      for (size_t i = 0; i < pts_.size(); ++i) J_[k][i] = (rk_[i] - r[i]) / e;
    }
    H = cv::Matx44d::eye();
    b = cv::Vec4d(0, 0, 0, 0);
    for (int i = 0; i < n_; ++i) H(i, i) = 0;
    for (size_t p = 0; p < pts_.size(); ++p) {
      const double e = std::abs(r[p]);
      if (e > cap) continue;
      const double w = e <= kHuber ? 1 : kHuber / e;
      for (int i = 0; i < n_; ++i) {
        b[i] -= w * J_[i][p] * r[p];
        for (int j = 0; j < n_; ++j) H(i, j) += w * J_[i][p] * J_[j][p];
      }
    }
  }

  // Levenberg-Marquardt with damping lambda: the first damped step that
  // lowers the cost `best` is taken (v, best, r and lambda follow it).
  // Whether it lowered the cost by more than 1e-6.
  bool step(const cv::Matx44d& H, const cv::Vec4d& b, double cap, cv::Vec4d& v, double& best,
            std::vector<double>& r, double& lambda) {
    bool moved = false;
    for (int tries = 0; tries < 6 && !moved; ++tries) {
      cv::Matx44d A = H;
      for (int i = 0; i < n_; ++i) A(i, i) = A(i, i) * (1 + lambda) + 1e-9;
      cv::Vec4d dx;
      cv::solve(A, b, dx, cv::DECOMP_CHOLESKY);
      residuals(v + dx, rt_);
      const double c = robustCost(rt_, cap);
      if (c < best) {
        moved = best - c > 1e-6;
        v += dx;
        best = c;
        r.swap(rt_);
        lambda = std::max(lambda / 4, 1e-6);
        if (!moved) break;
      } else {
        lambda *= 8;
      }
    }
    return moved;
  }

 private:
  const Geon& g_;
  const std::vector<cv::Vec3d>& pts_;
  double z_;
  int n_, iz_, iyaw_;
  std::vector<double> rk_, rt_;
  std::vector<std::vector<double>> J_;
};

}  // namespace

Geon Geon::of(const PayloadSpec& p) {
  switch (p.shape) {
    case Shape::kBox:
    case Shape::kEllipsoid:
      return {p.shape, {p.size[0], p.size[1], p.size[2]}};
    case Shape::kCylinder:
      return {p.shape, {p.size[0], p.size[0], p.size[1]}};
    case Shape::kSphere:
      return {p.shape, {p.size[0], p.size[0], p.size[0]}};
  }
  return {};
}

bool Geon::hasYaw() const {
  return shape == Shape::kBox || (shape == Shape::kEllipsoid && half[0] != half[1]);
}

double Geon::distance(const cv::Vec3d& q) const {
  switch (shape) {
    case Shape::kBox:
      return boxDistance(q, half);
    case Shape::kCylinder:
      return cylinderDistance(q, half[0], half[2]);
    case Shape::kSphere:
      return cv::norm(q) - half[0];
    case Shape::kEllipsoid:
      return ellipsoidDistance(q, half);
  }
  return 0;
}

GeonFit fitGeon(const Geon& g, const std::vector<cv::Vec3d>& all, const GeonFit& start, bool fit_z,
                int max_points) {
  std::vector<cv::Vec3d> pts;
  const size_t step = std::max<size_t>(1, (all.size() + max_points - 1) / max_points);
  for (size_t i = 0; i < all.size(); i += step) pts.push_back(all[i]);
  GeonFit fit = start;
  fit.points = static_cast<int>(pts.size());
  if (pts.empty()) {
    fit.cost = kCaps[std::size(kCaps) - 1];
    return fit;
  }
  // Parameters: x, y, then z when fitted, then yaw when the geon has one.
  const bool yaw = g.hasYaw();
  const int n = 2 + (fit_z ? 1 : 0) + (yaw ? 1 : 0);
  const int iz = fit_z ? 2 : -1, iyaw = yaw ? n - 1 : -1;
  PoseProblem problem(g, pts, start.centre[2], n, iz, iyaw);
  double cap = kCaps[0];
  cv::Vec4d v(start.centre[0], start.centre[1], 0, 0);
  if (iz >= 0) v[iz] = start.centre[2];
  if (iyaw >= 0) v[iyaw] = start.yaw;
  std::vector<double> r;
  problem.residuals(v, r);
  double best = robustCost(r, cap), lambda = 1e-3;
  for (size_t it = 0, stage = 0; it < 40; ++it) {
    cv::Matx44d H;
    cv::Vec4d b;
    problem.normalEquations(v, r, cap, H, b);
    // Stalled: on to the next, tighter outlier cap, or done.
    if (!problem.step(H, b, cap, v, best, r, lambda)) {
      if (++stage == std::size(kCaps)) break;
      cap = kCaps[stage];
      best = robustCost(r, cap);
    }
  }
  fit.centre = {v[0], v[1], iz >= 0 ? v[iz] : start.centre[2]};
  fit.yaw = iyaw >= 0 ? v[iyaw] : 0;
  fit.cost = best;
  return fit;
}

}  // namespace pegaso::vision
