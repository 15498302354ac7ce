#include "sim/executor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace pegaso::sim {

namespace {

// The reference and its slope at time t, by linear interpolation.
void reference(const ArmMotion& m, double t, std::array<double, kArmJoints>& q,
               std::array<double, kArmJoints>& dq) {
  auto it = std::upper_bound(m.t.begin(), m.t.end(), t);
  size_t i = static_cast<size_t>(it - m.t.begin());
  if (i == 0 || i >= m.t.size()) {
    const auto& end = i == 0 ? m.q.front() : m.q.back();
    std::copy(end.begin(), end.end(), q.begin());
    dq.fill(0.0);
    return;
  }
  const double span = m.t[i] - m.t[i - 1];
  const double w = span > 0 ? (t - m.t[i - 1]) / span : 1.0;
  for (int j = 0; j < kArmJoints; ++j) {
    q[j] = m.q[i - 1][j] + w * (m.q[i][j] - m.q[i - 1][j]);
    dq[j] = span > 0 ? (m.q[i][j] - m.q[i - 1][j]) / span : 0.0;
  }
}

// The reference's acceleration at t: a central difference over h.
void curvature(const ArmMotion& m, double t, double h, std::array<double, kArmJoints>& qdd) {
  std::array<double, kArmJoints> before, at, after, slope;
  reference(m, t - h, before, slope);
  reference(m, t, at, slope);
  reference(m, t + h, after, slope);
  for (int j = 0; j < kArmJoints; ++j) qdd[j] = (after[j] - 2 * at[j] + before[j]) / (h * h);
}

// The largest row sum of |M| of each arm joint (its inertia and its coupling
// to the others) over a grid of the shoulder, elbow and wrist angles.
std::array<double, kArmJoints> inertiaBound(const mjModel* m,
                                            const std::array<int, kArmJoints>& dof) {
  DataPtr d = makeData(m);
  std::vector<mjtNum> M(static_cast<size_t>(m->nv) * m->nv);
  std::array<double, kArmJoints> bound{};
  const double angles[] = {-M_PI / 2, 0.0, M_PI / 2};
  for (double shoulder : angles)
    for (double elbow : angles)
      for (double wrist : angles) {
        mj_resetData(m, d.get());
        d->qpos[m->jnt_qposadr[m->dof_jntid[dof[1]]]] = shoulder;
        d->qpos[m->jnt_qposadr[m->dof_jntid[dof[3]]]] = elbow;
        d->qpos[m->jnt_qposadr[m->dof_jntid[dof[5]]]] = wrist;
        mj_kinematics(m, d.get());
        mj_comPos(m, d.get());
        mj_crb(m, d.get());
        mj_fullM(m, M.data(), d->qM);
        for (int j = 0; j < kArmJoints; ++j) {
          double row = 0;
          for (int i = 0; i < kArmJoints; ++i) row += std::abs(M[dof[j] * m->nv + dof[i]]);
          bound[j] = std::max(bound[j], row);
        }
      }
  return bound;
}

}  // namespace

DriveLimits driveLimits(const mjModel* m) {
  std::array<int, kArmJoints> dof{}, actuator{};
  for (int j = 0; j < kArmJoints; ++j) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, kArmJointNames[j]);
    actuator[j] = mj_name2id(m, mjOBJ_ACTUATOR, kArmJointNames[j]);
    if (joint < 0 || actuator[j] < 0)
      throw std::logic_error(std::string("driveLimits: no joint or actuator ") + kArmJointNames[j]);
    dof[j] = m->jnt_dofadr[joint];
  }
  const std::array<double, kArmJoints> inertia = inertiaBound(m, dof);
  DriveLimits out;
  for (int j = 0; j < kArmJoints; ++j) {
    const mjtNum* range = m->actuator_forcerange + 2 * actuator[j];
    const double force = m->actuator_forcelimited[actuator[j]]
                             ? std::min(std::abs(range[0]), std::abs(range[1]))
                             : std::numeric_limits<double>::infinity();
    out.velocity[j] = 0.8 * force / std::max(m->dof_damping[dof[j]], 1e-9);
    out.acceleration[j] = 0.6 * force / std::max(inertia[j], 1e-9);
  }
  return out;
}

namespace {

// Follows m's reference to its end: ctrl = q + (damping dq + M qdd) / kp,
// the torque the reference needs (gravity is compensated by the world), with
// M the joint-space inertia of the arm as the last step left it and of the
// payload it holds.
void follow(World& w, const ArmMotion& m, const TrackingOptions& o, TrackingResult& r) {
  const mjModel* mm = w.model();
  const ModelIndex& ix = w.index();
  std::array<double, kArmJoints> lead, gain;  // damping / kp, and 1 / kp, per joint
  for (int j = 0; j < kArmJoints; ++j) {
    gain[j] = 1 / mm->actuator_gainprm[mjNGAIN * ix.arm_actuator[j]];
    lead[j] = mm->dof_damping[ix.arm_dof[j]] * gain[j];
  }
  const double period = o.control_period * mm->opt.timestep;
  std::array<double, kArmJoints> q, dq, qdd, ctrl;
  std::vector<mjtNum> acc(mm->nv, 0.0), force(mm->nv, 0.0);
  for (double t = 0; t < m.t.back(); t += period) {
    const double mid = t + 0.5 * period;
    reference(m, mid, q, dq);
    curvature(m, mid, period, qdd);
    for (int j = 0; j < kArmJoints; ++j) acc[ix.arm_dof[j]] = qdd[j];
    mj_mulM(mm, w.data(), force.data(), acc.data());
    w.addHeldInertia(acc, force);
    for (int j = 0; j < kArmJoints; ++j)
      ctrl[j] = q[j] + lead[j] * dq[j] + gain[j] * force[ix.arm_dof[j]];
    w.setArmTarget(ctrl);
    w.advance(o.control_period);  // only joint values are read until the end
    r.steps += o.control_period;
    reference(m, t + period, q, dq);
    for (int j = 0; j < kArmJoints; ++j)
      r.largest_error = std::max(r.largest_error, std::abs(w.data()->qpos[ix.arm_qpos[j]] - q[j]));
  }
}

// Holds m's last waypoint until the arm is there and at rest, or max_hold.
void settle(World& w, const ArmMotion& m, const TrackingOptions& o, TrackingResult& r) {
  const ModelIndex& ix = w.index();
  std::array<double, kArmJoints> q;
  std::copy(m.q.back().begin(), m.q.back().end(), q.begin());
  w.setArmTarget(q);
  const int max_hold = static_cast<int>(std::ceil(o.max_hold / w.timestep()));
  auto error = [&] {
    double e = 0, v = 0;
    for (int j = 0; j < kArmJoints; ++j) {
      e = std::max(e, std::abs(w.data()->qpos[ix.arm_qpos[j]] - q[j]));
      v = std::max(v, std::abs(w.data()->qvel[ix.arm_dof[j]]));
    }
    r.final_error = e;
    return e <= o.tolerance && v <= o.velocity;
  };
  int held = 0;
  while (!error()) {
    if (held >= max_hold) {
      r.converged = false;
      break;
    }
    w.advance(o.control_period);
    held += o.control_period;
  }
  r.steps += held;
}

}  // namespace

TrackingResult track(World& w, const ArmMotion& m, const TrackingOptions& o) {
  if (m.t.size() != m.q.size() || m.t.empty())
    throw std::invalid_argument("track: a motion needs one time per waypoint");
  for (const auto& q : m.q)
    if (q.size() != static_cast<size_t>(kArmJoints))
      throw std::invalid_argument("track: a waypoint needs seven joint values");
  TrackingResult r;
  follow(w, m, o, r);
  settle(w, m, o, r);
  w.sync();
  if (m.after == GripperAction::kEngage) w.engageGrasp(m.payload);
  if (m.after == GripperAction::kRelease) {
    w.releaseGrasp();
    r.steps += hold(w, o.release_time);
  }
  return r;
}

int hold(World& w, double seconds) {
  const int n = static_cast<int>(std::ceil(seconds / w.model()->opt.timestep));
  if (n > 0) w.step(n);
  return std::max(n, 0);
}

}  // namespace pegaso::sim
