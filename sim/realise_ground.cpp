#include "sim/realise_ground.h"

#include <algorithm>
#include <cmath>

#include "reasoning/injector.h"
#include "sim/arm_geometry.h"

namespace pegaso::sim {

namespace {

const mjtNum* geomSize(const World& w, int x) {
  return w.model()->geom_size + 3 * w.index().payload_geom[x];
}

}  // namespace

double restingHalfHeight(const World& w, int x) {
  const mjtNum* s = geomSize(w, x);
  switch (w.model()->geom_type[w.index().payload_geom[x]]) {
    case mjGEOM_CYLINDER:
      return s[1];
    case mjGEOM_SPHERE:
      return s[0];
    default:  // box, ellipsoid
      return s[2];
  }
}

double footprintRadius(const PayloadSpec& p) {
  return p.shape == Shape::kCylinder || p.shape == Shape::kSphere
             ? p.size[0]
             : std::hypot(p.size[0], p.size[1]);
}

double footprintRadius(const World& w, int x) {
  const mjtNum* s = geomSize(w, x);
  switch (w.model()->geom_type[w.index().payload_geom[x]]) {
    case mjGEOM_CYLINDER:
    case mjGEOM_SPHERE:
      return s[0];
    default:
      return std::hypot(s[0], s[1]);
  }
}

std::vector<Disc> payloadFootprints(const World& w, int except) {
  std::vector<Disc> out;
  for (int x = 0; x < w.domain().numPayloads(); ++x) {
    if (x == except || x == w.held()) continue;
    PayloadExtent e = w.payloadExtent(x);
    out.push_back(
        {e.centre[0], e.centre[1], footprintRadius(w, x), e.top - w.index().places.pallet_top});
  }
  return out;
}

bool isFreeGround(const Places& places, double radius, const std::vector<Disc>& taken, double x,
                  double y) {
  const Region& p = places.pallet;
  const double margin = radius + kGroundClearance;
  if (std::abs(x - p.x) >= p.hx - margin || std::abs(y - p.y) >= p.hy - margin) return false;
  const double reach = std::hypot(x, y);
  if (reach < kArmMinReach + 0.05 || reach > kArmMaxReach - 0.05) return false;
  const double grasped = std::max(radius, kToolRadius);
  // Clear of every slot: the disc's distance to the slot's rectangle.
  const bool off_slots =
      std::all_of(places.landmarks.begin(), places.landmarks.end(), [&](const Region& l) {
        const double dx = std::max(std::abs(x - l.x) - l.hx, 0.0);
        const double dy = std::max(std::abs(y - l.y) - l.hy, 0.0);
        return std::hypot(dx, dy) > grasped + kGraspRoom;
      });
  // Apart enough for a gripper on either of the two, and out of the shadow
  // of every tower standing nearer the base (sim::shadowHeight).
  return off_slots && std::all_of(taken.begin(), taken.end(), [&](const Disc& d) {
           const double apart = std::max(grasped + d.r, radius + std::max(d.r, kToolRadius));
           return std::hypot(x - d.x, y - d.y) > apart + kGraspRoom &&
                  shadowOver(d.x, d.y, x, y) >= d.top;
         });
}

std::optional<std::array<double, 2>> freeGroundSpot(const Places& places, double radius,
                                                    const std::vector<Disc>& taken,
                                                    std::mt19937_64& rng) {
  const Region& p = places.pallet;
  const double margin = radius + kGroundClearance;
  const double lo_x = p.x - p.hx + margin, hi_x = p.x + p.hx - margin;
  const double lo_y = p.y - p.hy + margin, hi_y = p.y + p.hy - margin;
  if (lo_x >= hi_x || lo_y >= hi_y) return std::nullopt;
  for (int draw = 0; draw < 20000; ++draw) {
    const double x = lo_x + uniform01(rng) * (hi_x - lo_x);
    const double y = lo_y + uniform01(rng) * (hi_y - lo_y);
    if (isFreeGround(places, radius, taken, x, y)) return std::array<double, 2>{x, y};
  }
  return std::nullopt;
}

void teleportPayload(World& w, int x, const Vec3& centre, double yaw) {
  w.wakeAll();
  const mjModel* m = w.model();
  mjData* d = w.data();
  const int joint = m->body_jntadr[w.index().payload_body[x]];
  mjtNum* q = d->qpos + m->jnt_qposadr[joint];
  q[0] = centre[0], q[1] = centre[1], q[2] = centre[2];
  q[3] = std::cos(yaw / 2), q[4] = 0, q[5] = 0, q[6] = std::sin(yaw / 2);
  std::fill_n(d->qvel + m->jnt_dofadr[joint], 6, 0.0);
}

}  // namespace pegaso::sim
