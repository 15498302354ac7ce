#include "vision/detect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "vision/clusters.h"
#include "vision/geon_fit.h"

namespace pegaso::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double footprintRadius(const Geon& g) { return std::hypot(g.half[0], g.half[1]); }

// Every order of geometries (with at most count[k] of geometry k) whose
// heights sum to within tol (per level, in quadrature) of `height`.
void stackings(const std::vector<Geon>& geoms, const std::vector<int>& ids, std::vector<int>& count,
               double height, double tol, std::vector<int>& cur, double sum,
               std::vector<std::vector<int>>& out) {
  if (!cur.empty() && std::abs(sum - height) <= tol * std::sqrt(cur.size())) out.push_back(cur);
  if (out.size() > 256) return;
  for (size_t k = 0; k < ids.size(); ++k) {
    if (count[k] == 0) continue;
    const double h = geoms[ids[k]].height();
    if (sum + h > height + tol * std::sqrt(cur.size() + 1.0)) continue;
    --count[k];
    cur.push_back(ids[k]);
    stackings(geoms, ids, count, height, tol, cur, sum + h, out);
    cur.pop_back();
    ++count[k];
  }
}

// The effector: its largest cluster; the tip is its lowest point, on the
// axis of the tool's last cylinder.
Effector findEffector(const Cloud& cloud, const SceneSpec& spec, uint8_t color,
                      const DetectOptions& o) {
  Effector e;
  auto ee = clusterPoints(cloud, color, o.voxel);
  if (ee.empty() || static_cast<int>(ee[0].size()) < o.min_points) return e;
  std::vector<double> z;
  for (int i : ee[0]) z.push_back(cloud.points[i].p[2]);
  const size_t k = std::min(z.size() - 1, std::max<size_t>(2, z.size() / 100));
  std::nth_element(z.begin(), z.begin() + k, z.end());
  const double tip_z = z[k];
  const double band = 0.7 * spec.effector.tip_radius;
  std::vector<cv::Vec3d> pad;
  for (int i : ee[0]) {
    const auto& p = cloud.points[i].p;
    if (p[2] <= tip_z + band) pad.emplace_back(p[0], p[1], p[2]);
  }
  // Its caps well beyond the band, so that only its round side explains the points.
  const double r = spec.effector.tip_radius;
  const Geon tool{Shape::kCylinder, {r, r, 2 * band}};
  const GeonFit f = fitPose(tool, pad, awayFromCameras(cloud, ee[0]), tip_z + band / 2);
  e.seen = true;
  e.tip = {f.centre[0], f.centre[1], tip_z};
  e.points = static_cast<int>(ee[0].size());
  e.point_ids = ee[0];
  return e;
}

// A surface a cluster may stand on.
struct Surface {
  Base base = Base::kPallet;
  int below = -1;
  double z = 0;
};

}  // namespace

Detections detect(const Cloud& cloud, const std::vector<View>& views, const SceneSpec& spec,
                  const ColorClasses& classes, const DetectOptions& o) {
  Detections out;
  // The distinct geometries, and per colour class how many payloads have each.
  std::vector<std::map<int, int>> class_geoms(classes.numColors());
  for (size_t x = 0; x < spec.payloads.size(); ++x) {
    Geon g = Geon::of(spec.payloads[x]);
    auto it = std::find(out.geometries.begin(), out.geometries.end(), g);
    int id = static_cast<int>(it - out.geometries.begin());
    if (it == out.geometries.end()) out.geometries.push_back(g);
    ++class_geoms[classes.ofPayload(static_cast<int>(x))][id];
  }
  const auto& geoms = out.geometries;
  out.effector = findEffector(cloud, spec, classes.effector(), o);

  // The widest footprint of each colour (a box turned on its diagonal), with a margin.
  std::vector<double> width(classes.numColors(), 0);
  for (int c = 0; c < classes.numColors(); ++c)
    for (auto [g, n] : class_geoms[c])
      width[c] = std::max(width[c], 2 * footprintRadius(geoms[g]) + 0.005);
  std::vector<Cluster> clusters = columnClusters(cloud, views, width, o.voxel, o.min_points);
  std::sort(clusters.begin(), clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.zlo < b.zlo; });

  for (size_t ci = 0; ci < clusters.size(); ++ci) {
    const Cluster& cl = clusters[ci];
    std::vector<int> ids, count;
    for (auto [g, n] : class_geoms[cl.color]) ids.push_back(g), count.push_back(n);
    auto ordersFor = [&](double height) {
      std::vector<std::vector<int>> orders;
      std::vector<int> cur;
      stackings(geoms, ids, count, height, o.height_tolerance, cur, 0, orders);
      return orders;
    };

    // The surfaces under it: the pallet, and the tops of detections in its column.
    std::vector<Surface> surfaces{{Base::kPallet, -1, spec.pallet_top}};
    for (size_t d = 0; d < out.objects.size(); ++d) {
      const Detection& e = out.objects[d];
      const double reach = std::max(footprintRadius(geoms[e.geometry]), cl.radius);
      if (e.top <= cl.zlo + o.rest_tolerance &&
          std::hypot(e.fit.centre[0] - cl.mean[0], e.fit.centre[1] - cl.mean[1]) <= reach)
        surfaces.push_back({Base::kDetection, static_cast<int>(d), e.top});
    }
    std::sort(surfaces.begin(), surfaces.end(),
              [](const Surface& a, const Surface& b) { return a.z > b.z; });

    // Resting on the highest surface just under its lowest point; else
    // hanging under the tool; else its bottom is hidden and it stands on
    // the highest surface that a stack down from its top reaches.
    Surface base{Base::kNothing, -1, cl.zlo};
    bool hidden = false;
    std::vector<std::vector<int>> orders;
    for (const Surface& s : surfaces)
      if (std::abs(cl.zlo - s.z) <= o.rest_tolerance) {
        base = s;
        orders = ordersFor(cl.zhi - s.z);
        break;
      }
    const Effector& ee = out.effector;
    const bool under_tool =
        ee.seen &&
        std::hypot(ee.tip[0] - cl.mean[0], ee.tip[1] - cl.mean[1]) <= spec.effector.at_radius &&
        ee.tip[2] - cl.zhi >= -o.rest_tolerance && ee.tip[2] - cl.zhi <= 0.02;
    if (base.base == Base::kNothing && !under_tool) {
      for (const Surface& s : surfaces) {
        orders = ordersFor(cl.zhi - s.z);
        if (!orders.empty()) {
          base = s;
          break;
        }
      }
      hidden = true;
    }
    // Hanging under the tool: one payload, whose top the tool may hide.
    const bool hanging = base.base == Base::kNothing && under_tool;
    if (hanging)
      for (int g : ids) orders.push_back({g});
    if (orders.empty()) {
      // Nothing fits: the single geometries nearest the height.
      const double height = cl.zhi - (base.base == Base::kNothing ? cl.zlo : base.z);
      double nearest = kInf;
      for (int g : ids) nearest = std::min(nearest, std::abs(geoms[g].height() - height));
      for (int g : ids)
        if (std::abs(geoms[g].height() - height) <= nearest + 1e-9) orders.push_back({g});
    }

    // Points of level [b, t]; the lowest takes everything below, the top
    // everything above.
    auto levelPoints = [&](double b, double t, bool first, bool last) {
      std::vector<int> pts;
      const double lo = first ? -kInf : b + o.boundary_margin;
      const double hi = last ? kInf : t - o.boundary_margin;
      for (int i : cl.ids)
        if (cloud.points[i].p[2] >= lo && cloud.points[i].p[2] <= hi) pts.push_back(i);
      return pts;
    };
    auto positions = [&](const std::vector<int>& pts) {
      std::vector<cv::Vec3d> out;
      for (int i : pts)
        out.emplace_back(cloud.points[i].p[0], cloud.points[i].p[1], cloud.points[i].p[2]);
      return out;
    };
    std::map<std::tuple<size_t, size_t, long, int>, GeonFit> memo;
    auto fitAt = [&](size_t level, size_t levels, double b, int g) {
      const auto key = std::make_tuple(level, levels, std::lround(b * 1e4), g);
      auto it = memo.find(key);
      if (it != memo.end()) return it->second;
      const Geon& geo = geoms[g];
      const std::vector<int> pts =
          levelPoints(b, b + geo.height(), level == 0, level + 1 == levels);
      // Hanging, the height comes from the surface too (a round geon's
      // lowest point is out of sight).
      GeonFit f = fitPose(geo, positions(pts), awayFromCameras(cloud, pts), b + geo.half[2],
                          base.base == Base::kNothing && levels == 1);
      memo[key] = f;
      return f;
    };
    // A stack on nothing hangs from its lowest point (its top may be hidden
    // under the tool that holds it).
    const double base_z = base.base == Base::kNothing ? cl.zlo : base.z;
    size_t best_order = 0;
    double best_cost = kInf;
    for (size_t k = 0; k < orders.size(); ++k) {
      double b = base_z, total = 0;
      for (size_t l = 0; l < orders[k].size(); ++l) {
        total += fitAt(l, orders[k].size(), b, orders[k][l]).cost;
        b += geoms[orders[k][l]].height();
      }
      if (total < best_cost) best_cost = total, best_order = k;
    }

    const auto& order = orders[best_order];
    double b = base_z;
    for (size_t l = 0; l < order.size(); ++l) {
      Detection det;
      det.color = cl.color;
      det.cluster = static_cast<int>(ci);
      det.level = static_cast<int>(l);
      det.cost.assign(geoms.size(), kInf);
      const double h = geoms[order[l]].height();
      for (int g : ids)
        if (hanging || std::abs(geoms[g].height() - h) <= o.height_tolerance)
          det.cost[g] = fitAt(l, order.size(), b, g).cost;
      det.geometry = order[l];
      det.shape = geoms[det.geometry].shape;
      det.fit = fitAt(l, order.size(), b, det.geometry);
      det.bottom = b;
      det.top = l + 1 == order.size() ? std::max(cl.zhi, b + h) : b + h;
      if (base.base == Base::kNothing && order.size() == 1) {
        det.bottom = det.fit.centre[2] - h / 2;
        det.top = det.fit.centre[2] + h / 2;
      }
      det.base = l == 0 ? base.base : Base::kDetection;
      det.below = l == 0 ? base.below : static_cast<int>(out.objects.size()) - 1;
      det.bottom_hidden = l == 0 && hidden;
      det.point_ids = levelPoints(b, b + h, l == 0, l + 1 == order.size());
      det.points = static_cast<int>(det.point_ids.size());
      det.top_seen = l + 1 == order.size() &&
                     topFaceSeen(geoms[det.geometry], det.fit, positions(det.point_ids), det.top);
      out.objects.push_back(std::move(det));
      b += h;
    }
  }
  return out;
}

}  // namespace pegaso::vision
