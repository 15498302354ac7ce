// Where the arm can reach: the loader rejects landmarks outside this ring
// (horizontal distance of a landmark's centre from the base axis, metres).
#pragma once

#include <array>

namespace pegaso::sim {

constexpr double kArmMinReach = 0.15;
constexpr double kArmMaxReach = 0.80;

// The arm of assets/arm.xml: joints j1..j7, one position actuator each
// (named like its joint), the tool-tip site `ee` on body `gripper`.
constexpr int kArmJoints = 7;
constexpr std::array<const char*, kArmJoints> kArmJointNames{"j1", "j2", "j3", "j4",
                                                             "j5", "j6", "j7"};

// The home pose l0 (radians, j1..j7): the tool points down, its tip about
// 0.54 m above the pallet near the base, clear of every tower and of the
// top camera's view of the pallet.
constexpr std::array<double, kArmJoints> kHomePose{0.0, -0.55, 0.0, 1.60, 0.0, 2.0916, 0.0};
// Where kHomePose puts the tool tip (m), to a millimetre: the side camera
// keeps it in view. A test checks it against the model's kinematics.
constexpr std::array<double, 3> kHomeTip{0.162, 0.100, 0.542};

// Height of the tool tip above the pallet surface the arm is built to reach
// (tool pointing down) over the whole ring: a tower of four 5 cm payloads,
// a fifth carried above it and an approach clearance.
constexpr double kArmReachHeight = 0.40;

// What the arm and its planner can do with payloads, each measured in
// physics by tests/bench/physics/arm_limits_test.cpp (every success
// probability 1); the loader refuses scenarios past them.
// The heaviest payload (kg): 5 cm boxes of 3.4 kg are carried to every
// landmark of a scenario spanning the reach, 3.6 kg land off a far slot.
constexpr double kMaxPayloadMass = 2.0;
// Half-sizes (m) grasp, stacking and placement work with, per shape
// (Shape order: box, cylinder, sphere, ellipsoid). Measured failures: a box
// of 1 mm, cylinders of 1 cm stacked, a sphere of 10 cm rolling off.
constexpr std::array<double, 4> kMinHalfSize{0.005, 0.02, 0.005, 0.005};
constexpr std::array<double, 4> kMaxHalfSize{0.1, 0.1, 0.08, 0.1};
// Neighbouring landmarks' centres are at least kLandmarkSpacing apart, plus
// twice what the widest payload's footprint half-extent exceeds 2.5 cm by:
// beside a tower of four 5 cm boxes a moveTo onto the bare neighbour plans
// from 14 cm on (13 cm: no path).
constexpr double kLandmarkSpacing = 0.15;
constexpr double kSpacingPayloadHalf = 0.025;
// The highest stack (pallet to the top of the payload put down, m) the arm
// places at the reach's near and far ends; in between, the straight line.
// Measured with 5 cm boxes: 0.20 m at 0.15 m (0.25 m fails), 0.35 m at
// 0.80 m (0.40 m fails).
constexpr double kMaxStackNear = 0.20;
constexpr double kMaxStackFar = 0.35;
inline constexpr double maxStackAt(double r) {
  const double t = (r - kArmMinReach) / (kArmMaxReach - kArmMinReach);
  return kMaxStackNear + (kMaxStackFar - kMaxStackNear) * (t < 0 ? 0 : t > 1 ? 1 : t);
}

}  // namespace pegaso::sim
