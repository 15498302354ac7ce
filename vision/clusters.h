// Same-colour clusters of the scene's points: each one payload, or several
// of one colour stacked; the pieces of one object that an occluder cut
// apart are joined again.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vision/camera.h"
#include "vision/cloud.h"

namespace pegaso::vision {

struct Cluster {
  int color = 0;
  std::vector<int> ids;       // cloud points
  double zlo = 0, zhi = 0;    // lowest and highest point (a few points in)
  cv::Vec2d mean{0, 0};       // mean of the points' footprint
  double radius = 0;          // of the footprint around the mean
  cv::Vec4d box{0, 0, 0, 0};  // footprint bounds: x0, y0, x1, y1
};

Cluster describeCluster(const Cloud& cloud, int color, std::vector<int> ids);

// The clusters of every payload colour with at least `min_points` points
// (voxel: the clustering's, m). Two clusters of one colour in one column
// (together no wider than `width[colour]`, the widest footprint of that
// colour's payloads) are joined when nothing of another colour lies between
// them and no view sees through the gap: they are one object (or stack),
// partly hidden.
std::vector<Cluster> columnClusters(const Cloud& cloud, const std::vector<View>& views,
                                    const std::vector<double>& width, double voxel, int min_points);

// The mean horizontal direction from the cameras to the points (length <= 1).
cv::Vec2d awayFromCameras(const Cloud& cloud, const std::vector<int>& ids);

}  // namespace pegaso::vision
