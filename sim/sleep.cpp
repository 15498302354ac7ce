#include "sim/sleep.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace pegaso::sim {
namespace {

mjtNum norm3(const mjtNum* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

size_t find(std::vector<size_t>& parent, size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

Sleeper::Sleeper(const mjModel* m, const ModelIndex& ix) {
  for (size_t x = 0; x < ix.payload_geom.size(); ++x) {
    Payload p;
    p.geom = ix.payload_geom[x];
    const int joint = m->body_jntadr[ix.payload_body[x]];
    p.qadr = m->jnt_qposadr[joint];
    p.dadr = m->jnt_dofadr[joint];
    p.contype = m->geom_contype[p.geom];
    p.conaffinity = m->geom_conaffinity[p.geom];
    payloads_.push_back(p);
  }
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_conaffinity[g] & kAsleepType)
      throw std::logic_error("a geom's conaffinity has the bit that marks sleeping geoms");
  for (int g = 0; g < m->ngeom; ++g)
    if (m->body_weldid[m->geom_bodyid[g]] != 0 && ix.geom_payload[g] < 0 &&
        (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0))
      movers_.push_back(g);
  islands_.resize(payloads_.size());
}

void Sleeper::boxOf(const mjModel* m, const mjData* d, Payload& p) {
  const mjtNum* c = d->geom_xpos + 3 * p.geom;
  const mjtNum r = m->geom_rbound[p.geom] + kWakeMargin;
  for (int k = 0; k < 3; ++k) p.box.lo[k] = c[k] - r, p.box.hi[k] = c[k] + r;
}

void Sleeper::collide(mjModel* m, const Payload& p, bool on) {
  m->geom_contype[p.geom] = on ? p.contype : kAsleepType;
  m->geom_conaffinity[p.geom] = on ? p.conaffinity : 0;
}

void Sleeper::hold(mjData* d, const Payload& p) {
  std::copy(p.q.begin(), p.q.end(), d->qpos + p.qadr);
  std::fill_n(d->qvel + p.dadr, 6, 0.0);
  std::fill_n(d->qacc_warmstart + p.dadr, 6, 0.0);
}

bool Sleeper::sphereNearBox(const mjtNum* c, mjtNum r, const Box& b) {
  mjtNum sq = 0;
  for (int k = 0; k < 3; ++k) {
    const mjtNum e = std::max({b.lo[k] - c[k], mjtNum(0), c[k] - b.hi[k]});
    sq += e * e;
  }
  return sq <= r * r;
}

bool Sleeper::nearAsleep(const mjModel* m, const mjData* d, int geom, const Payload& p) const {
  return sphereNearBox(d->geom_xpos + 3 * geom, m->geom_rbound[geom], p.box);
}

bool Sleeper::nearIsland(const mjModel* m, const mjData* d, int geom, int island) const {
  if (!sphereNearBox(d->geom_xpos + 3 * geom, m->geom_rbound[geom], islands_[island])) return false;
  for (const Payload& p : payloads_)
    if (p.island == island && nearAsleep(m, d, geom, p)) return true;
  return false;
}

void Sleeper::beforeStep(mjModel* m, mjData* d) {
  if (asleep_ == 0) return;
  for (size_t i = 0; i < payloads_.size(); ++i) {
    if (payloads_[i].island != static_cast<int>(i)) continue;  // i roots an asleep island
    bool woken = false;
    for (size_t g = 0; g < movers_.size() && !woken; ++g)
      woken = nearIsland(m, d, movers_[g], static_cast<int>(i));
    for (size_t y = 0; y < payloads_.size() && !woken; ++y)
      woken = payloads_[y].island < 0 && nearIsland(m, d, payloads_[y].geom, static_cast<int>(i));
    if (woken) wake(m, static_cast<int>(i));
  }
}

void Sleeper::afterStep(mjModel* m, mjData* d, int held) {
  bool ready = false;
  for (size_t x = 0; x < payloads_.size(); ++x) {
    Payload& p = payloads_[x];
    if (p.island >= 0) {
      hold(d, p);
      continue;
    }
    const bool resting = static_cast<int>(x) != held && norm3(d->qvel + p.dadr) < kSleepSpeed &&
                         norm3(d->qvel + p.dadr + 3) < kSleepSpin;
    p.still = resting ? p.still + 1 : 0;
    ready = ready || p.still >= kSleepWindow;
  }
  if (ready) sleepRested(m, d);
}

void Sleeper::sleepRested(mjModel* m, mjData* d) {
  // Islands of the awake payloads: two are in one when either's sphere
  // comes within the other's box (the relation the wake test uses).
  const size_t n = payloads_.size();
  for (Payload& p : payloads_)
    if (p.island < 0) boxOf(m, d, p);
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n && payloads_[a].island < 0; ++b)
      if (payloads_[b].island < 0 && (nearAsleep(m, d, payloads_[b].geom, payloads_[a]) ||
                                      nearAsleep(m, d, payloads_[a].geom, payloads_[b])))
        parent[find(parent, a)] = find(parent, b);
  std::vector<char> blocked(n, 0);
  for (size_t a = 0; a < n; ++a) {
    const Payload& p = payloads_[a];
    if (p.island >= 0) continue;
    bool no = p.still < kSleepWindow;
    for (size_t i = 0; i < movers_.size() && !no; ++i) no = nearAsleep(m, d, movers_[i], p);
    if (no) blocked[find(parent, a)] = 1;
  }
  for (size_t root = 0; root < n; ++root) {
    if (payloads_[root].island >= 0 || find(parent, root) != root || blocked[root]) continue;
    // The island is named by its root, a member of no other island.
    const int island = static_cast<int>(root);
    Box& box = islands_[root];
    box.lo.fill(mjMAXVAL);
    box.hi.fill(-mjMAXVAL);
    for (size_t a = 0; a < n; ++a) {
      Payload& p = payloads_[a];
      if (p.island >= 0 || find(parent, a) != root) continue;
      p.island = island;
      std::copy_n(d->qpos + p.qadr, 7, p.q.begin());
      hold(d, p);
      collide(m, p, false);
      for (int k = 0; k < 3; ++k)
        box.lo[k] = std::min(box.lo[k], p.box.lo[k]), box.hi[k] = std::max(box.hi[k], p.box.hi[k]);
      ++asleep_;
    }
    ++sleeps_;
  }
}

void Sleeper::wake(mjModel* m, int island) {
  for (Payload& p : payloads_) {
    if (p.island != island) continue;
    p.island = -1;
    p.still = 0;
    collide(m, p, true);
    --asleep_;
  }
  ++wakes_;
}

void Sleeper::wakeAll(mjModel* m) {
  for (const Payload& p : payloads_)
    if (p.island >= 0) wake(m, p.island);
}

void Sleeper::wakePayload(mjModel* m, int x) {
  if (payloads_[x].island >= 0) wake(m, payloads_[x].island);
}

void Sleeper::asleepCollide(mjModel* m, bool on) const {
  for (const Payload& p : payloads_)
    if (p.island >= 0) collide(m, p, on);
}

}  // namespace pegaso::sim
