#include "controller/planner/planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/truth.h"

namespace pegaso::planner {

namespace {

Eigen::Matrix3d rz(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix(); }

// The largest height above its centre that a payload's shape reaches when turned by R.
double upperExtent(const PayloadSpec& p, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d up = R.transpose() * Eigen::Vector3d::UnitZ();  // world z in body axes
  switch (p.shape) {
    case Shape::kBox:
      return std::abs(up.x()) * p.size[0] + std::abs(up.y()) * p.size[1] +
             std::abs(up.z()) * p.size[2];
    case Shape::kCylinder:
      return std::abs(up.z()) * p.size[1] +
             std::sqrt(std::max(0.0, 1 - up.z() * up.z())) * p.size[0];
    case Shape::kSphere:
      return p.size[0];
    case Shape::kEllipsoid:
      return std::sqrt(std::pow(up.x() * p.size[0], 2) + std::pow(up.y() * p.size[1], 2) +
                       std::pow(up.z() * p.size[2], 2));
  }
  return p.size[0];
}

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// The angle nearest `near` among a + k * step.
double nearestTurn(double a, double step, double near) {
  return a + step * std::round((near - a) / step);
}

CollisionOptions withHome(CollisionOptions o, const std::vector<double>& home) {
  o.design_poses.push_back(home);
  return o;
}

}  // namespace

Eigen::Matrix3d toolDownRotation(double yaw) {
  return rz(yaw) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
}

Planner::Planner(const mjModel* m, const Scenario& scenario, PlannerOptions options)
    : m_(m),
      scenario_(scenario),
      domain_(Domain::fromScenario(scenario)),
      o_(std::move(options)),
      arm_(m),
      ik_(arm_, o_.ik),
      collision_(arm_, withHome(o_.collision, o_.places.home)) {
  payload_body_ = sim::indexModel(m, domain_).payload_body;
  for (int b : payload_body_) payload_qpos_.push_back(sim::bodyQposAdr(m, b));
  double largest = 0;
  for (const auto& p : scenario_.payloads)
    largest = std::max(largest, std::hypot(p.size[0], p.size[1], p.size[2]));
  reach_plain_ = collision_.jointReach(0.0);
  // A held payload's points: within the tool length plus its own size.
  const double tool = Eigen::Map<const Eigen::Vector3d>(arm_.toolSite().local.pos.data()).norm();
  reach_held_ = collision_.jointReach(tool + 2 * largest);
  if (static_cast<int>(o_.places.home.size()) != arm_.dof())
    throw std::invalid_argument("Planner: the home configuration needs one value per arm joint");
  home_ = Eigen::Map<const Eigen::VectorXd>(o_.places.home.data(), arm_.dof());
  // Motions as fast as the executor can track them, no faster.
  if (o_.timing.joint_velocity.empty() && o_.timing.joint_acceleration.empty()) {
    const sim::DriveLimits drive = sim::driveLimits(m);
    o_.timing.joint_velocity.assign(drive.velocity.begin(), drive.velocity.end());
    o_.timing.joint_acceleration.assign(drive.acceleration.begin(), drive.acceleration.end());
  }
  yaw_offset_ = yawOf(toolPose(home_).R) - home_[0];
}

Pose Planner::toolPose(const Eigen::VectorXd& q) { return ik_.forward(q); }

std::optional<Eigen::VectorXd> Planner::solveIk(const Pose& target, const Eigen::VectorXd& seed) {
  return ik_.solve(target, seed);
}

Pose Planner::payloadPose(int x, const PlanningScene& scene) const {
  const double* q = scene.qpos.data() + payload_qpos_[x];
  Pose p;
  p.p = Eigen::Vector3d(q[0], q[1], q[2]);
  p.R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return p;
}

double Planner::topOf(PlaceId y, const PlanningScene& scene) const {
  if (!domain_.isPayload(y)) return 0.0;  // the pallet's surface
  Pose p = payloadPose(y, scene);
  return p.p.z() + upperExtent(scenario_.payloads[y], p.R);
}

double Planner::extentOf(int x, const Eigen::Matrix3d& R) const {
  return upperExtent(scenario_.payloads[x], R);
}

double Planner::highestTop(const PlanningScene& scene, int except) const {
  double top = 0.0;
  for (int x = 0; x < domain_.numPayloads(); ++x)
    if (x != except && x != scene.held) top = std::max(top, topOf(x, scene));
  return top;
}

double Planner::graspYaw(int x, const PlanningScene& scene) const {
  Pose p = payloadPose(x, scene);
  double natural = std::atan2(p.p.y(), p.p.x()) + yaw_offset_;
  bool round = scenario_.payloads[x].shape != Shape::kBox;
  return round ? natural : nearestTurn(yawOf(p.R), M_PI / 2, natural);
}

Pose Planner::toolDown(const Eigen::Vector3d& p, double yaw) const {
  return Pose{p, toolDownRotation(yaw)};
}

Pose Planner::placePose(PlaceId y, const PlanningScene& scene) {
  if (y == domain_.l0()) return toolPose(home_);
  const double hover = o_.places.hover;
  if (domain_.isPayload(y)) {
    Pose p = payloadPose(y, scene);
    return toolDown({p.p.x(), p.p.y(), topOf(y, scene) + hover}, graspYaw(y, scene));
  }
  const LandmarkSpec& l = scenario_.landmarks[y - domain_.numPayloads()];
  return toolDown({l.at[0], l.at[1], hover}, std::atan2(l.at[1], l.at[0]) + yaw_offset_);
}

bool Planner::segmentCollides(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              const CollisionScene& scene, int* checks, bool with_start) {
  const auto& reach = scene.held_body >= 0 ? reach_held_ : reach_plain_;
  double travel = 0;
  for (int j = 0; j < arm_.dof(); ++j) travel += std::abs(b[j] - a[j]) * reach[j];
  const int n = std::max(1, static_cast<int>(std::ceil(travel / o_.max_link_step)));
  for (int i = with_start ? 0 : 1; i <= n; ++i) {
    if (checks) ++*checks;
    if (collision_.collides(a + (b - a) * (static_cast<double>(i) / n), scene)) return true;
  }
  return false;
}

std::optional<std::vector<Eigen::VectorXd>> Planner::transit(const Eigen::VectorXd& from,
                                                             const Eigen::Vector3d& to, double yaw,
                                                             double z_travel, int* iterations) {
  Pose start = toolPose(from);
  std::vector<Eigen::VectorXd> keys{from};
  Eigen::VectorXd seed = from;
  if (start.p.z() < z_travel - 1e-3) {
    auto up = solveIk(toolDown({start.p.x(), start.p.y(), z_travel}, yawOf(start.R)), seed);
    *iterations += ik_.lastIterations();
    if (!up) return std::nullopt;
    keys.push_back(*up);
    seed = *up;
  }
  if (to.z() < z_travel - 1e-3) {
    auto over = solveIk(toolDown({to.x(), to.y(), z_travel}, yaw), seed);
    *iterations += ik_.lastIterations();
    if (!over) return std::nullopt;
    keys.push_back(*over);
    seed = *over;
  }
  auto target = solveIk(toolDown(to, yaw), seed);
  *iterations += ik_.lastIterations();
  if (!target) return std::nullopt;
  keys.push_back(*target);
  return keys;
}

}  // namespace pegaso::planner
