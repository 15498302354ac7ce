// The coloured points of the scene: every pixel of a payload colour or of
// the end effector, lifted to the world by its metric depth (median-filtered
// among the pixels of its colour, against sensor noise) and the camera's
// intrinsics, from every view at once; and their 3D clusters.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/camera.h"
#include "vision/color_classes.h"
#include "vision/scene.h"

namespace pegaso::vision {

struct CloudOptions {
  // Points at most this high above the pallet's surface are the surface
  // (its slots, shadows of colour) and are dropped (m).
  double min_height = 0.0025;
  // Points farther than this outside the pallet's footprint, or higher than
  // max_height, are not in the workspace (m).
  double margin = 0.35;
  double max_height = 1.0;
};

struct CloudPoint {
  cv::Vec3f p;    // world position (m)
  uint8_t color;  // colour class (ColorClasses)
  uint8_t view;   // index of the view that saw it
  uint16_t u, v;  // its pixel there
};

struct Cloud {
  std::vector<CloudPoint> points;
  // Per view: the colour class of each pixel that made a point, else kNone.
  std::vector<cv::Mat> labels;
  std::vector<cv::Vec3d> origins;  // per view: its camera's optical centre
};

// The points of every view (views in order; their depth must be CV_32F).
Cloud buildCloud(const std::vector<View>& views, const ColorClasses& classes, const SceneSpec& spec,
                 const CloudOptions& options = {});

// The clusters of the points of colour `color`: connected through voxels of
// `voxel` metres (26-neighbourhood), largest first, as point indices.
std::vector<std::vector<int>> clusterPoints(const Cloud& cloud, uint8_t color, double voxel);

}  // namespace pegaso::vision
