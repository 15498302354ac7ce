#include "sim/camera_fit.h"

#include <cmath>

namespace pegaso::sim {
namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
  double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

}  // namespace

CameraPose fitCamera(const Vec3& target, const Vec3& dir, double fovy, double aspect,
                     const std::vector<Vec3>& points) {
  const Vec3 back = unit(dir);
  Vec3 right = cross({0, 0, 1}, back);
  right = dot(right, right) < 1e-12 ? Vec3{1, 0, 0} : unit(right);
  const Vec3 up = cross(back, right);
  const double ty = 0.9 * std::tan(fovy / 2), tx = ty * aspect;
  auto fits = [&](const Vec3& c) {
    for (const Vec3& p : points) {
      Vec3 v = sub(p, c);
      double depth = -dot(v, back);
      if (depth <= 0.05 || std::abs(dot(v, right)) > tx * depth ||
          std::abs(dot(v, up)) > ty * depth)
        return false;
    }
    return true;
  };
  Vec3 pos = target;
  for (double d = 0.3; d < 20; d *= 1.01) {
    pos = {target[0] + d * back[0], target[1] + d * back[1], target[2] + d * back[2]};
    if (fits(pos)) break;
  }
  return {pos, right, up};
}

}  // namespace pegaso::sim
