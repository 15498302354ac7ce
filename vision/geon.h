// Geons as vision fits them: a shape and its half-extents, its signed
// distance, and the pose that best explains a set of surface points.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "reasoning/scenario.h"

namespace pegaso::vision {

// A payload's geometry, upright: half-extents along x, y, z of its own
// frame (box a b c; cylinder r r h; sphere r r r; ellipsoid a b c).
struct Geon {
  Shape shape = Shape::kBox;
  cv::Vec3d half{0, 0, 0};
  bool operator==(const Geon&) const = default;

  static Geon of(const PayloadSpec& p);
  double height() const { return 2 * half[2]; }
  // Whether turning it about the vertical changes it (box, ellipsoid with a != b).
  bool hasYaw() const;
  // Signed distance of a point in the geon's frame to its surface.
  double distance(const cv::Vec3d& local) const;
};

// A pose of a geon (centre, turn about the vertical) and how well the
// points lie on its surface.
struct GeonFit {
  cv::Vec3d centre{0, 0, 0};
  double yaw = 0;
  double cost = 0;  // mean robust distance of the points to the surface (m)
  int points = 0;
};

// Fits the pose of `g` to surface points by Levenberg-Marquardt on their
// signed distances (Huber-weighted), from `start`; with `fit_z` false the
// centre's height stays start.centre[2]. At most `max_points` points are
// used (evenly spread).
GeonFit fitGeon(const Geon& g, const std::vector<cv::Vec3d>& points, const GeonFit& start,
                bool fit_z, int max_points = 150);

}  // namespace pegaso::vision
