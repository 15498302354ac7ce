#include "vision/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pegaso::vision {
namespace {

// A camera 1 m above the origin looking straight down, image right along +x.
CameraModel downward() {
  CameraModel c;
  c.width = 64;
  c.height = 48;
  c.fx = c.fy = 50;
  c.cx = 32;
  c.cy = 24;
  c.rotation = cv::Matx33d(1, 0, 0, 0, -1, 0, 0, 0, -1);
  c.position = {0, 0, 1};
  return c;
}

TEST(Camera, APixelLiftedByItsDepthProjectsBackOntoItself) {
  const CameraModel c = downward();
  for (double u : {0.0, 10.0, 31.5, 63.0})
    for (double v : {0.0, 23.0, 47.0}) {
      const cv::Vec3d w = c.pixelToWorld(u, v, 0.8);
      const cv::Point2d q = c.project(w);
      EXPECT_NEAR(q.x, u, 1e-9);
      EXPECT_NEAR(q.y, v, 1e-9);
      EXPECT_NEAR(c.worldToCamera(w)[2], 0.8, 1e-12);
    }
}

TEST(Camera, TheCentrePixelLooksAlongTheOpticalAxis) {
  const CameraModel c = downward();
  // The centre of the image lies between pixels 31 and 32: pixel centres at +0.5.
  const cv::Vec3d w = c.pixelToWorld(31.5, 23.5, 0.6);
  EXPECT_NEAR(w[0], 0, 1e-12);
  EXPECT_NEAR(w[1], 0, 1e-12);
  EXPECT_NEAR(w[2], 0.4, 1e-12);
  // Image right is world +x, image down is world -y.
  EXPECT_GT(c.pixelToWorld(40, 23.5, 0.6)[0], 0);
  EXPECT_LT(c.pixelToWorld(31.5, 40, 0.6)[1], 0);
}

TEST(Camera, SeeTellsSurfaceHiddenAndSeenThrough) {
  View v;
  v.camera = downward();
  v.depth = cv::Mat(48, 64, CV_32F, cv::Scalar(1.0f));  // the floor z = 0
  v.depth.at<float>(24, 32) = 0.5f;                     // something at z = 0.5 there
  EXPECT_EQ(see(v, {0.05, 0.05, 0}, 0.004), Seen::kSurface);
  EXPECT_EQ(see(v, {0.05, 0.05, 0.3}, 0.004), Seen::kThrough);
  const cv::Vec3d under = v.camera.pixelToWorld(32, 24, 0.8);
  EXPECT_EQ(see(v, under, 0.004), Seen::kHidden);
  EXPECT_EQ(see(v, {5, 0, 0}, 0.004), Seen::kOut);
  EXPECT_EQ(see(v, {0, 0, 2}, 0.004), Seen::kOut);
}

}  // namespace
}  // namespace pegaso::vision
