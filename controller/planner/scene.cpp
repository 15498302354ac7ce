// The nominal scene of a state (for the guard PossG) and slips to nowhere.
#include <algorithm>
#include <cmath>

#include "controller/planner/planner.h"

namespace pegaso::planner {

namespace {

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// A free body's pose into qpos at its joint's address.
void writeBody(int adr, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
               std::vector<double>& qpos) {
  Eigen::Quaterniond q(R);
  qpos[adr] = p.x(), qpos[adr + 1] = p.y(), qpos[adr + 2] = p.z();
  qpos[adr + 3] = q.w(), qpos[adr + 4] = q.x(), qpos[adr + 5] = q.y(), qpos[adr + 6] = q.z();
}

}  // namespace

PlanningScene Planner::nominalScene(const State& s, const PlanningScene* reference) {
  PlanningScene scene;
  scene.qpos = reference ? reference->qpos : sim::referenceQpos(m_);
  // Towers stand upright, centred on their landmarks.
  for (int j = 0; j < domain_.numLandmarks(); ++j) {
    const LandmarkSpec& l = scenario_.landmarks[j];
    double z = 0;
    for (PlaceId below = domain_.landmark(j), x = 0; x < domain_.numPayloads();) {
      if (!s.on(x, below)) {
        ++x;
        continue;
      }
      double h = scenario_.payloads[x].halfHeight();
      writeBody(payload_qpos_[x], {l.at[0], l.at[1], z + h}, Eigen::Matrix3d::Identity(),
                scene.qpos);
      z += 2 * h;
      below = x;
      x = 0;
    }
  }
  // The arm: at its place (holding nothing), else home with the held payload under the tool.
  Eigen::VectorXd q = home_;
  const PlaceId ee = s.ee();
  if (s.holding() == State::kNone && (domain_.isPayload(ee) || domain_.isLandmark(ee))) {
    arm_.writeArm(home_, scene.qpos.data());
    if (auto at = solveIk(placePose(ee, scene), home_)) q = *at;
  }
  arm_.writeArm(q, scene.qpos.data());
  if (s.holding() != State::kNone) {
    const int x = s.holding();
    Eigen::Vector3d sp = Eigen::Map<const Eigen::Vector3d>(arm_.toolSite().local.pos.data());
    // The payload's top at the tool tip, upright.
    Pose offset{sp + Eigen::Vector3d(0, 0, scenario_.payloads[x].halfHeight()),
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix()};
    scene.held = x;
    scene.held_offset = offset;
    Pose tool = collision_.bodyPose(q, scene.qpos.data(), arm_.toolBody());
    writeBody(payload_qpos_[x], tool.p + tool.R * offset.p, tool.R * offset.R, scene.qpos);
  }
  return scene;
}

bool Planner::possG(const Action& a, const State& s, const PlanningScene* reference) {
  return findPath(a, s, nominalScene(s, reference)).has_value();
}

std::optional<ActionPath> Planner::findLostPath(const State& s, const PlanningScene& scene,
                                                double margin, std::mt19937_64& rng) {
  (void)s;
  const Eigen::VectorXd q0 = armOf(scene.qpos);
  const Pose t0 = toolPose(q0);
  const Pose home_tip = toolPose(home_);
  const bool held = scene.held >= 0;
  // How far the tool tip is above the lowest point of what it holds.
  double drop = 0;
  if (held) {
    Pose in_site = heldInSite(scene);
    Eigen::Matrix3d R = toolDownRotation(yawOf(t0.R)) * in_site.R;
    drop = -(toolDownRotation(yawOf(t0.R)) * in_site.p).z() + extentOf(scene.held, R);
  }
  const double floor = highestTop(scene, scene.held) + o_.places.at_above + margin + drop;
  const CollisionScene cs{scene.qpos.data(), held ? payload_body_[scene.held] : -1,
                          scene.held_offset, -1};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int iterations = 0;
  for (int attempt = 0; attempt < 30; ++attempt) {
    double angle = 2 * M_PI * unit(rng), r = 0.03 + 0.07 * unit(rng);
    Eigen::Vector3d p(t0.p.x() + r * std::cos(angle), t0.p.y() + r * std::sin(angle),
                      floor + 0.05 * unit(rng));
    // Keep it inside the arm's comfortable ring.
    double radius = std::hypot(p.x(), p.y());
    double clamped = std::clamp(radius, 0.30, 0.70);
    p.head<2>() *= clamped / std::max(radius, 1e-9);
    if ((p - home_tip.p).norm() < o_.places.home_radius + margin) continue;
    auto target = solveIk(toolDown(p, yawOf(t0.R)), q0);
    iterations += ik_.lastIterations();
    if (!target) continue;
    if (auto path = check({{{q0, *target}, cs, sim::GripperAction::kKeep}}, iterations))
      return path;
    Pose up{Eigen::Vector3d(t0.p.x(), t0.p.y(), p.z()), toolDownRotation(yawOf(t0.R))};
    if (auto mid = solveIk(up, q0))
      if (auto path = check({{{q0, *mid, *target}, cs, sim::GripperAction::kKeep}}, iterations))
        return path;
  }
  return std::nullopt;
}

}  // namespace pegaso::planner
