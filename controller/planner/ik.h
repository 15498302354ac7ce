// Inverse kinematics of the arm on the MuJoCo model: damped least squares on
// mj_jacSite Jacobians, with random restarts.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/model_query.h"
#include "sim/mujoco_handles.h"

namespace pegaso::planner {

// A rigid pose in the world frame.
struct Pose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

// The arm inside a MuJoCo model as the planner sees it: every hinge or slide
// joint of the model (the payloads have free joints only), in model order,
// and the tool site. The model is borrowed and must outlive this.
class ArmModel {
 public:
  // Throws std::invalid_argument when the model has no such site or no joint.
  explicit ArmModel(const mjModel* m, const std::string& ee_site = "ee");

  const mjModel* model() const { return m_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const sim::JointInfo& joint(int j) const { return joints_[j]; }
  int qposAdr(int j) const { return joints_[j].qpos; }
  int dofAdr(int j) const { return joints_[j].dof; }
  double lower(int j) const { return lo_[j]; }
  double upper(int j) const { return hi_[j]; }
  int site() const { return site_.id; }
  // The tool site, and the body that carries it (the gripper).
  const sim::SiteInfo& toolSite() const { return site_; }
  int toolBody() const { return site_.body; }

  // Clamps q into the joint limits.
  void clamp(Eigen::VectorXd& q) const;
  // The arm part of a full qpos vector, and the reverse.
  Eigen::VectorXd armOf(const double* qpos) const;
  void writeArm(const Eigen::VectorXd& q, double* qpos) const;

 private:
  const mjModel* m_;
  std::vector<sim::JointInfo> joints_;
  std::vector<double> lo_, hi_;
  sim::SiteInfo site_;
};

struct IkOptions {
  double damping = 0.05;
  int max_iterations = 200;
  int restarts = 40;
  // Successful restarts gathered before keeping the one nearest the seed.
  int restart_solutions = 3;
  double position_tolerance = 5e-4;  // m
  double rotation_tolerance = 5e-3;  // rad
  double max_step = 0.25;            // rad per iteration, largest joint
  // Pull toward the seed in the (damped) Jacobian's null space, per
  // iteration. Off by default: with damping it fights convergence.
  double null_gain = 0.0;
  uint64_t seed = 1;
};

// One solver with its own mjData; not thread-safe, cheap to make one per thread.
class Ik {
 public:
  explicit Ik(const ArmModel& arm, IkOptions options = {});

  // The tool pose at arm configuration q.
  Pose forward(const Eigen::VectorXd& q);
  // A configuration with the tool at `target` within the tolerances: first
  // from `seed`, then from random restarts (a generator seeded by the options,
  // so one call always gives one answer). nullopt when none converged.
  std::optional<Eigen::VectorXd> solve(const Pose& target, const Eigen::VectorXd& seed);
  // Iterations spent by the last solve, restarts included.
  int lastIterations() const { return iterations_; }

 private:
  // Damped least squares from q toward t; true when within tolerance.
  bool descend(const Pose& t, const Eigen::VectorXd& bias, Eigen::VectorXd& q);
  void kinematics(const Eigen::VectorXd& q);

  const ArmModel& arm_;
  IkOptions o_;
  sim::DataPtr d_;
  int iterations_ = 0;
};

// The rotation taking frame a to frame b, as a rotation vector (world frame).
Eigen::Vector3d rotationError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace pegaso::planner
