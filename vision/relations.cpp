#include "vision/relations.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace pegaso::vision {
namespace {

double horizontal(const cv::Vec3d& a, double x, double y) { return std::hypot(a[0] - x, a[1] - y); }

// How sure a relation decided by `margin` (m) from its threshold is: 0
// within `undecided`, 1 beyond `certain`.
double confidenceOf(double margin, const RelationOptions& o) {
  const double m = std::abs(margin);
  if (m <= o.undecided) return 0;
  return std::min(1.0, 0.5 + 0.5 * (m - o.undecided) / (o.certain - o.undecided));
}

// The signed distance from (x, y) to the edge of landmark l's slot:
// positive inside.
double insideSlot(const LandmarkSpec& l, double x, double y) {
  return std::min(l.size[0] - std::abs(x - l.at[0]), l.size[1] - std::abs(y - l.at[1]));
}

// Whether the band rule "within at_radius horizontally, gap in
// [-at_below, at_above]" holds, and by how much (negative: by how much not).
double bandMargin(const EffectorSpec& e, double horizontal_distance, double gap) {
  return std::min({e.at_radius - horizontal_distance, gap + e.at_below, e.at_above - gap});
}

// The held detection: hanging on nothing, right under the tool tip (with
// the tool out of sight, the first in the air); with its confidence.
std::pair<int, double> findHeld(const Detections& d, const EffectorSpec& ee,
                                const RelationOptions& o) {
  const auto& objs = d.objects;
  int held = -1;
  double held_conf = 0;
  for (int i = 0; i < static_cast<int>(objs.size()); ++i) {
    if (objs[i].base != Base::kNothing) continue;
    if (!d.effector.seen) {
      // A payload in the air with the tool out of sight: the tool holds it.
      if (held < 0) held = i, held_conf = 0.6;
      continue;
    }
    const cv::Vec3d& tip = d.effector.tip;
    const double gap = tip[2] - objs[i].top;
    const double hor = horizontal(tip, objs[i].fit.centre[0], objs[i].fit.centre[1]);
    const double margin =
        std::min({ee.at_radius - hor, gap + o.attach_gap / 2, o.attach_gap - gap});
    if (margin > 0 && (held < 0 || margin > held_conf)) held = i, held_conf = margin;
  }
  if (held >= 0 && d.effector.seen) held_conf = confidenceOf(held_conf, o);
  return {held, held_conf};
}

// The support of a detection not held, by the rules of the true state: a
// payload on the pallet is on the landmark whose slot holds its centre,
// else on ground.
Place supportOf(const Detection& det, const SceneSpec& spec, const RelationOptions& o) {
  Place p;
  if (det.base == Base::kPallet) {
    double best = -std::numeric_limits<double>::infinity();
    int slot = -1;
    for (size_t j = 0; j < spec.landmarks.size(); ++j) {
      double m = insideSlot(spec.landmarks[j], det.fit.centre[0], det.fit.centre[1]);
      if (m > best) best = m, slot = static_cast<int>(j);
    }
    if (slot >= 0 && best >= 0)
      p = {Place::Kind::kLandmark, slot, confidenceOf(best, o)};
    else
      p = {Place::Kind::kGround, -1, slot < 0 ? 1.0 : confidenceOf(best, o)};
  } else if (det.base == Base::kDetection) {
    p = {Place::Kind::kDetection, det.below, 1.0};
  }
  if (det.bottom_hidden) p.confidence *= 0.7;
  return p;
}

// Two on one support: the one nearer its centre keeps it, the other is
// on ground.
void settleSharedSupports(const std::vector<Detection>& objs, const SceneSpec& spec,
                          std::vector<Place>& support) {
  const int n = static_cast<int>(objs.size());
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      const Place& s = support[i];
      const bool shared = s.kind == Place::Kind::kDetection || s.kind == Place::Kind::kLandmark;
      if (i == k || !shared || !(s == support[k])) continue;
      const cv::Vec2d c =
          s.kind == Place::Kind::kDetection
              ? cv::Vec2d(objs[s.index].fit.centre[0], objs[s.index].fit.centre[1])
              : cv::Vec2d(spec.landmarks[s.index].at[0], spec.landmarks[s.index].at[1]);
      if (horizontal(objs[i].fit.centre, c[0], c[1]) > horizontal(objs[k].fit.centre, c[0], c[1]))
        support[i] = {Place::Kind::kGround, -1, 0.5};
    }
}

// A payload on one that is off every tower is on ground; on an unknown
// support, unknown.
void dropOffTowerStacks(std::vector<Place>& support) {
  const int n = static_cast<int>(support.size());
  for (int i = 0; i < n; ++i) {
    int k = i, guard = 0;
    while (support[k].kind == Place::Kind::kDetection && guard++ <= n) k = support[k].index;
    if (k == i) continue;
    if (support[k].kind == Place::Kind::kGround || support[k].kind == Place::Kind::kHeld)
      support[i] = {Place::Kind::kGround, -1, 0.5};
    else if (support[k].kind == Place::Kind::kUnknown)
      support[i] = {};
  }
}

// Empty slots and the home pose, probed in every view.
void probeViews(const SceneSpec& spec, const std::vector<View>& views, Relations& r) {
  for (const auto& l : spec.landmarks) {
    bool free = false;
    for (const View& v : views)
      free = free || see(v, {l.at[0], l.at[1], spec.pallet_top}, 0.004) == Seen::kSurface;
    r.landmark_seen_free.push_back(free);
  }
  for (const View& v : views) {
    Seen s = see(v, spec.effector.home_tip, 0.02);
    r.home_visible = r.home_visible || s == Seen::kSurface || s == Seen::kThrough;
  }
}

// Holding detection `held`: the effector is at it when its bottom is in the
// band over the surface under it (the pallet or a detection), else lost.
Place heldEffectorPlace(const std::vector<Detection>& objs, int held, double held_conf,
                        const SceneSpec& spec, const RelationOptions& o) {
  const EffectorSpec& ee = spec.effector;
  const Detection& h = objs[held];
  double surface = -std::numeric_limits<double>::infinity();
  const double hx = spec.pallet.size[0] / 2, hy = spec.pallet.size[1] / 2;
  if (std::abs(h.fit.centre[0] - spec.pallet.at[0]) <= hx &&
      std::abs(h.fit.centre[1] - spec.pallet.at[1]) <= hy)
    surface = spec.pallet_top;
  for (int k = 0; k < static_cast<int>(objs.size()); ++k)
    if (k != held &&
        horizontal(objs[k].fit.centre, h.fit.centre[0], h.fit.centre[1]) <= ee.at_radius &&
        objs[k].top <= h.bottom + ee.at_below)
      surface = std::max(surface, objs[k].top);
  const double gap = h.bottom - surface;
  const double margin = std::min(gap + ee.at_below, ee.at_above - gap);
  return {margin >= 0 ? Place::Kind::kDetection : Place::Kind::kLost, margin >= 0 ? held : -1,
          std::min(held_conf, confidenceOf(margin, o))};
}

// An empty tool seen at `tip`: home, else over the lowest detection in its
// band, else over a landmark in its band, else lost; each as sure as the
// nearest rule's margin.
Place seenEffectorPlace(const std::vector<Detection>& objs, const cv::Vec3d& tip,
                        const SceneSpec& spec, const RelationOptions& o) {
  const EffectorSpec& ee = spec.effector;
  // Violation of the nearest rule: how far the tip is from qualifying.
  double nearest = cv::norm(tip - ee.home_tip) - ee.home_radius;
  if (nearest <= 0) return {Place::Kind::kHome, -1, confidenceOf(nearest, o)};
  int best = -1;
  double best_gap = 0, best_margin = 0;
  for (int k = 0; k < static_cast<int>(objs.size()); ++k) {
    const double gap = tip[2] - objs[k].top;
    const double m =
        bandMargin(ee, horizontal(tip, objs[k].fit.centre[0], objs[k].fit.centre[1]), gap);
    if (m >= 0 && (best < 0 || gap < best_gap)) best = k, best_gap = gap, best_margin = m;
    if (m < 0) nearest = std::min(nearest, -m);
  }
  if (best >= 0) return {Place::Kind::kDetection, best, confidenceOf(best_margin, o)};
  for (size_t j = 0; j < spec.landmarks.size(); ++j) {
    const auto& l = spec.landmarks[j];
    const double m = bandMargin(ee, horizontal(tip, l.at[0], l.at[1]), tip[2] - spec.pallet_top);
    if (m >= 0) return {Place::Kind::kLandmark, static_cast<int>(j), confidenceOf(m, o)};
    nearest = std::min(nearest, -m);
  }
  return {Place::Kind::kLost, -1, confidenceOf(nearest, o)};
}

}  // namespace

Relations relate(const Detections& d, const SceneSpec& spec, const std::vector<View>& views,
                 const RelationOptions& o) {
  const auto& objs = d.objects;
  Relations r;
  r.support.assign(objs.size(), {});
  const auto [held, held_conf] = findHeld(d, spec.effector, o);
  r.held = held;
  for (size_t i = 0; i < objs.size(); ++i)
    r.support[i] = static_cast<int>(i) == held ? Place{Place::Kind::kHeld, -1, held_conf}
                                               : supportOf(objs[i], spec, o);
  settleSharedSupports(objs, spec, r.support);
  dropOffTowerStacks(r.support);
  probeViews(spec, views, r);

  // The effector's place (scene.h states the rule); unseen, with its home
  // out of every view, it is home.
  if (held >= 0) {
    r.effector = heldEffectorPlace(objs, held, held_conf, spec, o);
  } else if (d.effector.seen) {
    r.effector = seenEffectorPlace(objs, d.effector.tip, spec, o);
  } else if (!r.home_visible) {
    r.effector = {Place::Kind::kHome, -1, 0.9};
  }
  return r;
}

}  // namespace pegaso::vision
