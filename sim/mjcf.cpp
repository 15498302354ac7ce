#include "sim/mjcf.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "reasoning/text.h"
#include "sim/arm_geometry.h"
#include "sim/camera_fit.h"
#include "sim/layout.h"

namespace pegaso::sim {

extern const char* const kArmXmlText;

namespace {

// Numbers as MJCF text: nine significant digits, no exponent surprises.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string nums(const double* v, size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) {
    if (i) s += ' ';
    s += num(v[i]);
  }
  return s;
}

std::string nums(std::initializer_list<double> vs) { return nums(vs.begin(), vs.size()); }

std::string rgba(const Rgb& c) { return nums({c.r, c.g, c.b, 1}); }

// Names come from a scenario file: escape what XML attributes cannot hold.
std::string attr(const std::string& s) { return escapeXml(s); }

double colorDistance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) +
                   (a.b - b.b) * (a.b - b.b));
}

// The end effector's colour: near-black, or the first of a few dark
// alternatives that no payload comes close to.
Rgb eeColor(const Scenario& s) {
  const Rgb candidates[] = {{0.06, 0.06, 0.06}, {0.30, 0.05, 0.35}, {0.05, 0.25, 0.20}};
  Rgb best = candidates[0];
  double best_margin = -1;
  for (const Rgb& c : candidates) {
    double margin = 1e9;
    for (const auto& p : s.payloads) margin = std::min(margin, colorDistance(c, p.color));
    if (margin > 0.35) return c;
    if (margin > best_margin) best = c, best_margin = margin;
  }
  return best;
}

// Fixed surface colours, all unsaturated so payload colours stand out.
constexpr Rgb kArmColor{0.42, 0.44, 0.48};
constexpr Rgb kPalletColor{0.58, 0.49, 0.37};
constexpr Rgb kSlotColor{0.27, 0.23, 0.19};
constexpr Rgb kFloorColor{0.33, 0.34, 0.36};
constexpr double kPalletThickness = 0.10;
constexpr double kSlotLine = 0.005;    // width of a slot's outline
constexpr double kSlotHeight = 0.001;  // thickness of the outline strips
constexpr double kFovy = 45;           // degrees, both cameras
// Contact softness shared by every colliding geom: stiff enough that a
// tower of four sinks well under a millimetre, soft enough for dt = 2 ms.
constexpr const char* kContact = R"(solref="0.01 1" solimp="0.95 0.99 0.001")";

std::string shapeSize(const PayloadSpec& p) {
  switch (p.shape) {
    case Shape::kBox:
    case Shape::kEllipsoid:
      return nums({p.size[0], p.size[1], p.size[2]});
    case Shape::kCylinder:
      return nums({p.size[0], p.size[1]});
    case Shape::kSphere:
      return nums({p.size[0]});
  }
  return num(p.size[0]);
}

void assets(std::ostringstream& x, const Scenario& s) {
  auto material = [&](const std::string& name, const Rgb& c) {
    x << "    <material name=\"" << attr(name) << "\" rgba=\"" << rgba(c)
      << "\" specular=\"0\" shininess=\"0\" reflectance=\"0\"/>\n";
  };
  x << "  <asset>\n";
  material("arm_link", kArmColor);
  material("arm_ee", eeColor(s));
  material("pallet", kPalletColor);
  material("slot", kSlotColor);
  material("floor", kFloorColor);
  for (const auto& p : s.payloads) material(payloadName(p.name), p.color);
  x << "  </asset>\n";
}

void pallet(std::ostringstream& x, const Scenario& s) {
  const double px = s.pallet.at[0], py = s.pallet.at[1];
  x << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << num(-kPalletThickness)
    << "\" size=\"10 10 0.1\" material=\"floor\" " << kContact << "/>\n";
  x << "    <geom name=\"pallet\" type=\"box\" pos=\"" << nums({px, py, -kPalletThickness / 2})
    << "\" size=\"" << nums({s.pallet.size[0] / 2, s.pallet.size[1] / 2, kPalletThickness / 2})
    << "\" material=\"pallet\" friction=\"0.8 0.01 0.001\" " << kContact << "/>\n";
  for (const auto& l : s.landmarks) {
    const double lx = l.at[0], ly = l.at[1], hx = l.size[0], hy = l.size[1];
    x << "    <site name=\"" << attr(landmarkSiteName(l.name)) << "\" type=\"box\" pos=\""
      << nums({lx, ly, 0}) << "\" size=\"" << nums({hx, hy, kSlotHeight}) << "\" group=\"4\"/>\n";
    // The outline: four thin strips just inside the slot's edge, visual only.
    const double w = kSlotLine / 2, z = kSlotHeight / 2;
    const double strips[4][4] = {{lx, ly - hy + w, hx, w},
                                 {lx, ly + hy - w, hx, w},
                                 {lx - hx + w, ly, w, hy - 2 * w},
                                 {lx + hx - w, ly, w, hy - 2 * w}};
    for (int k = 0; k < 4; ++k)
      x << "    <geom name=\"slot_" << attr(l.name) << "_" << k << "\" type=\"box\" pos=\""
        << nums({strips[k][0], strips[k][1], z}) << "\" size=\""
        << nums({strips[k][2], strips[k][3], z})
        << "\" material=\"slot\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
}

void payloads(std::ostringstream& x, const Scenario& s, const std::vector<Vec3>& at) {
  for (size_t i = 0; i < s.payloads.size(); ++i) {
    const PayloadSpec& p = s.payloads[i];
    const std::string name = attr(payloadName(p.name));
    // Round geons roll on a single contact point: give them rolling friction.
    const bool round = p.shape == Shape::kSphere || p.shape == Shape::kEllipsoid;
    // The geon names of the scenario are MuJoCo's geom types.
    x << "    <body name=\"" << name << "\" pos=\"" << nums({at[i][0], at[i][1], at[i][2]})
      << "\">\n      <freejoint name=\"" << name << "\"/>\n"
      << "      <geom name=\"" << name << "\" type=\"" << shapeName(p.shape) << "\" size=\""
      << shapeSize(p) << "\" mass=\"" << num(p.mass) << "\" material=\"" << name << "\" condim=\""
      << (round ? 6 : 4) << "\" friction=\"" << (round ? "0.8 0.02 0.02" : "0.8 0.01 0.0001")
      << "\" " << kContact << "/>\n    </body>\n";
  }
}

// The centre of the points' bounding box: where a camera aims.
Vec3 boxCentre(const std::vector<Vec3>& points) {
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
}

void cameras(std::ostringstream& x, const Scenario& s, const RenderSpec& render) {
  // What both cameras must hold in view: the pallet's surface and, above
  // every slot, a tower of kArmReachHeight.
  std::vector<Vec3> points;
  const double hx = s.pallet.size[0] / 2, hy = s.pallet.size[1] / 2;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      points.push_back({s.pallet.at[0] + sx * hx, s.pallet.at[1] + sy * hy, 0});
      for (const auto& l : s.landmarks)
        points.push_back({l.at[0] + sx * l.size[0], l.at[1] + sy * l.size[1], kArmReachHeight});
    }
  // The side camera also shows the tool at home, grapple and all.
  std::vector<Vec3> side = points;
  for (double dz : {-0.06, 0.06}) side.push_back({kHomeTip[0], kHomeTip[1], kHomeTip[2] + dz});
  const double aspect = static_cast<double>(render.width) / std::max(1, render.height);
  const double deg = M_PI / 180;
  const struct {
    const char* name;
    Vec3 dir;
    const std::vector<Vec3>& points;
  } views[] = {
      {"top", {0, 0, 1}, points},
      // From the pallet's -y side, turned away from the arm, 40 degrees up.
      {"side",
       {std::cos(-62 * deg) * std::cos(40 * deg), std::sin(-62 * deg) * std::cos(40 * deg),
        std::sin(40 * deg)},
       side},
  };
  for (const auto& v : views) {
    CameraPose c = fitCamera(boxCentre(v.points), v.dir, kFovy * deg, aspect, v.points);
    x << "    <camera name=\"" << v.name << "\" mode=\"fixed\" fovy=\"" << num(kFovy) << "\" pos=\""
      << nums({c.pos[0], c.pos[1], c.pos[2]}) << "\" xyaxes=\""
      << nums({c.x[0], c.x[1], c.x[2], c.y[0], c.y[1], c.y[2]}) << "\"/>\n";
  }
}

}  // namespace

std::string payloadName(const std::string& p) { return "payload_" + p; }
std::string graspName(const std::string& p) { return "grasp_" + p; }
std::string landmarkSiteName(const std::string& l) { return "landmark_" + l; }

const std::string& armMjcf() {
  static const std::string text(kArmXmlText);
  return text;
}

std::string buildMjcf(const Scenario& s, const SimSpec& sim, const RenderSpec& render,
                      uint64_t seed) {
  const std::vector<Vec3> at = initialPositions(s, seed);
  const int offwidth = std::max(render.width, 1280), offheight = std::max(render.height, 960);
  std::ostringstream x;
  x << "<mujoco model=\"" << attr(s.name.empty() ? "pegaso" : s.name) << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"" << num(sim.timestep)
    << "\" jacobian=\"sparse\" cone=\"elliptic\" gravity=\""
    << nums({sim.gravity[0], sim.gravity[1], sim.gravity[2]})
    << "\">\n"
    // Flat faces on flat faces need several contact points to stand.
    << "    <flag multiccd=\"enable\"/>\n  </option>\n"
    // mjData holds an njmax x njmax matrix: room for ~150 contacts, no more.
    << "  <size nconmax=\"200\" njmax=\"800\" nstack=\"300000\"/>\n"
    << "  <statistic extent=\"2\" center=\"" << nums({s.pallet.at[0], s.pallet.at[1], 0.1})
    << "\"/>\n"
    << "  <visual>\n    <global offwidth=\"" << offwidth << "\" offheight=\"" << offheight
    << "\"/>\n    <quality shadowsize=\"2048\" offsamples=\"0\"/>\n"
    << "    <map znear=\"0.01\" zfar=\"5\"/>\n"
    << "    <headlight ambient=\"0.25 0.25 0.25\" diffuse=\"0.25 0.25 0.25\" specular=\"0 0 0\"/>\n"
    << "  </visual>\n";
  assets(x, s);
  x << "  <include file=\"" << kArmFile << "\"/>\n  <worldbody>\n"
    << "    <light name=\"overhead\" directional=\"true\" castshadow=\"true\" pos=\""
    << nums({s.pallet.at[0], s.pallet.at[1], 3})
    << "\" dir=\"0 0 -1\" diffuse=\"0.5 0.5 0.5\" specular=\"0 0 0\"/>\n";
  pallet(x, s);
  payloads(x, s, at);
  cameras(x, s, render);
  x << "  </worldbody>\n  <equality>\n";
  for (const auto& p : s.payloads)
    x << "    <weld name=\"" << attr(graspName(p.name)) << "\" body1=\"gripper\" body2=\""
      << attr(payloadName(p.name)) << "\" active=\"false\"/>\n";
  // The arm's joints come first in qpos (arm.xml is included before the
  // payloads), then each payload's free joint.
  const std::string home = nums(kHomePose.data(), kHomePose.size());
  x << "  </equality>\n  <keyframe>\n    <key name=\"initial\" qpos=\"" << home;
  for (const Vec3& p : at) x << " " << nums({p[0], p[1], p[2], 1, 0, 0, 0});
  x << "\" ctrl=\"" << home << "\"/>\n  </keyframe>\n</mujoco>\n";
  return x.str();
}

std::map<std::string, std::string> mjcfFiles(const Scenario& s, const SimSpec& sim,
                                             const RenderSpec& render, uint64_t seed) {
  return {{kWorldFile, buildMjcf(s, sim, render, seed)}, {kArmFile, armMjcf()}};
}

}  // namespace pegaso::sim
