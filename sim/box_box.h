// A guard on MuJoCo's box-box collider. Beside the true contacts of two
// boxes resting face to face, MuJoCo 2.2.2's collider can return a phantom
// point as deep as a box is high (a stack of three 50 g boxes, measured: four
// corner points 0.1 mm deep and one 44 mm deep); the solver then throws the
// boxes apart in a step. No contact of two convex bodies can be deeper along
// its normal than their projections on that normal overlap: the guard wraps
// the collider and drops every point that is.
#pragma once

#include <mujoco/mujoco.h>

namespace pegaso::sim {

// Wraps mjCOLLISIONFUNC's box-box entry, once per process (before the first
// model is loaded: installMujocoHooks calls it).
void installBoxBoxGuard();
// How far the projections of geoms g1 and g2 (boxes) on the unit vector n
// overlap, from their poses in d (negative when they are apart along n).
mjtNum boxOverlapAlong(const mjModel* m, const mjData* d, int g1, int g2, const mjtNum n[3]);
// The collider the guard wraps (MuJoCo's own), for tests.
mjfCollision unguardedBoxBox();

}  // namespace pegaso::sim
