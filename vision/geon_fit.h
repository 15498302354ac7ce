// Fitting a geon of known size to the points of one object: its pose from
// several starts, and whether its top face is in view.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vision/geon.h"

namespace pegaso::vision {

// The best pose of g for the points, its centre at height centre_z, from
// several starts, until one fits well: the points' mean moved by `away`
// (the mean horizontal direction from the cameras to the points, which see
// the near side) times most of g's footprint radius; their mean; for a
// round geon, the centre of the circle through the points.
// With fit_z the height is fitted too, from centre_z.
GeonFit fitPose(const Geon& g, const std::vector<cv::Vec3d>& pts, const cv::Vec2d& away,
                double centre_z, bool fit_z = false);

// Whether most of the top face of g at pose f (top at height `top`) is
// covered by the points: nothing stands on it.
bool topFaceSeen(const Geon& g, const GeonFit& f, const std::vector<cv::Vec3d>& pts, double top);

}  // namespace pegaso::vision
