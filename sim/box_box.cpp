#include "sim/box_box.h"

#include <cmath>
#include <mutex>

namespace pegaso::sim {
namespace {

// Depth a true contact may exceed the projections' overlap by (m): rounding
// only; a phantom is centimetres deep.
constexpr mjtNum kDepthTolerance = 1e-5;

mjfCollision original = nullptr;

// Half the extent of box g's projection on n.
mjtNum halfExtentAlong(const mjModel* m, const mjData* d, int g, const mjtNum n[3]) {
  const mjtNum* R = d->geom_xmat + 9 * g;  // row-major: column k is the box's axis k
  const mjtNum* size = m->geom_size + 3 * g;
  mjtNum h = 0;
  for (int k = 0; k < 3; ++k)
    h += size[k] * std::abs(n[0] * R[k] + n[1] * R[3 + k] + n[2] * R[6 + k]);
  return h;
}

int guarded(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  const int n = original(m, d, con, g1, g2, margin);
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    if (-con[i].dist > boxOverlapAlong(m, d, g1, g2, con[i].frame) + kDepthTolerance) continue;
    if (kept != i) con[kept] = con[i];
    ++kept;
  }
  return kept;
}

}  // namespace

mjtNum boxOverlapAlong(const mjModel* m, const mjData* d, int g1, int g2, const mjtNum n[3]) {
  const mjtNum* a = d->geom_xpos + 3 * g1;
  const mjtNum* b = d->geom_xpos + 3 * g2;
  const mjtNum apart = std::abs(n[0] * (b[0] - a[0]) + n[1] * (b[1] - a[1]) + n[2] * (b[2] - a[2]));
  return halfExtentAlong(m, d, g1, n) + halfExtentAlong(m, d, g2, n) - apart;
}

void installBoxBoxGuard() {
  static std::once_flag once;
  std::call_once(once, [] {
    original = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX];
    mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX] = guarded;
  });
}

mjfCollision unguardedBoxBox() {
  installBoxBoxGuard();
  return original;
}

}  // namespace pegaso::sim
