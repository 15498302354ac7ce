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

// Per colour class: how many payloads it has of each geometry.
using GeometryCounts = std::vector<std::map<int, int>>;

// The distinct geometries of the scene's payloads (into *geoms, in order
// of first use), and per colour class how many payloads have each.
GeometryCounts countGeometries(const SceneSpec& spec, const ColorClasses& classes,
                               std::vector<Geon>* geoms) {
  GeometryCounts counts(classes.numColors());
  for (size_t x = 0; x < spec.payloads.size(); ++x) {
    Geon g = Geon::of(spec.payloads[x]);
    auto it = std::find(geoms->begin(), geoms->end(), g);
    int id = static_cast<int>(it - geoms->begin());
    if (it == geoms->end()) geoms->push_back(g);
    ++counts[classes.ofPayload(static_cast<int>(x))][id];
  }
  return counts;
}

// The widest footprint of each colour (a box turned on its diagonal), with a margin.
std::vector<double> columnWidths(const GeometryCounts& counts, const std::vector<Geon>& geoms) {
  std::vector<double> width(counts.size(), 0);
  for (size_t c = 0; c < counts.size(); ++c)
    for (auto [g, n] : counts[c])
      width[c] = std::max(width[c], 2 * footprintRadius(geoms[g]) + 0.005);
  return width;
}

// The surfaces under a cluster, highest first: the pallet, and the tops of
// the detections so far in its column.
std::vector<Surface> surfacesUnder(const Cluster& cl, const std::vector<Detection>& objects,
                                   const std::vector<Geon>& geoms, const SceneSpec& spec,
                                   const DetectOptions& o) {
  std::vector<Surface> surfaces{{Base::kPallet, -1, spec.pallet_top}};
  for (size_t d = 0; d < objects.size(); ++d) {
    const Detection& e = objects[d];
    const double reach = std::max(footprintRadius(geoms[e.geometry]), cl.radius);
    if (e.top <= cl.zlo + o.rest_tolerance &&
        std::hypot(e.fit.centre[0] - cl.mean[0], e.fit.centre[1] - cl.mean[1]) <= reach)
      surfaces.push_back({Base::kDetection, static_cast<int>(d), e.top});
  }
  std::sort(surfaces.begin(), surfaces.end(),
            [](const Surface& a, const Surface& b) { return a.z > b.z; });
  return surfaces;
}

// Whether the cluster's top is just under the seen tool tip, and over it.
bool underTool(const Effector& ee, const Cluster& cl, const SceneSpec& spec,
               const DetectOptions& o) {
  return ee.seen &&
         std::hypot(ee.tip[0] - cl.mean[0], ee.tip[1] - cl.mean[1]) <= spec.effector.at_radius &&
         ee.tip[2] - cl.zhi >= -o.rest_tolerance && ee.tip[2] - cl.zhi <= 0.02;
}

// The geometries one cluster's colour can be: their ids, and how many
// payloads of the colour have each.
struct ColourGeometries {
  std::vector<int> ids, count;
  // Every order of them whose heights make up `height`.
  std::vector<std::vector<int>> ordersFor(const std::vector<Geon>& geoms, double height,
                                          double tol) {
    std::vector<std::vector<int>> orders;
    std::vector<int> cur;
    stackings(geoms, ids, count, height, tol, cur, 0, orders);
    return orders;
  }
};

// What a cluster stands on, and the orders of geometries it may be.
struct Stacking {
  Surface base{Base::kNothing, -1, 0};
  bool hidden = false;   // its bottom is not in view
  bool hanging = false;  // on nothing, under the tool
  std::vector<std::vector<int>> orders;
  // A stack on nothing hangs from its lowest point (its top may be hidden
  // under the tool that holds it).
  double baseZ(const Cluster& cl) const { return base.base == Base::kNothing ? cl.zlo : base.z; }
};

// Resting on the highest surface just under its lowest point; else
// hanging under the tool; else its bottom is hidden and it stands on the
// highest surface that a stack down from its top reaches. When no order
// fits the height, the single geometries nearest it.
Stacking chooseStacking(const Cluster& cl, const std::vector<Surface>& surfaces, bool under_tool,
                        ColourGeometries& colour, const std::vector<Geon>& geoms,
                        const DetectOptions& o) {
  Stacking st;
  st.base = {Base::kNothing, -1, cl.zlo};
  for (const Surface& s : surfaces)
    if (std::abs(cl.zlo - s.z) <= o.rest_tolerance) {
      st.base = s;
      st.orders = colour.ordersFor(geoms, cl.zhi - s.z, o.height_tolerance);
      break;
    }
  if (st.base.base == Base::kNothing && !under_tool) {
    for (const Surface& s : surfaces) {
      st.orders = colour.ordersFor(geoms, cl.zhi - s.z, o.height_tolerance);
      if (!st.orders.empty()) {
        st.base = s;
        break;
      }
    }
    st.hidden = true;
  }
  // Hanging under the tool: one payload, whose top the tool may hide.
  st.hanging = st.base.base == Base::kNothing && under_tool;
  if (st.hanging)
    for (int g : colour.ids) st.orders.push_back({g});
  if (st.orders.empty()) {
    const double height = cl.zhi - (st.base.base == Base::kNothing ? cl.zlo : st.base.z);
    double nearest = kInf;
    for (int g : colour.ids) nearest = std::min(nearest, std::abs(geoms[g].height() - height));
    for (int g : colour.ids)
      if (std::abs(geoms[g].height() - height) <= nearest + 1e-9) st.orders.push_back({g});
  }
  return st;
}

std::vector<cv::Vec3d> positions(const Cloud& cloud, const std::vector<int>& pts) {
  std::vector<cv::Vec3d> out;
  for (int i : pts)
    out.emplace_back(cloud.points[i].p[0], cloud.points[i].p[1], cloud.points[i].p[2]);
  return out;
}

// The pose fits of one cluster's levels, each computed once.
class LevelFits {
 public:
  LevelFits(const Cloud& cloud, const Cluster& cl, const std::vector<Geon>& geoms, bool on_nothing,
            const DetectOptions& o)
      : cloud_(cloud), cl_(cl), geoms_(geoms), on_nothing_(on_nothing), o_(o) {}

  // Points of level [b, t]; the lowest takes everything below, the top
  // everything above.
  std::vector<int> points(double b, double t, bool first, bool last) const {
    std::vector<int> pts;
    const double lo = first ? -kInf : b + o_.boundary_margin;
    const double hi = last ? kInf : t - o_.boundary_margin;
    for (int i : cl_.ids)
      if (cloud_.points[i].p[2] >= lo && cloud_.points[i].p[2] <= hi) pts.push_back(i);
    return pts;
  }

  // Geometry g fitted as level `level` of `levels`, its bottom at b.
  GeonFit at(size_t level, size_t levels, double b, int g) {
    const auto key = std::make_tuple(level, levels, std::lround(b * 1e4), g);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    const Geon& geo = geoms_[g];
    const std::vector<int> pts = points(b, b + geo.height(), level == 0, level + 1 == levels);
    // Hanging, the height comes from the surface too (a round geon's
    // lowest point is out of sight).
    GeonFit f = fitPose(geo, positions(cloud_, pts), awayFromCameras(cloud_, pts), b + geo.half[2],
                        on_nothing_ && levels == 1);
    memo_[key] = f;
    return f;
  }

 private:
  const Cloud& cloud_;
  const Cluster& cl_;
  const std::vector<Geon>& geoms_;
  bool on_nothing_;
  const DetectOptions& o_;
  std::map<std::tuple<size_t, size_t, long, int>, GeonFit> memo_;
};

// The order whose levels fit at the lowest total cost (the first of equals).
size_t bestOrder(const std::vector<std::vector<int>>& orders, double base_z,
                 const std::vector<Geon>& geoms, LevelFits& fits) {
  size_t best_order = 0;
  double best_cost = kInf;
  for (size_t k = 0; k < orders.size(); ++k) {
    double b = base_z, total = 0;
    for (size_t l = 0; l < orders[k].size(); ++l) {
      total += fits.at(l, orders[k].size(), b, orders[k][l]).cost;
      b += geoms[orders[k][l]].height();
    }
    if (total < best_cost) best_cost = total, best_order = k;
  }
  return best_order;
}

// The detections of cluster `ci`, one per level of its best order, bottom
// first, appended to *objects.
void addLevels(const Cloud& cloud, const Cluster& cl, int ci, const Stacking& st,
               const std::vector<int>& order, const std::vector<int>& ids,
               const std::vector<Geon>& geoms, const DetectOptions& o, LevelFits& fits,
               std::vector<Detection>* objects) {
  double b = st.baseZ(cl);
  for (size_t l = 0; l < order.size(); ++l) {
    Detection det;
    det.color = cl.color;
    det.cluster = ci;
    det.level = static_cast<int>(l);
    det.cost.assign(geoms.size(), kInf);
    const double h = geoms[order[l]].height();
    for (int g : ids)
      if (st.hanging || std::abs(geoms[g].height() - h) <= o.height_tolerance)
        det.cost[g] = fits.at(l, order.size(), b, g).cost;
    det.geometry = order[l];
    det.shape = geoms[det.geometry].shape;
    det.fit = fits.at(l, order.size(), b, det.geometry);
    det.bottom = b;
    det.top = l + 1 == order.size() ? std::max(cl.zhi, b + h) : b + h;
    if (st.base.base == Base::kNothing && order.size() == 1) {
      det.bottom = det.fit.centre[2] - h / 2;
      det.top = det.fit.centre[2] + h / 2;
    }
    det.base = l == 0 ? st.base.base : Base::kDetection;
    det.below = l == 0 ? st.base.below : static_cast<int>(objects->size()) - 1;
    det.bottom_hidden = l == 0 && st.hidden;
    det.point_ids = fits.points(b, b + h, l == 0, l + 1 == order.size());
    det.points = static_cast<int>(det.point_ids.size());
    det.top_seen = l + 1 == order.size() && topFaceSeen(geoms[det.geometry], det.fit,
                                                        positions(cloud, det.point_ids), det.top);
    objects->push_back(std::move(det));
    b += h;
  }
}

}  // namespace

// Clusters are taken bottom-up, so that each finds the detections it may
// stand on already made.
Detections detect(const Cloud& cloud, const std::vector<View>& views, const SceneSpec& spec,
                  const ColorClasses& classes, const DetectOptions& o) {
  Detections out;
  const GeometryCounts counts = countGeometries(spec, classes, &out.geometries);
  const auto& geoms = out.geometries;
  out.effector = findEffector(cloud, spec, classes.effector(), o);

  std::vector<Cluster> clusters =
      columnClusters(cloud, views, columnWidths(counts, geoms), o.voxel, o.min_points);
  std::sort(clusters.begin(), clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.zlo < b.zlo; });

  for (size_t ci = 0; ci < clusters.size(); ++ci) {
    const Cluster& cl = clusters[ci];
    ColourGeometries colour;
    for (auto [g, n] : counts[cl.color]) colour.ids.push_back(g), colour.count.push_back(n);
    const Stacking st = chooseStacking(cl, surfacesUnder(cl, out.objects, geoms, spec, o),
                                       underTool(out.effector, cl, spec, o), colour, geoms, o);
    LevelFits fits(cloud, cl, geoms, st.base.base == Base::kNothing, o);
    const size_t best = bestOrder(st.orders, st.baseZ(cl), geoms, fits);
    addLevels(cloud, cl, static_cast<int>(ci), st, st.orders[best], colour.ids, geoms, o, fits,
              &out.objects);
  }
  return out;
}

}  // namespace pegaso::vision
