#include "sim/layout.h"

#include <cmath>
#include <random>

#include "reasoning/error.h"
#include "sim/arm_geometry.h"

namespace pegaso::sim {
namespace {

// An axis-aligned rectangle on the pallet plane: centre and half-extents.
struct Rect {
  double x, y, hx, hy;
  bool overlaps(const Rect& o, double gap) const {
    return std::abs(x - o.x) < hx + o.hx + gap && std::abs(y - o.y) < hy + o.hy + gap;
  }
};

// Uniform in [0, 1) from the raw 64-bit output: the same on every platform,
// unlike std::uniform_real_distribution.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<Vec3> initialPositions(const Scenario& s, uint64_t seed) {
  std::vector<Vec3> pos(s.payloads.size(), Vec3{0, 0, 0});
  std::vector<Rect> taken;
  auto index = [&](const std::string& name) {
    for (size_t i = 0; i < s.payloads.size(); ++i)
      if (s.payloads[i].name == name) return i;
    throw InputError("unknown payload '" + name + "' in the initial state", s.file);
  };
  for (const auto& l : s.landmarks) taken.push_back({l.at[0], l.at[1], l.size[0], l.size[1]});
  // Towers: each payload centred on the landmark, on top of the one below.
  for (const auto& [landmark, stack] : s.initial_towers) {
    const LandmarkSpec* l = s.landmark(landmark);
    if (!l) throw InputError("unknown landmark '" + landmark + "' in the initial state", s.file);
    double z = 0;
    for (const auto& name : stack) {
      size_t i = index(name);
      double h = s.payloads[i].halfHeight();
      pos[i] = {l->at[0], l->at[1], z + h};
      z += 2 * h;
    }
  }
  // Ground: rejection sampling over the reachable, free pallet surface.
  std::mt19937_64 rng(seed);
  const double min_r = kArmMinReach + 0.05, max_r = kArmMaxReach - 0.05;
  for (const auto& name : s.initial_ground) {
    size_t i = index(name);
    const PayloadSpec& p = s.payloads[i];
    auto [fx, fy] = p.halfFootprint();
    double lo_x = s.pallet.at[0] - s.pallet.size[0] / 2 + fx + kGroundClearance;
    double hi_x = s.pallet.at[0] + s.pallet.size[0] / 2 - fx - kGroundClearance;
    double lo_y = s.pallet.at[1] - s.pallet.size[1] / 2 + fy + kGroundClearance;
    double hi_y = s.pallet.at[1] + s.pallet.size[1] / 2 - fy - kGroundClearance;
    bool placed = false;
    for (int attempt = 0; attempt < 20000 && !placed && lo_x < hi_x && lo_y < hi_y; ++attempt) {
      Rect r{lo_x + unit(rng) * (hi_x - lo_x), lo_y + unit(rng) * (hi_y - lo_y), fx, fy};
      double reach = std::hypot(r.x, r.y);
      if (reach < min_r || reach > max_r) continue;
      bool free = true;
      for (const Rect& t : taken) free = free && !r.overlaps(t, kGroundClearance);
      if (!free) continue;
      pos[i] = {r.x, r.y, p.halfHeight()};
      taken.push_back(r);
      placed = true;
    }
    if (!placed)
      throw InputError("no free, reachable room on the pallet for ground payload '" + name + "'",
                       s.file);
  }
  return pos;
}

}  // namespace pegaso::sim
