// Where the arm can reach: the loader rejects landmarks outside this ring
// (horizontal distance of a landmark's centre from the base axis, metres).
#pragma once

namespace pegaso::sim {

constexpr double kArmMinReach = 0.15;
constexpr double kArmMaxReach = 0.80;

}  // namespace pegaso::sim
