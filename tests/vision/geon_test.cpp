#include "vision/geon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vision/geon_fit.h"

namespace pegaso::vision {
namespace {

const Geon kCube{Shape::kBox, {0.025, 0.025, 0.025}};
const Geon kCylinder{Shape::kCylinder, {0.025, 0.025, 0.025}};

TEST(Geon, DistanceIsZeroOnTheSurfaceNegativeInsidePositiveOutside) {
  EXPECT_NEAR(kCube.distance({0.025, 0.01, -0.02}), 0, 1e-12);
  EXPECT_NEAR(kCube.distance({0, 0, 0}), -0.025, 1e-12);
  EXPECT_NEAR(kCube.distance({0.035, 0, 0}), 0.01, 1e-12);
  EXPECT_NEAR(kCube.distance({0.028, 0.029, 0}), 0.005, 1e-12);  // off the edge
  EXPECT_NEAR(kCylinder.distance({0.025 * std::cos(1.0), 0.025 * std::sin(1.0), 0.01}), 0, 1e-12);
  EXPECT_NEAR(kCylinder.distance({0, 0, 0.03}), 0.005, 1e-12);
  const Geon ball{Shape::kSphere, {0.02, 0.02, 0.02}};
  EXPECT_NEAR(ball.distance({0, 0.03, 0}), 0.01, 1e-12);
  const Geon egg{Shape::kEllipsoid, {0.03, 0.02, 0.01}};
  EXPECT_NEAR(egg.distance({0.03, 0, 0}), 0, 1e-9);
  EXPECT_NEAR(egg.distance({0, 0, 0.01}), 0, 1e-9);
  EXPECT_LT(egg.distance({0, 0, 0}), 0);
  EXPECT_GT(egg.distance({0.02, 0.02, 0}), 0);
}

TEST(Geon, OfPayloadTakesMuJoCoHalfSizes) {
  PayloadSpec p;
  p.shape = Shape::kCylinder;
  p.size = {0.02, 0.03, 0};
  const Geon g = Geon::of(p);
  EXPECT_EQ(g.half, cv::Vec3d(0.02, 0.02, 0.03));
  EXPECT_DOUBLE_EQ(g.height(), 0.06);
  EXPECT_FALSE(g.hasYaw());
  EXPECT_TRUE(kCube.hasYaw());
}

// Points on the part of g's surface (at pose c, yaw) that faces `toward`.
std::vector<cv::Vec3d> visibleSurface(const Geon& g, const cv::Vec3d& c, double yaw,
                                      const cv::Vec3d& toward) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<cv::Vec3d> out;
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  while (out.size() < 600) {
    cv::Vec3d q(u(rng) * g.half[0] * 1.2, u(rng) * g.half[1] * 1.2, u(rng) * g.half[2] * 1.2);
    // Project onto the surface along the distance's gradient.
    for (int i = 0; i < 30; ++i) {
      const double d = g.distance(q), e = 1e-6;
      cv::Vec3d n((g.distance(q + cv::Vec3d(e, 0, 0)) - d) / e,
                  (g.distance(q + cv::Vec3d(0, e, 0)) - d) / e,
                  (g.distance(q + cv::Vec3d(0, 0, e)) - d) / e);
      q -= d * n / std::max(cv::norm(n), 1e-9);
    }
    const double d = g.distance(q), e = 1e-6;
    cv::Vec3d n((g.distance(q + cv::Vec3d(e, 0, 0)) - d) / e,
                (g.distance(q + cv::Vec3d(0, e, 0)) - d) / e,
                (g.distance(q + cv::Vec3d(0, 0, e)) - d) / e);
    cv::Vec3d nw(cs * n[0] - sn * n[1], sn * n[0] + cs * n[1], n[2]);
    if (std::abs(d) > 1e-7 || nw.dot(toward) <= 0.05) continue;
    out.push_back(c + cv::Vec3d(cs * q[0] - sn * q[1], sn * q[0] + cs * q[1], q[2]));
  }
  return out;
}

TEST(GeonFit, RecoversTheTurnedBoxFromItsVisibleHalf) {
  const cv::Vec3d centre(0.40, 0.10, 0.025), toward(0.5, -0.8, 0.6);
  const auto pts = visibleSurface(kCube, centre, 0.3, toward);
  const GeonFit f = fitPose(kCube, pts, {-0.5, 0.8}, centre[2]);
  EXPECT_NEAR(f.centre[0], centre[0], 5e-4);
  EXPECT_NEAR(f.centre[1], centre[1], 5e-4);
  EXPECT_NEAR(std::remainder(f.yaw - 0.3, CV_PI / 2), 0, 0.01);
  EXPECT_LT(f.cost, 2e-4);
}

TEST(GeonFit, TheRightGeonFitsFarBetterThanTheWrongOne) {
  const cv::Vec3d centre(0.60, -0.10, 0.025), toward(0.2, -0.9, 0.5);
  const auto cylinder_pts = visibleSurface(kCylinder, centre, 0, toward);
  const auto box_pts = visibleSurface(kCube, centre, 0.7, toward);
  const cv::Vec2d away(-0.2, 0.9);
  const GeonFit as_cylinder = fitPose(kCylinder, cylinder_pts, away, centre[2]);
  EXPECT_NEAR(as_cylinder.centre[0], centre[0], 5e-4);
  EXPECT_NEAR(as_cylinder.centre[1], centre[1], 5e-4);
  EXPECT_LT(as_cylinder.cost, 2e-4);
  EXPECT_GT(fitPose(kCube, cylinder_pts, away, centre[2]).cost, 5 * as_cylinder.cost + 5e-4);
  EXPECT_GT(fitPose(kCylinder, box_pts, away, centre[2]).cost,
            5 * fitPose(kCube, box_pts, away, centre[2]).cost + 5e-4);
}

TEST(GeonFit, FittingHeightFindsAHangingSphere) {
  const Geon ball{Shape::kSphere, {0.025, 0.025, 0.025}};
  const cv::Vec3d centre(0.5, 0.0, 0.2);
  const auto pts = visibleSurface(ball, centre, 0, {0.3, -0.7, 0.6});
  const GeonFit f = fitPose(ball, pts, {-0.3, 0.7}, centre[2] + 0.01, true);
  EXPECT_NEAR(f.centre[2], centre[2], 5e-4);
  EXPECT_NEAR(f.centre[0], centre[0], 5e-4);
}

TEST(GeonFit, TopFaceSeenOnlyWhenItsTopIsCovered) {
  const cv::Vec3d centre(0.4, 0, 0.025);
  GeonFit pose;
  pose.centre = centre;
  auto top = visibleSurface(kCube, centre, 0, {0, 0, 1});
  EXPECT_TRUE(topFaceSeen(kCube, pose, top, 0.05));
  auto side = visibleSurface(kCube, centre, 0, {0, -1, 0});
  EXPECT_FALSE(topFaceSeen(kCube, pose, side, 0.05));
}

}  // namespace
}  // namespace pegaso::vision
