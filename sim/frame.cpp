#include "sim/frame.h"

namespace pegaso::sim {

std::array<double, 3> CameraModel::toCamera(const std::array<double, 3>& world) const {
  const double d[3] = {world[0] - position[0], world[1] - position[1], world[2] - position[2]};
  std::array<double, 3> c;
  for (int i = 0; i < 3; ++i)
    c[i] = rotation[i] * d[0] + rotation[3 + i] * d[1] + rotation[6 + i] * d[2];
  return c;
}

std::array<double, 3> CameraModel::project(const std::array<double, 3>& world) const {
  auto c = toCamera(world);
  return {cx + fx * c[0] / c[2], cy + fy * c[1] / c[2], c[2]};
}

std::array<double, 3> CameraModel::unproject(double u, double v, double depth) const {
  const double c[3] = {(u - cx) / fx * depth, (v - cy) / fy * depth, depth};
  std::array<double, 3> w;
  for (int i = 0; i < 3; ++i)
    w[i] = position[i] + rotation[3 * i] * c[0] + rotation[3 * i + 1] * c[1] +
           rotation[3 * i + 2] * c[2];
  return w;
}

}  // namespace pegaso::sim
