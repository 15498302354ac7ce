#include "bench/acting.h"

#include "sim/arm_geometry.h"
#include "sim/truth.h"

namespace pegaso {

controller::PlannerOptions plannerOptionsFor(const sim::World& w) {
  (void)w;
  controller::PlannerOptions o;
  o.places.hover = sim::kApproachClearance;
  o.places.at_above = sim::kAtAbove;
  o.places.home_radius = sim::kHomeRadius;
  o.places.home.assign(sim::kHomePose.begin(), sim::kHomePose.end());
  return o;
}

controller::PlanningScene planningScene(const sim::World& w) {
  const mjModel* m = w.model();
  const mjData* d = w.data();
  controller::PlanningScene s;
  s.qpos.assign(d->qpos, d->qpos + m->nq);
  s.held = w.held();
  if (s.held >= 0) {
    // eq_data of the weld: anchor (3), body2's position (3) and quaternion (4) in body1's frame.
    const mjtNum* e = m->eq_data + mjNEQDATA * w.index().grasp_eq[s.held];
    s.held_offset.p = Eigen::Vector3d(e[3], e[4], e[5]);
    s.held_offset.R = Eigen::Quaterniond(e[6], e[7], e[8], e[9]).normalized().toRotationMatrix();
  }
  return s;
}

sim::ArmMotion toArmMotion(const controller::Motion& m, int payload) {
  sim::ArmMotion a;
  a.t = m.t;
  a.q = m.q;
  switch (m.after) {
    case controller::GripperCommand::kKeep:
      a.after = sim::GripperAction::kKeep;
      break;
    case controller::GripperCommand::kEngage:
      a.after = sim::GripperAction::kEngage;
      a.payload = payload;
      break;
    case controller::GripperCommand::kRelease:
      a.after = sim::GripperAction::kRelease;
      break;
  }
  return a;
}

}  // namespace pegaso
