// Scenarios built in code for the sim tests, and a tool-down inverse
// kinematics (damped least squares on MuJoCo's Jacobians) to put the arm's
// tip where a test needs it.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/scenario/scenario_file.h"
#include "sim/arm_geometry.h"

namespace pegaso::sim::testing {

inline PayloadSpec payload(std::string name, Shape shape, std::array<double, 3> size, Rgb color) {
  PayloadSpec p;
  p.name = std::move(name);
  p.shape = shape;
  p.size = size;
  p.color = color;
  p.mass = 0.2;
  return p;
}

// Every shape: a tower of four on l1 (box, cylinder, box, cylinder), two on
// l2 (cylinder, flat ellipsoid), a sphere and a box on ground, l3 free.
inline ScenarioFile mixedScenario() {
  ScenarioFile s;
  s.name = "mixed";
  s.file = "mixed.yaml";
  s.seed = 3;
  s.landmarks = {{"l1", {0.40, -0.20}, {0.04, 0.04}},
                 {"l2", {0.40, 0.05}, {0.04, 0.04}},
                 {"l3", {0.65, 0.0}, {0.04, 0.04}}};
  const double h = 0.025;
  s.payloads = {payload("p1", Shape::kBox, {h, h, h}, {1, 0, 0}),
                payload("p2", Shape::kCylinder, {h, h, 0}, {0, 0, 1}),
                payload("p3", Shape::kBox, {h, h, h}, {0, 1, 0}),
                payload("p4", Shape::kCylinder, {h, h, 0}, {1, 1, 0}),
                payload("p5", Shape::kCylinder, {0.03, 0.02, 0}, {0, 1, 1}),
                payload("p6", Shape::kEllipsoid, {0.03, 0.025, 0.015}, {1, 0, 1}),
                payload("p7", Shape::kSphere, {0.025, 0, 0}, {1, 0.5, 0}),
                payload("p8", Shape::kBox, {0.02, 0.03, 0.02}, {1, 1, 1})};
  s.initial_towers = {{"l1", {"p1", "p2", "p3", "p4"}}, {"l2", {"p5", "p6"}}};
  s.initial_ground = {"p7", "p8"};
  return s;
}

// Landmarks only: nothing for the arm to touch but the pallet.
inline ScenarioFile emptyScenario() {
  ScenarioFile s;
  s.name = "empty";
  s.landmarks = {{"l1", {0.45, 0.0}, {0.04, 0.04}}};
  return s;
}

// One box on l1, one landmark free.
inline ScenarioFile singleScenario() {
  ScenarioFile s;
  s.name = "one";
  s.file = "one.yaml";
  s.landmarks = {{"l1", {0.45, -0.10}, {0.04, 0.04}}, {"l2", {0.45, 0.10}, {0.04, 0.04}}};
  s.payloads = {payload("p1", Shape::kBox, {0.025, 0.025, 0.025}, {1, 0, 0})};
  s.initial_towers = {{"l1", {"p1"}}};
  return s;
}

// An elbow-up guess for the tool tip at `target`, pointing down, from the
// arm's planar geometry (assets/arm.xml): shoulder at the origin, links
// 0.52 and 0.50 m, the forearm 0.10 m to the side, 0.15 m wrist to tip.
inline std::array<double, kArmJoints> elbowUpGuess(const Eigen::Vector3d& target) {
  const double l1 = 0.52, l2 = 0.50, side = 0.10, tool = 0.15;
  const double r = std::max(std::hypot(target.x(), target.y()), side + 1e-3);
  const double planar = std::sqrt(r * r - side * side), zw = target.z() + tool;
  const double reach = std::clamp(std::hypot(planar, zw), std::abs(l1 - l2) + 1e-3, l1 + l2 - 1e-3);
  const double elbow = M_PI - std::acos((l1 * l1 + l2 * l2 - reach * reach) / (2 * l1 * l2));
  const double shoulder =
      std::atan2(planar, zw) - std::acos((l1 * l1 + reach * reach - l2 * l2) / (2 * l1 * reach));
  const double yaw = std::atan2(target.y(), target.x()) - std::atan2(side, planar);
  return {yaw, shoulder, 0, elbow, 0, M_PI - shoulder - elbow, 0};
}

// Whether any arm geom of `m` touches the pallet or the floor in data `d`
// (contacts current).
inline bool armTouchesStaticWorld(const mjModel* m, const mjData* d) {
  const int pallet = mj_name2id(m, mjOBJ_GEOM, "pallet"),
            floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  const int base = mj_name2id(m, mjOBJ_BODY, "link1"), tip = mj_name2id(m, mjOBJ_BODY, "gripper");
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    for (auto [arm, other] : {std::pair{g1, g2}, std::pair{g2, g1}}) {
      const int b = m->geom_bodyid[arm];
      if (b >= base && b <= tip && (other == pallet || other == floor)) return true;
    }
  }
  return false;
}

// Joint angles that put site `ee` of `m` at `target` with the tool pointing
// down, within the joint limits and with no arm geom touching the pallet or
// the floor; from the elbow-up guess, then `seed`, then perturbations of
// both. nullopt when none converges to 0.1 mm and 1 mrad.
inline std::optional<std::array<double, kArmJoints>> toolDownIk(
    const mjModel* m, const Eigen::Vector3d& target, const std::array<double, kArmJoints>& seed) {
  std::unique_ptr<mjData, void (*)(mjData*)> scratch(mj_makeData(m), mj_deleteData);
  mjData* d = scratch.get();
  const int site = mj_name2id(m, mjOBJ_SITE, "ee");
  std::vector<double> jp(3 * m->nv), jr(3 * m->nv);
  const std::array<double, kArmJoints> starts[] = {elbowUpGuess(target), seed};
  for (int restart = 0; restart < 8; ++restart) {
    Eigen::Matrix<double, kArmJoints, 1> q =
        Eigen::Map<const Eigen::Matrix<double, kArmJoints, 1>>(starts[restart % 2].data());
    if (restart >= 2) q[3] += 0.25 * (restart / 2) * (restart % 4 < 2 ? 1 : -1);
    for (int it = 0; it < 400; ++it) {
      for (int i = 0; i < kArmJoints; ++i) d->qpos[i] = q[i];
      mj_kinematics(m, d);
      mj_comPos(m, d);
      Eigen::Vector3d x(d->site_xpos + 3 * site);
      Eigen::Vector3d z(d->site_xmat[9 * site + 2], d->site_xmat[9 * site + 5],
                        d->site_xmat[9 * site + 8]);
      Eigen::Matrix<double, 6, 1> e;
      e << target - x, z.cross(Eigen::Vector3d(0, 0, -1));
      if (e.head<3>().norm() < 1e-4 && e.tail<3>().norm() < 1e-3) {
        mj_fwdPosition(m, d);
        if (armTouchesStaticWorld(m, d)) break;
        std::array<double, kArmJoints> out;
        for (int i = 0; i < kArmJoints; ++i) out[i] = q[i];
        return out;
      }
      mj_jacSite(m, d, jp.data(), jr.data(), site);
      Eigen::Matrix<double, 6, kArmJoints> J;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < kArmJoints; ++c) {
          J(r, c) = jp[r * m->nv + c];
          J(3 + r, c) = jr[r * m->nv + c];
        }
      Eigen::Matrix<double, 6, 6> A = J * J.transpose();
      A.diagonal().array() += 0.05 * 0.05;
      q += J.transpose() * A.ldlt().solve(e);
      for (int i = 0; i < kArmJoints; ++i)
        q[i] = std::clamp(q[i], m->jnt_range[2 * i] * 0.99, m->jnt_range[2 * i + 1] * 0.99);
    }
  }
  return std::nullopt;
}

}  // namespace pegaso::sim::testing
