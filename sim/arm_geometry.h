// Where the arm can reach: the loader rejects landmarks outside this ring
// (horizontal distance of a landmark's centre from the base axis, metres).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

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

// The pallet keeps this far (m) from the base axis: the pedestal's radius.
// Its near edge straight in front at 0.08 m, the arm carries a payload to
// landmarks at 0.15 and 0.45 m; at 0.06 m the tool is lost from its first goTo.
constexpr double kPalletBaseClearance = 0.08;

// Height of the tool tip above the pallet surface the arm is built to reach
// (tool pointing down) over the whole ring: a tower of four 5 cm payloads,
// a fifth carried above it and an approach clearance.
constexpr double kArmReachHeight = 0.40;

// What the arm and its planner can do with payloads, each measured in
// physics by tests/bench/physics/arm_limits_test.cpp (every success
// probability 1); the loader refuses scenarios past them.
// The heaviest payload (kg): set on a tower of three 50 g payloads (boxes or
// cylinders) at six landmarks spanning the reach, every shape stands at
// 1.5 kg; at 2 kg a box or a cylinder crushes a tower of 50 g cylinders at
// 0.80 m. Alone, 5 cm boxes of 3.4 kg are carried to every landmark of a
// scenario spanning the reach, 3.6 kg land off a far slot.
constexpr double kMaxPayloadMass = 1.5;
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

// A tower between the base and a landmark far out blocks the arm's way to
// it when tall. kShadowHeight[k][i][j] is the tallest tower of 5 cm boxes
// measured to leave the arm its way to a bare landmark and back (put a box
// there, take it away) when the landmark is kShadowRadii[i] from the base
// and the tower stands kShadowAlong[j] nearer the base along the line to it
// and less than kShadowAside[k] aside: band 0 measured at 0 and 4 cm aside
// (at 8 cm the same or taller), band 1 at 12 cm, band 2 at 16 cm; infinity:
// the tallest tower the stack limit allows there did; 0: not even one box.
// Towers 20 and 24 cm aside, and towers behind the landmark, never blocked.
// Between and beyond the measured points shadowHeight takes the least of
// the nearest ones; towers nearer than 9 cm along and 12 cm aside are
// closer than kLandmarkSpacing allows, so band 0 starts at 10 cm.
constexpr std::array<double, 3> kShadowAside{0.12, 0.16, 0.20};
constexpr std::array<double, 4> kShadowRadii{0.45, 0.60, 0.70, 0.80};
constexpr std::array<double, 15> kShadowAlong{0.06, 0.10, 0.12, 0.14, 0.17, 0.20, 0.25, 0.30,
                                              0.35, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65};
constexpr double kNoShadow = std::numeric_limits<double>::infinity();
constexpr double kNo = kNoShadow;
constexpr std::array<std::array<std::array<double, 15>, 4>, 3> kShadowHeight{{
    // clang-format off
    {{{0.15, 0.15, 0.15, kNo,  kNo,  kNo,  kNo,  kNo,  kNo, kNo, kNo,  kNo,  kNo,  kNo,  kNo},
      {0.15, 0.15, 0.15, 0.15, 0.20, 0.20, kNo,  kNo,  kNo, kNo, 0.10, 0.10, 0.10, 0.10, 0.10},
      {0.15, 0.15, 0.15, 0.15, 0.20, 0.20, kNo,  kNo,  kNo, kNo, kNo,  0.15, 0.05, 0.05, 0.05},
      {0.15, 0.15, 0.15, 0.15, 0.15, 0.20, 0.20, 0.20, kNo, kNo, kNo,  kNo,  0.15, 0.05, 0.0}}},
    // 12 cm aside, measured up to 0.40 m along; beyond, band 0's figures.
    {{{kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo, kNo, kNo,  kNo,  kNo,  kNo,  kNo},
      {kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo, kNo, 0.10, 0.10, 0.10, 0.10, 0.10},
      {kNo,  0.20, 0.20, 0.20, 0.20, 0.20, kNo,  kNo,  kNo, kNo, kNo,  0.15, 0.05, 0.05, 0.05},
      {0.20, 0.20, 0.20, 0.20, 0.20, 0.20, 0.20, 0.20, kNo, kNo, kNo,  kNo,  0.15, 0.05, 0.0}}},
    // 16 cm aside, the same.
    {{{kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo, kNo, kNo,  kNo,  kNo,  kNo,  kNo},
      {kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo, kNo, 0.10, 0.10, 0.10, 0.10, 0.10},
      {kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo,  kNo, kNo, kNo,  0.15, 0.05, 0.05, 0.05},
      {kNo,  kNo,  kNo,  kNo,  kNo,  0.25, kNo,  kNo,  kNo, kNo, kNo,  kNo,  0.15, 0.05, 0.0}}},
    // clang-format on
}};
// The tallest tower (m) that may stand `along` metres nearer the base than a
// landmark `r` from it, on the line to it and `aside` metres off that line.
inline double shadowHeight(double r, double along, double aside) {
  auto bracket = [](const auto& grid, double v) {
    size_t hi = 0;
    while (hi + 1 < grid.size() && grid[hi] < v) ++hi;
    return std::pair<size_t, size_t>{hi > 0 && grid[hi] > v ? hi - 1 : hi, hi};
  };
  size_t k = 0;
  while (k < kShadowAside.size() && aside >= kShadowAside[k]) ++k;
  if (along <= 0 || k == kShadowAside.size() || r <= kShadowRadii[0]) return kNoShadow;
  const auto& t = kShadowHeight[k];
  const auto [i0, i1] = bracket(kShadowRadii, r);
  const auto [j0, j1] = bracket(kShadowAlong, along);
  return std::min({t[i0][j0], t[i0][j1], t[i1][j0], t[i1][j1]});
}

// How much nearer the base a tower at (tx, ty) stands than a spot at (x, y),
// along the line from the base to the spot (0 < |(x, y)|).
inline double nearerAlong(double tx, double ty, double x, double y) {
  return ((x - tx) * x + (y - ty) * y) / std::hypot(x, y);
}

// The tallest tower that may stand at (tx, ty) and leave the arm its way to
// a bare spot at (x, y): shadowHeight on the line from the base to the
// spot, `wider` taken off the distance aside (wider payloads block as
// towers of 5 cm boxes further aside would).
inline double shadowOver(double tx, double ty, double x, double y, double wider = 0) {
  const double aside = std::abs(tx * y - ty * x) / std::hypot(x, y);
  return shadowHeight(std::hypot(x, y), nearerAlong(tx, ty, x, y), std::max(0.0, aside - wider));
}

}  // namespace pegaso::sim
