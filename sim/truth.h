// The true state, read from physics: On from body poses and contacts,
// Holding from the grasp welds, EEAt from the tool tip's position. Nothing
// here looks at the scenario's initial state.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "reasoning/domain.h"
#include "reasoning/state.h"
#include "sim/arm_geometry.h"
#include "sim/layout.h"

namespace pegaso::sim {

// EEAt(y), the rule (with ee the position of site `ee`, the tool tip):
// - l0: ee within kHomeRadius of the tip's position in the home pose;
// - a payload x (holding nothing): ee within kAtRadius horizontally of x's
//   centre, and ee.z - top(x) in [-kAtBelow, kAtAbove]; when several
//   payloads qualify, the one whose top is nearest below the ee (the top of
//   a tower, not the payloads under it);
// - a landmark l (holding nothing, no payload qualifies): ee within
//   kAtRadius horizontally of l's centre and ee.z - (pallet top) in
//   [-kAtBelow, kAtAbove];
// - holding x: EEAt(x) when x's lowest point is in [-kAtBelow, kAtAbove]
//   above the highest surface under x's centre (the pallet, or the top of a
//   payload within kAtRadius), i.e. x is where it was just lifted from or
//   is about to be put down; lost otherwise;
// - lost otherwise.
// The pre-grasp pose of a place (the ee at kApproachClearance above its top)
// is inside its band, so goTo(y) ends at y by this rule.
constexpr double kAtRadius = 0.03;
constexpr double kAtBelow = 0.015;
constexpr double kAtAbove = 0.10;
constexpr double kApproachClearance = 0.05;
constexpr double kHomeRadius = 0.05;

// A rectangle of the pallet plane: centre and half-extents (m).
struct Region {
  double x = 0, y = 0, hx = 0, hy = 0;
  bool contains(double px, double py) const {
    return px >= x - hx && px <= x + hx && py >= y - hy && py <= y + hy;
  }
};

// A payload's pose as far as the rules care: its centre and the heights of
// its highest and lowest points.
struct PayloadExtent {
  Vec3 centre{0, 0, 0};
  double top = 0, bottom = 0;
};

// The fixed places: the pallet, its landmarks (Domain order), the home tip.
struct Places {
  Region pallet;
  double pallet_top = 0;
  std::vector<Region> landmarks;
  Vec3 home_ee{0, 0, 0};
};

// The EEAt rule above, on plain geometry. `holding` is a payload or
// State::kNone; `payloads` in Domain order.
PlaceId eeAt(const Domain& d, const Places& places, const std::vector<PayloadExtent>& payloads,
             const Vec3& ee, int holding);

// Ids of the model's named parts (sim/mjcf.h), found once per model.
struct ModelIndex {
  std::vector<int> payload_body, payload_geom, grasp_eq;  // Domain order
  std::vector<int> geom_payload;                          // per geom: payload or -1
  int pallet_geom = -1, floor_geom = -1, ee_site = -1, gripper_body = -1;
  std::array<int, kArmJoints> arm_qpos{}, arm_dof{}, arm_actuator{};
  Places places;  // home_ee is left for the caller (it needs forward kinematics)
};

// Throws std::logic_error naming what is missing when `m` is not a pegaso
// world for the domain.
ModelIndex indexModel(const mjModel* m, const Domain& d);

// Highest and lowest points of payload x's geom in the current poses.
PayloadExtent payloadExtent(const mjModel* m, const mjData* data, const ModelIndex& ix, int x);

// The true state of `data`, whose derived quantities (poses, contacts) must
// be current (mj_forward). On(x, y): x touches y below it through a contact
// whose normal is within 60 degrees of vertical; x touching the pallet is
// on the landmark whose slot holds x's centre, else on ground. A payload
// touching nothing below, or whose support is itself off every tower, is on
// ground; when two payloads claim one support, the one nearer its centre
// keeps it and the other is on ground. Holding(x): the weld grasp_<x> is
// active.
State readState(const mjModel* m, const mjData* data, const ModelIndex& ix, const Domain& d);

}  // namespace pegaso::sim
