#include "controller/planner/ik.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace pegaso::planner {

ArmModel::ArmModel(const mjModel* m, const std::string& ee_site)
    : m_(m), joints_(sim::hingeAndSlideJoints(m)), site_(sim::site(m, ee_site)) {
  if (site_.id < 0)
    throw std::invalid_argument("ArmModel: the model has no site '" + ee_site + "'");
  for (const sim::JointInfo& j : joints_) {
    lo_.push_back(j.limited ? j.lo : -M_PI);
    hi_.push_back(j.limited ? j.hi : M_PI);
  }
  if (joints_.empty()) throw std::invalid_argument("ArmModel: the model has no arm joint");
}

void ArmModel::clamp(Eigen::VectorXd& q) const {
  for (int j = 0; j < dof(); ++j) q[j] = std::clamp(q[j], lo_[j], hi_[j]);
}

Eigen::VectorXd ArmModel::armOf(const double* qpos) const {
  Eigen::VectorXd q(dof());
  for (int j = 0; j < dof(); ++j) q[j] = qpos[qposAdr(j)];
  return q;
}

void ArmModel::writeArm(const Eigen::VectorXd& q, double* qpos) const {
  for (int j = 0; j < dof(); ++j) qpos[qposAdr(j)] = q[j];
}

Eigen::Vector3d rotationError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  Eigen::AngleAxisd aa(b * a.transpose());
  return aa.angle() * aa.axis();
}

Ik::Ik(const ArmModel& arm, IkOptions options)
    : arm_(arm), o_(options), d_(sim::makeData(arm.model())) {}

void Ik::kinematics(const Eigen::VectorXd& q) {
  arm_.writeArm(q, d_->qpos);
  mj_kinematics(arm_.model(), d_.get());
  mj_comPos(arm_.model(), d_.get());
}

Pose Ik::forward(const Eigen::VectorXd& q) {
  kinematics(q);
  Pose p;
  const int s = arm_.site();
  p.p = Eigen::Map<const Eigen::Vector3d>(d_->site_xpos + 3 * s);
  p.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->site_xmat + 9 * s);
  return p;
}

bool Ik::descend(const Pose& t, const Eigen::VectorXd& bias, Eigen::VectorXd& q) {
  const mjModel* m = arm_.model();
  const int n = arm_.dof();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
  Eigen::MatrixXd J(6, n);
  Eigen::Matrix<double, 6, 1> e;
  const double l2 = o_.damping * o_.damping;
  for (int it = 0; it < o_.max_iterations; ++it, ++iterations_) {
    Pose p = forward(q);
    e.head<3>() = t.p - p.p;
    e.tail<3>() = rotationError(p.R, t.R);
    if (e.head<3>().norm() < o_.position_tolerance && e.tail<3>().norm() < o_.rotation_tolerance)
      return true;
    mj_jacSite(m, d_.get(), jp.data(), jr.data(), arm_.site());
    for (int j = 0; j < n; ++j) {
      J.col(j).head<3>() = jp.col(arm_.dofAdr(j));
      J.col(j).tail<3>() = jr.col(arm_.dofAdr(j));
    }
    // Damped pseudo-inverse step, plus a pull toward the bias in its null space.
    Eigen::MatrixXd JJt = J * J.transpose();
    JJt.diagonal().array() += l2;
    Eigen::MatrixXd Jpinv = J.transpose() * JJt.ldlt().solve(Eigen::MatrixXd::Identity(6, 6));
    Eigen::VectorXd dq = Jpinv * e;
    if (o_.null_gain > 0)
      dq += (Eigen::MatrixXd::Identity(n, n) - Jpinv * J) * (o_.null_gain * (bias - q));
    double big = dq.cwiseAbs().maxCoeff();
    if (big > o_.max_step) dq *= o_.max_step / big;
    q += dq;
    arm_.clamp(q);
  }
  return false;
}

std::optional<Eigen::VectorXd> Ik::solve(const Pose& target, const Eigen::VectorXd& seed) {
  iterations_ = 0;
  Eigen::VectorXd q = seed;
  arm_.clamp(q);
  if (descend(target, seed, q)) return q;
  std::mt19937_64 rng(o_.seed);
  std::optional<Eigen::VectorXd> best;
  double best_distance = 0;
  int found = 0;
  for (int r = 0; r < o_.restarts && found < o_.restart_solutions; ++r) {
    for (int j = 0; j < arm_.dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(arm_.lower(j), arm_.upper(j))(rng);
    if (!descend(target, seed, q)) continue;
    ++found;
    double distance = (q - seed).cwiseAbs().sum();
    if (!best || distance < best_distance) {
      best = q;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace pegaso::planner
