// A rendered frame as plain data, for vision and for writing images. No
// MuJoCo or OpenGL types: whoever receives a Frame needs none of them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pegaso::sim {

// A pinhole camera. Its frame follows OpenCV's convention: x to the image's
// right, y down the image, z forward along the optical axis. A point at
// (X, Y, Z) in that frame (Z > 0) is seen at the continuous pixel
// coordinates u = cx + fx X / Z (to the right), v = cy + fy Y / Z (down);
// pixel (col, row) covers [col, col + 1) x [row, row + 1), its centre at
// (col + 0.5, row + 0.5). No distortion.
struct CameraModel {
  std::string name;
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  // World-from-camera: p_world = rotation * p_camera + position, rotation
  // row-major; its columns are the camera's x, y, z axes in the world frame
  // (world: arm base at the origin, z up, pallet surface at z = 0).
  std::array<double, 3> position{0, 0, 0};
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};

  // A world point in the camera frame.
  std::array<double, 3> toCamera(const std::array<double, 3>& world) const;
  // A world point's (u, v, Z): its pixel coordinates and its depth.
  std::array<double, 3> project(const std::array<double, 3>& world) const;
  // The world point at continuous pixel coordinates (u, v) and depth Z
  // (the inverse of project; a pixel's centre is (col + 0.5, row + 0.5)).
  std::array<double, 3> unproject(double u, double v, double depth) const;
};

// One image: RGB and metric depth, rows from the top of the image down.
struct Frame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // 3 bytes a pixel, R G B; pixel (c, r) at 3 (r width + c)
  // Depth Z of the surface seen at each pixel (metres along the optical
  // axis, not along the ray); +infinity where nothing is. Empty for a frame
  // rendered without depth (sim/renderer.h).
  std::vector<float> depth;
  CameraModel camera;

  const uint8_t* rgbAt(int col, int row) const { return &rgb[3 * (row * width + col)]; }
  float depthAt(int col, int row) const { return depth[row * width + col]; }
};

}  // namespace pegaso::sim
