#include "vision/camera.h"

#include <cmath>

namespace pegaso::vision {

cv::Vec3d CameraModel::pixelToWorld(double u, double v, double z) const {
  cv::Vec3d c((u + 0.5 - cx) / fx * z, (v + 0.5 - cy) / fy * z, z);
  return rotation * c + position;
}

cv::Vec3d CameraModel::worldToCamera(const cv::Vec3d& w) const {
  return rotation.t() * (w - position);
}

cv::Point2d CameraModel::project(const cv::Vec3d& w) const {
  cv::Vec3d c = worldToCamera(w);
  return {fx * c[0] / c[2] + cx - 0.5, fy * c[1] / c[2] + cy - 0.5};
}

Seen see(const View& view, const cv::Vec3d& world, double tol) {
  const cv::Vec3d c = view.camera.worldToCamera(world);
  if (c[2] <= 0) return Seen::kOut;
  const cv::Point2d px = view.camera.project(world);
  const int u = static_cast<int>(std::lround(px.x)), r = static_cast<int>(std::lround(px.y));
  if (u < 0 || r < 0 || u >= view.depth.cols || r >= view.depth.rows) return Seen::kOut;
  const float z = view.depth.at<float>(r, u);
  if (!std::isfinite(z) || z > c[2] + tol) return Seen::kThrough;
  return z < c[2] - tol ? Seen::kHidden : Seen::kSurface;
}

}  // namespace pegaso::vision
