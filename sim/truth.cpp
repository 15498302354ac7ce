#include "sim/truth.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/mjcf.h"

namespace pegaso::sim {
namespace {

double horizontal(const Vec3& a, double x, double y) { return std::hypot(a[0] - x, a[1] - y); }

int require(const mjModel* m, int type, const std::string& name) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("model has no '" + name + "'");
  return id;
}

// Vertical half-extent of a geom of `type` and half-sizes `s` rotated by
// `r` (row-major world-from-geom).
double verticalExtent(int type, const mjtNum* s, const mjtNum* r) {
  const double zx = r[6], zy = r[7], zz = r[8];  // world z in the geom's frame
  switch (type) {
    case mjGEOM_BOX:
      return std::abs(zx) * s[0] + std::abs(zy) * s[1] + std::abs(zz) * s[2];
    case mjGEOM_CYLINDER:
      return std::abs(zz) * s[1] + s[0] * std::sqrt(std::max(0.0, 1 - zz * zz));
    case mjGEOM_CAPSULE:
      return std::abs(zz) * s[1] + s[0];
    case mjGEOM_ELLIPSOID:
      return std::sqrt(zx * zx * s[0] * s[0] + zy * zy * s[1] * s[1] + zz * zz * s[2] * s[2]);
    default:
      return s[0];
  }
}

constexpr int kNoSupport = -1;
constexpr int kPalletSupport = -2;

// Direct supports from contacts, by payload: a payload index, kPalletSupport
// or kNoSupport. The pallet beats a payload (a payload that touches the
// pallet has fallen off whatever it leaned on).
std::vector<int> contactSupports(const mjData* data, const ModelIndex& ix,
                                 const std::vector<PayloadExtent>& ext, int held) {
  std::vector<int> support(ext.size(), kNoSupport);
  for (int c = 0; c < data->ncon; ++c) {
    const mjContact& con = data->contact[c];
    if (std::abs(con.frame[2]) < 0.5) continue;  // a side contact holds nothing up
    for (int side = 0; side < 2; ++side) {
      int g = side ? con.geom2 : con.geom1, other = side ? con.geom1 : con.geom2;
      int x = ix.geom_payload[g];
      if (x < 0 || x == held) continue;
      int y = ix.geom_payload[other];
      if (other == ix.pallet_geom) {
        support[x] = kPalletSupport;
      } else if (y >= 0 && y != held && ext[y].centre[2] < ext[x].centre[2] &&
                 support[x] != kPalletSupport) {
        // Of several payloads below, the one nearest under x's centre.
        if (support[x] == kNoSupport ||
            horizontal(ext[y].centre, ext[x].centre[0], ext[x].centre[1]) <
                horizontal(ext[support[x]].centre, ext[x].centre[0], ext[x].centre[1]))
          support[x] = y;
      }
    }
  }
  return support;
}

// Supports as places, by payload; one payload per support, the nearest its
// centre, the others on ground.
std::vector<PlaceId> supportPlaces(const Domain& d, const ModelIndex& ix,
                                   const std::vector<PayloadExtent>& ext,
                                   const std::vector<int>& support, int held) {
  const int n = static_cast<int>(ext.size());
  std::vector<PlaceId> on(n, d.ground());
  std::vector<double> offset(n, 0);
  for (int x = 0; x < n; ++x) {
    if (x == held) continue;
    if (support[x] >= 0) {
      on[x] = support[x];
      offset[x] = horizontal(ext[support[x]].centre, ext[x].centre[0], ext[x].centre[1]);
    } else if (support[x] == kPalletSupport) {
      for (int j = 0; j < d.numLandmarks(); ++j) {
        const Region& l = ix.places.landmarks[j];
        if (l.contains(ext[x].centre[0], ext[x].centre[1])) {
          on[x] = d.landmark(j);
          offset[x] = horizontal(ext[x].centre, l.x, l.y);
        }
      }
    }
  }
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      if (x != y && on[x] == on[y] && on[x] != d.ground() &&
          (offset[y] < offset[x] || (offset[y] == offset[x] && y < x)))
        on[x] = d.ground();
  return on;
}

// A payload on something that is held or on ground is off every tower.
void dropUnsupported(const Domain& d, int held, std::vector<PlaceId>& on) {
  const int n = static_cast<int>(on.size());
  for (bool changed = true; changed;) {
    changed = false;
    for (int x = 0; x < n; ++x)
      if (x != held && d.isPayload(on[x]) && (on[x] == held || on[on[x]] == d.ground())) {
        on[x] = d.ground();
        changed = true;
      }
  }
}

}  // namespace

PlaceId eeAt(const Domain& d, const Places& places, const std::vector<PayloadExtent>& payloads,
             const Vec3& ee, int holding) {
  if (holding != State::kNone) {
    const PayloadExtent& h = payloads[holding];
    double surface = -std::numeric_limits<double>::infinity();
    if (places.pallet.contains(h.centre[0], h.centre[1])) surface = places.pallet_top;
    for (int y = 0; y < static_cast<int>(payloads.size()); ++y)
      if (y != holding && horizontal(payloads[y].centre, h.centre[0], h.centre[1]) <= kAtRadius &&
          payloads[y].top <= h.bottom + kAtBelow)
        surface = std::max(surface, payloads[y].top);
    double gap = h.bottom - surface;
    return gap >= -kAtBelow && gap <= kAtAbove ? holding : d.lost();
  }
  const Vec3& home = places.home_ee;
  if (std::hypot(ee[0] - home[0], ee[1] - home[1], ee[2] - home[2]) <= kHomeRadius) return d.l0();
  PlaceId best = d.lost();
  double best_gap = std::numeric_limits<double>::infinity();
  for (int x = 0; x < static_cast<int>(payloads.size()); ++x) {
    double gap = ee[2] - payloads[x].top;
    if (horizontal(ee, payloads[x].centre[0], payloads[x].centre[1]) <= kAtRadius &&
        gap >= -kAtBelow && gap <= kAtAbove && gap < best_gap)
      best = x, best_gap = gap;
  }
  if (best != d.lost()) return best;
  for (int j = 0; j < static_cast<int>(places.landmarks.size()); ++j) {
    const Region& l = places.landmarks[j];
    double gap = ee[2] - places.pallet_top;
    if (horizontal(ee, l.x, l.y) <= kAtRadius && gap >= -kAtBelow && gap <= kAtAbove)
      return d.landmark(j);
  }
  return d.lost();
}

ModelIndex indexModel(const mjModel* m, const Domain& d) {
  ModelIndex ix;
  ix.geom_payload.assign(m->ngeom, -1);
  for (int x = 0; x < d.numPayloads(); ++x) {
    const std::string name = payloadName(d.name(x));
    ix.payload_body.push_back(require(m, mjOBJ_BODY, name));
    ix.payload_geom.push_back(require(m, mjOBJ_GEOM, name));
    ix.grasp_eq.push_back(require(m, mjOBJ_EQUALITY, graspName(d.name(x))));
    ix.geom_payload[ix.payload_geom.back()] = x;
  }
  ix.pallet_geom = require(m, mjOBJ_GEOM, "pallet");
  ix.floor_geom = require(m, mjOBJ_GEOM, "floor");
  ix.ee_site = require(m, mjOBJ_SITE, "ee");
  ix.gripper_body = require(m, mjOBJ_BODY, "gripper");
  for (int i = 0; i < kArmJoints; ++i) {
    int j = require(m, mjOBJ_JOINT, kArmJointNames[i]);
    ix.arm_qpos[i] = m->jnt_qposadr[j];
    ix.arm_dof[i] = m->jnt_dofadr[j];
    ix.arm_actuator[i] = require(m, mjOBJ_ACTUATOR, kArmJointNames[i]);
  }
  // The pallet is a static box: its top face and footprint from the model.
  const mjtNum* pp = m->geom_pos + 3 * ix.pallet_geom;
  const mjtNum* ps = m->geom_size + 3 * ix.pallet_geom;
  ix.places.pallet = {pp[0], pp[1], ps[0], ps[1]};
  ix.places.pallet_top = pp[2] + ps[2];
  for (int j = 0; j < d.numLandmarks(); ++j) {
    int s = require(m, mjOBJ_SITE, landmarkSiteName(d.name(d.landmark(j))));
    const mjtNum* sp = m->site_pos + 3 * s;
    const mjtNum* ss = m->site_size + 3 * s;
    ix.places.landmarks.push_back({sp[0], sp[1], ss[0], ss[1]});
  }
  return ix;
}

PayloadExtent payloadExtent(const mjModel* m, const mjData* data, const ModelIndex& ix, int x) {
  const int g = ix.payload_geom[x];
  PayloadExtent e;
  for (int k = 0; k < 3; ++k) e.centre[k] = data->geom_xpos[3 * g + k];
  double h = verticalExtent(m->geom_type[g], m->geom_size + 3 * g, data->geom_xmat + 9 * g);
  e.top = e.centre[2] + h;
  e.bottom = e.centre[2] - h;
  return e;
}

State readState(const mjModel* m, const mjData* data, const ModelIndex& ix, const Domain& d) {
  const int n = d.numPayloads();
  State s(d);
  int held = State::kNone;
  for (int x = 0; x < n && held == State::kNone; ++x)
    if (m->eq_active[ix.grasp_eq[x]]) held = x;

  std::vector<PayloadExtent> ext(n);
  for (int x = 0; x < n; ++x) ext[x] = payloadExtent(m, data, ix, x);

  std::vector<PlaceId> on = supportPlaces(d, ix, ext, contactSupports(data, ix, ext, held), held);
  dropUnsupported(d, held, on);
  for (int x = 0; x < n; ++x) s.setOn(x, x == held ? State::kHeld : on[x]);
  if (held != State::kNone) s.setHolding(held);
  Vec3 ee;
  for (int k = 0; k < 3; ++k) ee[k] = data->site_xpos[3 * ix.ee_site + k];
  s.setEE(eeAt(d, ix.places, ext, ee, held));
  return s;
}

}  // namespace pegaso::sim
