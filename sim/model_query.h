// Named reads of a compiled model, for the layers above sim/ (the planner,
// the bench): its joints, bodies, geoms and sites as plain data, a
// material's colour, a geom's size, a weld's relative pose. Nothing above
// sim/ indexes mjModel's arrays itself.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "reasoning/scenario.h"

namespace pegaso::sim {

// A pose in some parent frame: position and unit quaternion (w, x, y, z),
// as MuJoCo stores them.
struct LocalPose {
  std::array<double, 3> pos{};
  std::array<double, 4> quat{1, 0, 0, 0};
};

// A hinge or slide joint: its ids, addresses in qpos and qvel, and range
// (when `limited`).
struct JointInfo {
  int id = -1, body = -1;
  bool slide = false, limited = false;
  int qpos = -1, dof = -1;
  double lo = 0, hi = 0;
  std::array<double, 3> pos{};  // the anchor in its body's frame
};

// A body of the tree: its parent, what joints move it, its origin in the parent's frame.
struct BodyInfo {
  int parent = 0;
  bool hinge_or_slide = false, free = false;
  std::array<double, 3> pos{};
};

// A geom: its body, shape (mjtGeom), MuJoCo's size parameters, pose in its
// body's frame, bounding-sphere radius, and whether it takes part in contacts.
struct GeomInfo {
  int id = -1, body = -1, type = mjGEOM_NONE;
  std::array<double, 3> size{};
  LocalPose local;
  double rbound = 0;
  bool collides = false;
};

// A site: its body and pose in the body's frame.
struct SiteInfo {
  int id = -1, body = -1;
  LocalPose local;
};

// Every hinge and slide joint, in model order.
std::vector<JointInfo> hingeAndSlideJoints(const mjModel* m);
// Every body, in model order (0 is the world).
std::vector<BodyInfo> bodies(const mjModel* m);
// Every geom, in model order.
std::vector<GeomInfo> geoms(const mjModel* m);
// The site named `name`; id -1 when there is none.
SiteInfo site(const mjModel* m, const std::string& name);
// The model's qpos0 (its reference configuration).
std::vector<double> referenceQpos(const mjModel* m);
// The qpos address of the first joint of `body` (a payload's free joint).
int bodyQposAdr(const mjModel* m, int body);
// The relative pose weld `eq` holds: body2 in body1's frame.
LocalPose weldRelativePose(const mjModel* m, int eq);
// The colour of material `name` (throws std::logic_error when there is none).
Rgb materialRgb(const mjModel* m, const std::string& name);
// MuJoCo's size parameters of geom `name` (throws std::logic_error when there is none).
std::array<double, 3> geomSize(const mjModel* m, const std::string& name);

}  // namespace pegaso::sim
