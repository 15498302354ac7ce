#include "sim/executor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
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

}  // namespace

TrackingResult track(World& w, const ArmMotion& m, const TrackingOptions& o) {
  if (m.t.size() != m.q.size() || m.t.empty())
    throw std::invalid_argument("track: a motion needs one time per waypoint");
  for (const auto& q : m.q)
    if (q.size() != static_cast<size_t>(kArmJoints))
      throw std::invalid_argument("track: a waypoint needs seven joint values");
  const mjModel* mm = w.model();
  const ModelIndex& ix = w.index();
  std::array<double, kArmJoints> lead, gain;  // damping / kp, and 1 / kp, per joint
  for (int j = 0; j < kArmJoints; ++j) {
    gain[j] = 1 / mm->actuator_gainprm[mjNGAIN * ix.arm_actuator[j]];
    lead[j] = mm->dof_damping[ix.arm_dof[j]] * gain[j];
  }
  const double dt = mm->opt.timestep, period = o.control_period * dt;
  TrackingResult r;
  std::array<double, kArmJoints> q, dq, qdd, ctrl;
  std::vector<mjtNum> acc(mm->nv, 0.0), force(mm->nv, 0.0);
  // Along the motion: ctrl = q + (damping dq + M qdd) / kp, the torque the
  // reference needs (gravity is compensated by the world), with M the
  // joint-space inertia of the arm as the last step left it.
  for (double t = 0; t < m.t.back(); t += period) {
    const double mid = t + 0.5 * period;
    reference(m, mid, q, dq);
    curvature(m, mid, period, qdd);
    for (int j = 0; j < kArmJoints; ++j) acc[ix.arm_dof[j]] = qdd[j];
    mj_mulM(mm, w.data(), force.data(), acc.data());
    for (int j = 0; j < kArmJoints; ++j)
      ctrl[j] = q[j] + lead[j] * dq[j] + gain[j] * force[ix.arm_dof[j]];
    w.setArmTarget(ctrl);
    w.advance(o.control_period);  // only joint values are read until the end
    r.steps += o.control_period;
  }
  // Hold at the end until the arm is there and at rest.
  std::copy(m.q.back().begin(), m.q.back().end(), q.begin());
  w.setArmTarget(q);
  const int max_hold = static_cast<int>(std::ceil(o.max_hold / dt));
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
