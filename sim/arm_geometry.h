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

}  // namespace pegaso::sim
