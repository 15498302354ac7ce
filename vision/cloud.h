// The coloured points of the scene: every pixel of a payload colour or of
// the end effector (classified in the colour image denoised), lifted to the
// world by its metric depth (median-filtered among the pixels of its colour,
// against sensor noise) and the camera's intrinsics, from every view at
// once; and their 3D clusters.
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

// The colour image as the classes read it (CV_8UC3): under heavy noise,
// its 3x3 median per channel, so that a pixel's class comes from its
// neighbourhood rather than its own noisy value; else the image itself.
// The noise's sigma is estimated as for the depth, from the median change
// the filter makes, scaled as for Gaussian noise (about 0.85 of the true
// sigma); heavy is from 12 levels of 255, half the colour classes'
// tolerance. Below that the filter, which rounds corners and thins the end
// effector, costs more than it saves, and a noiseless image is left bit for
// bit (docs/results.md, "Colour noise").
cv::Mat denoiseColor(const cv::Mat& bgr);

// The points of every view (views in order; their depth must be CV_32F).
Cloud buildCloud(const std::vector<View>& views, const ColorClasses& classes, const SceneSpec& spec,
                 const CloudOptions& options = {});

// The clusters of the points of colour `color`: connected through voxels of
// `voxel` metres (26-neighbourhood), largest first, as point indices.
std::vector<std::vector<int>> clusterPoints(const Cloud& cloud, uint8_t color, double voxel);

}  // namespace pegaso::vision
