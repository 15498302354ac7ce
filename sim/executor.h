// Executing arm motions in the world: the position actuators track a joint
// trajectory (plain data: times and waypoints), then the gripper engages
// (a weld) or releases.
#pragma once

#include <array>
#include <vector>

#include "sim/world.h"

namespace pegaso::sim {

enum class GripperAction { kKeep, kEngage, kRelease };

// One motion: arm joint waypoints (j1..j7) at increasing times (s, from 0),
// interpolated linearly; then what the gripper does (kEngage holds `payload`).
struct ArmMotion {
  std::vector<double> t;
  std::vector<std::vector<double>> q;
  GripperAction after = GripperAction::kKeep;
  int payload = -1;
};

struct TrackingOptions {
  // The reference is updated every this many physics steps.
  int control_period = 2;
  // After the last waypoint, hold until every joint is this close (rad) and
  // this slow (rad/s), for at most max_hold seconds.
  double tolerance = 0.004;
  double velocity = 0.05;
  double max_hold = 0.5;
  // After a release, step this long so the payload comes down on its support (s).
  double release_time = 0.06;
};

struct TrackingResult {
  int steps = 0;
  // The largest joint error (rad) when the hold ended, and along the motion
  // (against the reference at each control update).
  double final_error = 0;
  double largest_error = 0;
  bool converged = true;
};

// How fast the executor can drive each arm joint (j1..j7) and still follow
// its reference: the servo's force limit (assets/arm.xml) must cover the
// joint's damping at `velocity` (with a fifth in reserve) and its inertia
// at `acceleration` (with two fifths in reserve for the damping there).
// The inertia is bounded over a grid of the arm's configurations.
struct DriveLimits {
  std::array<double, kArmJoints> velocity{}, acceleration{};
};
DriveLimits driveLimits(const mjModel* m);

// Tracks m from the arm's current state (the motion should start there):
// ctrl = q_ref + (damping dq_ref + M ddq_ref) / kp, the feed-forward of
// assets/arm.xml with the arm's inertia M, so the arm stays within a few
// millimetres of its planned path (the planner's clearance,
// controller/planner/collision.h, is room for that).
TrackingResult track(World& w, const ArmMotion& m, const TrackingOptions& o = {});

// Steps with the arm holding its current target for `seconds`.
int hold(World& w, double seconds);

}  // namespace pegaso::sim
