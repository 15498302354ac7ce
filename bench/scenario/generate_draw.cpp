#include "bench/scenario/generate_draw.h"

#include <algorithm>
#include <limits>

#include "sim/arm_geometry.h"

namespace pegaso::generate {
namespace {

// The default pallet (reasoning/scenario.h: centre 0.5, 0; 0.7 by 0.6 m)
// and default slot (half-extent 0.04 m), in millimetres.
constexpr int kPalletX = 500, kPalletHalfLength = 350, kPalletHalfWidth = 300;
constexpr int kSlotHalf = 40;
// Margins kept inside the validation's limits: a slot's edge this far from
// the pallet's, a centre this far inside the arm's reach ring, and centres
// this far apart.
constexpr int kEdgeMargin = 30;
constexpr int kReachMargin = 80;
constexpr int kSpacing = 170;
// Payload half-sizes: the footprint's in [20, 30] mm, the vertical one in
// [20, 25] mm, so that kGenerateMaxTower payloads stand at most 0.2 m high
// (sim::kArmReachHeight).
constexpr int kMinHalf = 20, kMaxFootHalf = 30, kMaxUpHalf = 25;
constexpr int kMinMass = 50, kMaxMass = 1000;  // g
// A payload starts on the ground (1 in 4 draws) only with this few landmarks,
// so that the pallet keeps room to lay it down.
constexpr int kMaxLandmarksWithGround = 5;

constexpr int kMinReach = static_cast<int>(sim::kArmMinReach * 1000 + 0.5) + kReachMargin;
constexpr int kMaxReach = static_cast<int>(sim::kArmMaxReach * 1000 + 0.5) - kReachMargin;

bool fits(const std::vector<std::array<int, 2>>& placed, int x, int y) {
  const int64_t r2 = int64_t{x} * x + int64_t{y} * y;
  if (r2 < int64_t{kMinReach} * kMinReach || r2 > int64_t{kMaxReach} * kMaxReach) return false;
  for (const auto& p : placed) {
    const int64_t dx = p[0] - x, dy = p[1] - y;
    if (dx * dx + dy * dy < int64_t{kSpacing} * kSpacing) return false;
  }
  return true;
}

// n landmark centres, sorted by x then y; nullopt when random placement
// found no room (a few restarts).
std::optional<std::vector<std::array<int, 2>>> drawLandmarks(int n, Draws& r) {
  const int inset = kSlotHalf + kEdgeMargin;
  const int x_lo = kPalletX - kPalletHalfLength + inset,
            x_hi = kPalletX + kPalletHalfLength - inset;
  const int y_lo = -kPalletHalfWidth + inset, y_hi = kPalletHalfWidth - inset;
  for (int restart = 0; restart < 50; ++restart) {
    std::vector<std::array<int, 2>> placed;
    for (int tries = 0; tries < 400 && static_cast<int>(placed.size()) < n; ++tries) {
      const int x = r.between(x_lo, x_hi), y = r.between(y_lo, y_hi);
      if (fits(placed, x, y)) placed.push_back({x, y});
    }
    if (static_cast<int>(placed.size()) == n) {
      std::sort(placed.begin(), placed.end());
      return placed;
    }
  }
  return std::nullopt;
}

std::vector<Shape> allowedShapes(const GenerateSpec& spec, bool round_allowed) {
  std::vector<Shape> all = spec.shapes;
  if (all.empty()) all = {Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kEllipsoid};
  if (round_allowed) return all;
  std::vector<Shape> flat;
  for (Shape s : all)
    if (!isRound(s)) flat.push_back(s);
  return flat;
}

DrawnPayload drawPayload(Shape shape, Draws& r) {
  DrawnPayload p;
  p.shape = shape;
  const int foot = r.between(kMinHalf, kMaxFootHalf), up = r.between(kMinHalf, kMaxUpHalf);
  switch (shape) {
    case Shape::kBox:
    case Shape::kEllipsoid:
      p.size_mm = {foot, r.between(kMinHalf, kMaxFootHalf), up};
      break;
    case Shape::kCylinder:
      p.size_mm = {foot, up, 0};
      break;
    case Shape::kSphere:
      p.size_mm = {up, 0, 0};
      break;
  }
  p.color = static_cast<int>(r.below(kColorNames.size()));
  p.mass_g = r.between(kMinMass, kMaxMass);
  return p;
}

// The payloads, at most one round payload a landmark: once there are as many
// as landmarks, the rest are drawn from the listed flat shapes
// (checkGenerateSpec keeps one when there are more payloads than landmarks).
std::vector<DrawnPayload> drawPayloads(const GenerateSpec& spec, Draws& r) {
  std::vector<DrawnPayload> out;
  int round = 0;
  for (int i = 0; i < spec.payloads; ++i) {
    const std::vector<Shape> shapes = allowedShapes(spec, round < spec.landmarks);
    out.push_back(drawPayload(shapes[r.below(shapes.size())], r));
    round += isRound(out.back().shape);
  }
  return out;
}

// `items` in towers on distinct random landmarks of `landmarks`, at most
// kGenerateMaxTower a tower, each round payload on top of a tower of its
// own; nullopt when they cannot stand so.
std::optional<Towers> arrange(const std::vector<int>& items, const std::vector<DrawnPayload>& ps,
                              int landmarks, Draws& r) {
  std::vector<int> round, flat;
  for (int i : items) (isRound(ps[i].shape) ? round : flat).push_back(i);
  r.shuffle(round);
  r.shuffle(flat);
  const int n = static_cast<int>(items.size());
  const int lo = std::max<int>(round.size(), (n + kGenerateMaxTower - 1) / kGenerateMaxTower);
  const int hi = std::min(landmarks, n);
  if (n == 0) return Towers(landmarks);
  if (lo > hi) return std::nullopt;
  // Three draws in four leave a landmark free when they can: room to park on.
  const int towers = r.between(lo, hi > lo && hi == landmarks && r.chance(3, 4) ? hi - 1 : hi);
  std::vector<int> where(landmarks);
  for (int l = 0; l < landmarks; ++l) where[l] = l;
  r.shuffle(where);
  // Tower k < round.size() is topped by round[k]; every other starts with a flat one.
  std::vector<std::vector<int>> stacks(towers);
  size_t next = 0;
  for (int k = static_cast<int>(round.size()); k < towers; ++k) stacks[k].push_back(flat[next++]);
  for (; next < flat.size(); ++next) {
    std::vector<int> room;
    for (int k = 0; k < towers; ++k)
      if (static_cast<int>(stacks[k].size() + (k < static_cast<int>(round.size()))) <
          kGenerateMaxTower)
        room.push_back(k);
    stacks[room[r.below(room.size())]].push_back(flat[next]);
  }
  Towers out(landmarks);
  for (int k = 0; k < towers; ++k) {
    if (k < static_cast<int>(round.size())) stacks[k].push_back(round[k]);
    out[where[k]] = stacks[k];
  }
  return out;
}

// What each payload stands on in `towers`: a landmark l as -1 - l, a
// payload as its index, nothing (the ground) as kNothing.
constexpr int kNothing = std::numeric_limits<int>::min();
std::vector<int> supports(const Towers& towers, size_t payloads) {
  std::vector<int> on(payloads, kNothing);
  for (size_t l = 0; l < towers.size(); ++l)
    for (size_t j = 0; j < towers[l].size(); ++j)
      on[towers[l][j]] = j == 0 ? -1 - static_cast<int>(l) : towers[l][j - 1];
  return on;
}

// Whether every On atom of `goal` holds in `initial`.
bool holds(const Towers& goal, const Towers& initial, size_t payloads) {
  const std::vector<int> want = supports(goal, payloads), have = supports(initial, payloads);
  for (size_t p = 0; p < payloads; ++p)
    if (want[p] != kNothing && want[p] != have[p]) return false;
  return true;
}

}  // namespace

const std::array<const char*, 8> kColorNames{"red",  "green",   "blue",   "yellow",
                                             "cyan", "magenta", "orange", "white"};

bool isRound(Shape s) { return s == Shape::kSphere || s == Shape::kEllipsoid; }

uint64_t Draws::below(uint64_t n) {
  // Values under 2^64 mod n would make the low residues likelier: skip them.
  const uint64_t skip = (0 - n) % n;
  for (;;) {
    const uint64_t x = engine_();
    if (x >= skip) return x % n;
  }
}

int Draws::between(int lo, int hi) {
  return lo + static_cast<int>(below(static_cast<uint64_t>(int64_t{hi} - lo) + 1));
}

std::optional<Draw> drawScenario(const GenerateSpec& spec, Draws& r) {
  Draw d;
  auto landmarks = drawLandmarks(spec.landmarks, r);
  if (!landmarks) return std::nullopt;
  d.landmarks_mm = *landmarks;
  d.payloads = drawPayloads(spec, r);
  std::vector<int> towered;
  for (int i = 0; i < spec.payloads; ++i) towered.push_back(i);
  if (spec.landmarks <= kMaxLandmarksWithGround && r.chance(1, 4)) {
    d.ground.push_back(towered[r.below(towered.size())]);
    towered.erase(std::find(towered.begin(), towered.end(), d.ground[0]));
  }
  auto initial = arrange(towered, d.payloads, spec.landmarks, r);
  if (!initial) return std::nullopt;
  d.initial = *initial;
  for (int attempt = 0; attempt < 20 && d.goal.empty(); ++attempt) {
    std::vector<int> in_goal;
    for (int i = 0; i < spec.payloads; ++i) in_goal.push_back(i);
    r.shuffle(in_goal);
    if (r.chance(1, 2)) in_goal.resize(r.between(1, spec.payloads));
    auto goal = arrange(in_goal, d.payloads, spec.landmarks, r);
    if (goal && !holds(*goal, d.initial, d.payloads.size())) d.goal = *goal;
  }
  if (d.goal.empty()) return std::nullopt;
  if (r.chance(1, 3)) {
    d.rgb_sigma_milli = r.between(0, 20);
    d.depth_sigma_tenth_mm = r.between(0, 30);
  }
  d.world_seed = static_cast<uint64_t>(r.between(1, 1000000));
  return d;
}

}  // namespace pegaso::generate
