#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/mjcf.h"

namespace pegaso::sim {

World::World(const Scenario& s, const SimSpec& sim, const RenderSpec& render, uint64_t seed)
    : domain_(Domain::fromScenario(s)), mjcf_(buildMjcf(s, sim, render, seed)) {
  installMujocoHooks();
  model_ = loadModel({{kWorldFile, mjcf_}, {kArmFile, armMjcf()}}, kWorldFile);
  data_ = makeData(model_.get());
  index_ = indexModel(model_.get(), domain_);
  // The keyframe lists the arm first, then the payloads: check the compiler
  // laid qpos out that way before trusting it.
  for (int i = 0; i < kArmJoints; ++i)
    if (index_.arm_qpos[i] != i) throw std::logic_error("arm joints are not first in qpos");
  for (int x = 0; x < domain_.numPayloads(); ++x) {
    int joint = model_->body_jntadr[index_.payload_body[x]];
    if (model_->jnt_qposadr[joint] != kArmJoints + 7 * x)
      throw std::logic_error("payload free joints are not in scenario order");
  }
  mj_resetDataKeyframe(model_.get(), data_.get(), mj_name2id(model_.get(), mjOBJ_KEY, "initial"));
  mj_forward(model_.get(), data_.get());
  index_.places.home_ee = eePosition();
  for (int j = 0; j < kArmJoints; ++j) bias_[j] = data_->qfrc_bias[index_.arm_dof[j]];
  if (sim.sleep) sleeper_ = std::make_unique<Sleeper>(model_.get(), index_);
}

World::World(const World& o)
    : domain_(o.domain_),
      mjcf_(o.mjcf_),
      model_(mj_copyModel(nullptr, o.model_.get())),
      index_(o.index_),
      bias_(o.bias_),
      scratch_(o.scratch_),
      jacobian_(o.jacobian_),
      sleeper_(o.sleeper_ ? std::make_unique<Sleeper>(*o.sleeper_) : nullptr),
      steps_(o.steps_) {
  if (!model_) throw MujocoError("the model could not be copied");
  data_ = makeData(model_.get());
  mj_copyData(data_.get(), model_.get(), o.data_.get());
}

void World::advance(int n) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // The compensation of each step is the bias mj_step computed for the
  // state before the previous one (a 2 ms lag), never the one mj_forward
  // in sync() recomputes: how steps are split, and whether sync() runs in
  // between, does not change physics.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kArmJoints; ++j) d->qfrc_applied[index_.arm_dof[j]] = bias_[j];
    if (sleeper_) sleeper_->beforeStep(m, d);
    mj_step(m, d);
    if (sleeper_) sleeper_->afterStep(m, d, held());
    for (int j = 0; j < kArmJoints; ++j) bias_[j] = d->qfrc_bias[index_.arm_dof[j]];
    addHeldLoad();
    ++steps_;
    if (watcher_) watcher_(*this);
  }
}

int World::heldJacobians() {
  const int x = held();
  if (x == State::kNone) return -1;
  const mjModel* m = model_.get();
  const int b = index_.payload_body[x];
  jacobian_.resize(6 * static_cast<size_t>(m->nv));
  mj_jac(m, data_.get(), jacobian_.data(), jacobian_.data() + 3 * m->nv, data_->xipos + 3 * b,
         index_.gripper_body);
  return b;
}

void World::addHeldLoad() {
  // The weight of the held payload at its centre of mass, carried through
  // the gripper: Jp^T (-m g) on the arm's joints (poses as mj_step computed
  // them).
  const int b = heldJacobians();
  if (b < 0) return;
  const mjModel* m = model_.get();
  for (int j = 0; j < kArmJoints; ++j) {
    const int v = index_.arm_dof[j];
    for (int k = 0; k < 3; ++k)
      bias_[j] -= jacobian_[k * m->nv + v] * m->body_mass[b] * m->opt.gravity[k];
  }
}

void World::addHeldInertia(const std::vector<mjtNum>& acc, std::vector<mjtNum>& force) {
  // The held payload moves with the gripper: at its centre of mass it
  // accelerates by a = Jp acc and turns by alpha = Jr acc, which takes the
  // force m a and the torque I alpha (I in the world frame) from the arm.
  const int b = heldJacobians();
  if (b < 0) return;
  const mjModel* m = model_.get();
  const mjtNum* jp = jacobian_.data();
  const mjtNum* jr = jp + 3 * m->nv;
  mjtNum a[3] = {0, 0, 0}, alpha[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < kArmJoints; ++j) {
      a[k] += jp[k * m->nv + index_.arm_dof[j]] * acc[index_.arm_dof[j]];
      alpha[k] += jr[k * m->nv + index_.arm_dof[j]] * acc[index_.arm_dof[j]];
    }
  // I alpha = R diag(inertia) R^T alpha, R the body's principal axes.
  const mjtNum* R = data_->ximat + 9 * b;
  mjtNum local[3], torque[3];
  mju_mulMatTVec(local, R, alpha, 3, 3);
  for (int k = 0; k < 3; ++k) local[k] *= m->body_inertia[3 * b + k];
  mju_mulMatVec(torque, R, local, 3, 3);
  for (int j = 0; j < kArmJoints; ++j) {
    const int v = index_.arm_dof[j];
    for (int k = 0; k < 3; ++k)
      force[v] += jp[k * m->nv + v] * m->body_mass[b] * a[k] + jr[k * m->nv + v] * torque[k];
  }
}

void World::sync() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // mj_forward rewrites the solver's warm start and renormalises the free
  // joints' quaternions in qpos (MuJoCo 2.2.2), which the next mj_step does
  // again, not bit for bit idempotently: keep both as mj_step left them.
  scratch_.assign(d->qacc_warmstart, d->qacc_warmstart + m->nv);
  scratch_.insert(scratch_.end(), d->qpos, d->qpos + m->nq);
  mj_forward(m, d);
  std::copy_n(scratch_.begin(), m->nv, d->qacc_warmstart);
  std::copy_n(scratch_.begin() + m->nv, m->nq, d->qpos);
}

bool World::unstable() const {
  // MuJoCo resets the data to the model's qpos0 after a bad position,
  // velocity or acceleration, and only its warning counters keep the news.
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_CONTACTFULL,
                mjWARN_CNSTRFULL, mjWARN_INERTIA})
    if (data_->warning[w].number > 0) return true;
  for (int i = 0; i < model_->nq; ++i)
    if (!std::isfinite(data_->qpos[i])) return true;
  return false;
}

std::array<double, kArmJoints> World::armQpos() const {
  std::array<double, kArmJoints> q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = data_->qpos[index_.arm_qpos[i]];
  return q;
}

void World::setArmTarget(const std::array<double, kArmJoints>& q) {
  for (int i = 0; i < kArmJoints; ++i) data_->ctrl[index_.arm_actuator[i]] = q[i];
}

void World::teleportArm(const std::array<double, kArmJoints>& q) {
  for (int i = 0; i < kArmJoints; ++i) {
    data_->qpos[index_.arm_qpos[i]] = q[i];
    data_->qvel[index_.arm_dof[i]] = 0;
  }
  setArmTarget(q);
  mj_forward(model_.get(), data_.get());
  for (int j = 0; j < kArmJoints; ++j) bias_[j] = data_->qfrc_bias[index_.arm_dof[j]];
  addHeldLoad();
}

void World::engageGrasp(int x) {
  releaseGrasp();
  mjModel* m = model_.get();
  if (sleeper_) sleeper_->wakePayload(m, x);
  const mjData* d = data_.get();
  const int g = index_.gripper_body, p = index_.payload_body.at(x), eq = index_.grasp_eq[x];
  // eq_data of a weld: anchor (3), then the pose of body2 in body1's frame
  // (position 3, quaternion 4), then the torque scale.
  mjtNum gq_inv[4], rel_q[4], dp[3];
  mju_negQuat(gq_inv, d->xquat + 4 * g);
  mju_mulQuat(rel_q, gq_inv, d->xquat + 4 * p);
  mju_sub3(dp, d->xpos + 3 * p, d->xpos + 3 * g);
  mjtNum* data = m->eq_data + mjNEQDATA * eq;
  mju_zero3(data);
  mju_rotVecQuat(data + 3, dp, gq_inv);
  mju_copy4(data + 6, rel_q);
  m->eq_active[eq] = 1;
}

void World::releaseGrasp() {
  for (int eq : index_.grasp_eq) model_->eq_active[eq] = 0;
}

int World::held() const {
  for (int x = 0; x < domain_.numPayloads(); ++x)
    if (model_->eq_active[index_.grasp_eq[x]]) return x;
  return State::kNone;
}

LocalPose World::graspOffset(int x) const {
  return weldRelativePose(model_.get(), index_.grasp_eq.at(x));
}

std::vector<double> World::qpos() const {
  return std::vector<double>(data_->qpos, data_->qpos + model_->nq);
}

Vec3 World::eePosition() const {
  const mjtNum* p = data_->site_xpos + 3 * index_.ee_site;
  return {p[0], p[1], p[2]};
}

std::array<double, 7> World::payloadPose(int x) const {
  const int b = index_.payload_body[x];
  const mjtNum* p = data_->xpos + 3 * b;
  const mjtNum* q = data_->xquat + 4 * b;
  return {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
}

PayloadExtent World::payloadExtent(int x) const {
  return sim::payloadExtent(model_.get(), data_.get(), index_, x);
}

Vec3 World::preGraspPosition(PlaceId y) const {
  if (domain_.isPayload(y)) {
    PayloadExtent e = payloadExtent(y);
    return {e.centre[0], e.centre[1], e.top + kApproachClearance};
  }
  if (domain_.isLandmark(y)) {
    const Region& l = index_.places.landmarks[y - domain_.numPayloads()];
    return {l.x, l.y, index_.places.pallet_top + kApproachClearance};
  }
  if (y == domain_.l0()) return index_.places.home_ee;
  throw std::invalid_argument("preGraspPosition: not a payload, landmark or l0");
}

State World::trueState() const {
  if (!sleeper_ || sleeper_->asleepCount() == 0)
    return readState(model_.get(), data_.get(), index_, domain_);
  // The contacts as if nothing slept; the next step computes its own again.
  sleeper_->asleepCollide(model_.get(), true);
  mj_collision(model_.get(), data_.get());
  State s = readState(model_.get(), data_.get(), index_, domain_);
  sleeper_->asleepCollide(model_.get(), false);
  return s;
}

}  // namespace pegaso::sim
