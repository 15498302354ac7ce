// A pinhole camera with its pose in the world, and the RGB-D view it took.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace pegaso::vision {

// Intrinsics and world-from-camera pose, in OpenCV's convention: the camera
// looks along its +z axis, x to the right of the image, y down the image.
// Pixel (u, v) (column, row from the top) sees the ray through
// ((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1) in the camera frame.
struct CameraModel {
  int width = 0, height = 0;
  double fx = 1, fy = 1, cx = 0, cy = 0;
  cv::Matx33d rotation = cv::Matx33d::eye();  // columns: camera axes in world
  cv::Vec3d position{0, 0, 0};                // optical centre in world

  // The world point seen by pixel (u, v) at depth z (along the optical axis).
  cv::Vec3d pixelToWorld(double u, double v, double z) const;
  // The camera-frame point of a world point.
  cv::Vec3d worldToCamera(const cv::Vec3d& w) const;
  // The (sub)pixel of a world point in front of the camera, as (u, v) with
  // the convention above (pixel centres at +0.5).
  cv::Point2d project(const cv::Vec3d& w) const;
};

// One RGB-D image: colour (8-bit BGR, rows top-down), metric depth along the
// optical axis (CV_32F, metres; 0 or non-finite where nothing was seen) and
// the camera that took it.
struct View {
  std::string name;
  cv::Mat bgr;
  cv::Mat depth;
  CameraModel camera;
};

// What a view shows at a world point: nothing (out of the image or behind
// the camera), the point's own surface (within tol along the optical axis),
// something nearer that hides it, or a surface behind it (it is empty).
enum class Seen { kOut, kSurface, kHidden, kThrough };
Seen see(const View& view, const cv::Vec3d& world, double tol);

}  // namespace pegaso::vision
