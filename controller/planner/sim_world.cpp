#include "controller/planner/sim_world.h"

#include "sim/arm_geometry.h"
#include "sim/truth.h"

namespace pegaso::planner {

PlannerOptions plannerOptionsFor(const sim::World& w) {
  (void)w;
  PlannerOptions o;
  o.places.hover = sim::kApproachClearance;
  o.places.at_above = sim::kAtAbove;
  o.places.home_radius = sim::kHomeRadius;
  o.places.home.assign(sim::kHomePose.begin(), sim::kHomePose.end());
  return o;
}

PlanningScene planningScene(const sim::World& w) {
  PlanningScene s;
  s.qpos = w.qpos();
  s.held = w.held();
  if (s.held >= 0) {
    const sim::LocalPose weld = w.graspOffset(s.held);
    const auto& [p, q] = weld;
    s.held_offset.p = Eigen::Vector3d(p[0], p[1], p[2]);
    s.held_offset.R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  }
  return s;
}

}  // namespace pegaso::planner
