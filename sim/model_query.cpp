#include "sim/model_query.h"

#include <stdexcept>

namespace pegaso::sim {
namespace {

std::array<double, 3> vec3(const mjtNum* v) { return {v[0], v[1], v[2]}; }
std::array<double, 4> quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }

int require(const mjModel* m, int type, const std::string& what, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("model has no " + what + " '" + name + "'");
  return id;
}

}  // namespace

std::vector<JointInfo> hingeAndSlideJoints(const mjModel* m) {
  std::vector<JointInfo> out;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    JointInfo i;
    i.id = j;
    i.body = m->jnt_bodyid[j];
    i.slide = m->jnt_type[j] == mjJNT_SLIDE;
    i.limited = m->jnt_limited[j];
    i.qpos = m->jnt_qposadr[j];
    i.dof = m->jnt_dofadr[j];
    i.lo = m->jnt_range[2 * j];
    i.hi = m->jnt_range[2 * j + 1];
    i.pos = vec3(m->jnt_pos + 3 * j);
    out.push_back(i);
  }
  return out;
}

std::vector<BodyInfo> bodies(const mjModel* m) {
  std::vector<BodyInfo> out(m->nbody);
  for (int b = 0; b < m->nbody; ++b) {
    out[b].parent = m->body_parentid[b];
    out[b].pos = vec3(m->body_pos + 3 * b);
    for (int k = 0; k < m->body_jntnum[b]; ++k)
      (m->jnt_type[m->body_jntadr[b] + k] == mjJNT_FREE ? out[b].free : out[b].hinge_or_slide) =
          true;
  }
  return out;
}

std::vector<GeomInfo> geoms(const mjModel* m) {
  std::vector<GeomInfo> out(m->ngeom);
  for (int g = 0; g < m->ngeom; ++g) {
    GeomInfo& i = out[g];
    i.id = g;
    i.body = m->geom_bodyid[g];
    i.type = m->geom_type[g];
    i.size = vec3(m->geom_size + 3 * g);
    i.local = {vec3(m->geom_pos + 3 * g), quat(m->geom_quat + 4 * g)};
    i.rbound = m->geom_rbound[g];
    i.collides = m->geom_contype[g] || m->geom_conaffinity[g];
  }
  return out;
}

SiteInfo site(const mjModel* m, const std::string& name) {
  SiteInfo s;
  s.id = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (s.id < 0) return s;
  s.body = m->site_bodyid[s.id];
  s.local = {vec3(m->site_pos + 3 * s.id), quat(m->site_quat + 4 * s.id)};
  return s;
}

std::vector<double> referenceQpos(const mjModel* m) {
  return std::vector<double>(m->qpos0, m->qpos0 + m->nq);
}

int bodyQposAdr(const mjModel* m, int body) { return m->jnt_qposadr[m->body_jntadr[body]]; }

LocalPose weldRelativePose(const mjModel* m, int eq) {
  // eq_data of a weld: anchor (3), body2's position (3) and quaternion (4) in body1's frame.
  const mjtNum* e = m->eq_data + mjNEQDATA * eq;
  return {vec3(e + 3), quat(e + 6)};
}

Rgb materialRgb(const mjModel* m, const std::string& name) {
  const float* c = m->mat_rgba + 4 * require(m, mjOBJ_MATERIAL, "material", name);
  return {c[0], c[1], c[2]};
}

std::array<double, 3> geomSize(const mjModel* m, const std::string& name) {
  return vec3(m->geom_size + 3 * require(m, mjOBJ_GEOM, "geom", name));
}

}  // namespace pegaso::sim
