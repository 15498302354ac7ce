// findPath for each primitive action: the tool poses, their IK, the motions.
#include <algorithm>
#include <cmath>

#include "controller/planner/planner.h"

namespace pegaso::planner {

namespace {

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// Ways through the keys of a transit (start, up, over, target), most direct
// first: straight to the target, then skipping the climb, then all of it.
// The climb-free and direct ones are tried only where `direct`.
void addShortcuts(const std::vector<Eigen::VectorXd>& keys, bool direct,
                  std::vector<std::vector<Eigen::VectorXd>>& out) {
  if (direct && keys.size() > 2) out.push_back({keys.front(), keys.back()});
  if (direct && keys.size() > 3) out.push_back({keys.front(), keys[2], keys.back()});
  out.push_back(keys);
}

std::optional<ActionPath> none(NoPath* why, NoPath reason) {
  if (why) *why = reason;
  return std::nullopt;
}

// qpos with the free joint at adr (a payload's) at centre, turned by R.
std::vector<double> withPayloadAt(std::vector<double> qpos, int adr, const Eigen::Vector3d& centre,
                                  const Eigen::Matrix3d& R) {
  Eigen::Quaterniond quat(R);
  std::copy_n(centre.data(), 3, qpos.begin() + adr);
  qpos[adr + 3] = quat.w(), qpos[adr + 4] = quat.x(), qpos[adr + 5] = quat.y(),
             qpos[adr + 6] = quat.z();
  return qpos;
}

}  // namespace

std::optional<ActionPath> Planner::check(const std::vector<MotionSpec>& motions,
                                         int ik_iterations) {
  ActionPath path;
  path.ik_iterations = ik_iterations;
  // The trajectory as it will be tracked: every waypoint and the straight
  // lines between them.
  for (const MotionSpec& m : motions) {
    sim::ArmMotion motion = makeMotion(m.keys, o_.timing, m.after, m.payload);
    // When the last key's stretch starts: the motion through every key but the last ends then.
    std::vector<Eigen::VectorXd> before_last(m.keys.begin(), m.keys.end() - 1);
    const double last_starts =
        m.approach && !before_last.empty() ? makeMotion(before_last, o_.timing).t.back() : -1;
    for (size_t k = 1; k < motion.q.size(); ++k) {
      Eigen::Map<const Eigen::VectorXd> a(motion.q[k - 1].data(), arm_.dof());
      Eigen::Map<const Eigen::VectorXd> b(motion.q[k].data(), arm_.dof());
      const bool approaching = motion.t[k - 1] < last_starts - 1e-9;
      const CollisionScene& scene = approaching ? *m.approach : m.scene;
      if (segmentCollides(a, b, scene, &path.collision_checks, k == 1)) return std::nullopt;
    }
    path.motions.push_back(std::move(motion));
    path.keys.push_back(m.keys);
  }
  return path;
}

std::optional<ActionPath> Planner::findPath(const Action& a, const State& s,
                                            const PlanningScene& scene, NoPath* why) {
  if (!poss(domain_, s, a)) return none(why, NoPath::kNotPossible);
  switch (a.type) {
    case ActionType::kGoTo:
      return goToPath(a.x, scene, why);
    case ActionType::kGrasp: {
      // The payload x rests on is near the gripper by design.
      const PlaceId below = s.support(a.x);
      return graspPath(a.x, domain_.isPayload(below) ? payload_body_[below] : -1, scene, why);
    }
    case ActionType::kMoveTo:
      return moveToPath(a.x, a.y, scene, why);
  }
  return none(why, NoPath::kNotPossible);
}

std::optional<ActionPath> Planner::goToPath(PlaceId y, const PlanningScene& scene, NoPath* why) {
  const Eigen::VectorXd q0 = armOf(scene.qpos);
  const CollisionScene cs{scene.qpos.data(), -1, {}, -1};
  const double clear = highestTop(scene, -1) + o_.places.clearance;
  int iterations = 0;
  // Candidates, most direct first: straight in joint space, then over the top.
  std::vector<std::vector<Eigen::VectorXd>> candidates;
  if (y == domain_.l0()) {
    candidates.push_back({q0, home_});
    Pose t0 = toolPose(q0);
    auto up = solveIk(toolDown({t0.p.x(), t0.p.y(), std::max(clear, t0.p.z())}, yawOf(t0.R)), q0);
    iterations += ik_.lastIterations();
    if (up) candidates.push_back({q0, *up, home_});
  } else {
    Pose target = placePose(y, scene);
    for (double extra : {0.0, 0.1}) {
      auto keys = transit(q0, target.p, yawOf(target.R), std::max(clear, target.p.z()) + extra,
                          &iterations);
      if (keys) addShortcuts(*keys, extra == 0.0, candidates);
    }
    if (candidates.empty()) return none(why, NoPath::kNoIk);
  }
  for (auto& keys : candidates)
    if (auto path = check({{keys, cs, sim::GripperAction::kKeep}}, iterations)) return path;
  return none(why, NoPath::kCollision);
}

std::optional<ActionPath> Planner::graspPath(int x, int support_body, const PlanningScene& scene,
                                             NoPath* why) {
  const Eigen::VectorXd q0 = armOf(scene.qpos);
  const double yaw = yawOf(toolPose(q0).R);
  const Eigen::Vector3d centre = payloadPose(x, scene).p;
  const double top = topOf(x, scene);
  auto contact = solveIk(toolDown({centre.x(), centre.y(), top + o_.places.contact_gap}, yaw), q0);
  int iterations = ik_.lastIterations();
  if (!contact) return none(why, NoPath::kNoIk);
  auto lifted =
      solveIk(toolDown({centre.x(), centre.y(), top + o_.places.contact_gap + o_.places.lift}, yaw),
              *contact);
  iterations += ik_.lastIterations();
  if (!lifted) return none(why, NoPath::kNoIk);
  // The payload's body in the tool body's frame, once engaged at contact.
  Pose tool = collision_.bodyPose(*contact, scene.qpos.data(), arm_.toolBody());
  Pose body = payloadPose(x, scene);
  Pose offset{tool.R.transpose() * (body.p - tool.p), tool.R.transpose() * body.R};
  const int b = payload_body_[x];
  MotionSpec down{
      {q0, *contact}, {scene.qpos.data(), -1, {}, b, support_body}, sim::GripperAction::kEngage, x};
  MotionSpec up{{*contact, *lifted},
                {scene.qpos.data(), b, offset, -1, support_body},
                sim::GripperAction::kKeep};
  if (auto path = check({down, up}, iterations)) return path;
  return none(why, NoPath::kCollision);
}

Pose Planner::heldInSite(const PlanningScene& scene) const {
  const sim::LocalPose& site = arm_.toolSite().local;
  Eigen::Vector3d sp = Eigen::Map<const Eigen::Vector3d>(site.pos.data());
  const double* q = site.quat.data();
  Eigen::Matrix3d sR = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  const Pose& o = scene.held_offset;
  return Pose{sR.transpose() * (o.p - sp), sR.transpose() * o.R};
}

Eigen::Vector2d Planner::overOf(PlaceId y, const PlanningScene& scene) const {
  if (domain_.isPayload(y)) return payloadPose(y, scene).p.head<2>();
  const LandmarkSpec& l = scenario_.landmarks[y - domain_.numPayloads()];
  return {l.at[0], l.at[1]};
}

std::optional<ActionPath> Planner::moveToPath(int x, PlaceId y, const PlanningScene& scene,
                                              NoPath* why) {
  const Eigen::VectorXd q0 = armOf(scene.qpos);
  const double yaw = yawOf(toolPose(q0).R);
  // Where the payload goes: centred over y, its bottom place_gap above y's top.
  const Pose in_site = heldInSite(scene);
  const Eigen::Matrix3d tool_R = toolDownRotation(yaw);
  const Eigen::Matrix3d payload_R = tool_R * in_site.R;
  const double extent = extentOf(x, payload_R);
  const Eigen::Vector2d over = overOf(y, scene);
  const double base = topOf(y, scene);
  const Eigen::Vector3d centre(over.x(), over.y(), base + o_.places.place_gap + extent);
  const Eigen::Vector3d tip = centre - tool_R * in_site.p;
  const double drop = tip.z() - (centre.z() - extent);  // tool tip above the payload's bottom
  const double clear = highestTop(scene, x) + o_.places.clearance + drop;
  int iterations = 0;
  // The world once x is released there, for the retreat.
  const std::vector<double> placed = withPayloadAt(scene.qpos, payload_qpos_[x], centre, payload_R);
  const int b = payload_body_[x];
  // y is near the held payload by design as it comes down, and under it as the arm leaves.
  const int onto = domain_.isPayload(y) ? payload_body_[y] : -1;
  // y keeps the clearance until the descent onto it (docs/design.md, "Motions").
  const CollisionScene carry{scene.qpos.data(), b, scene.held_offset, -1, onto};
  const CollisionScene to_descent{scene.qpos.data(), b, scene.held_offset, -1, -1};
  const CollisionScene after{placed.data(), -1, {}, b, onto};
  bool reached = false;
  for (double extra : {0.0, 0.1}) {
    auto keys = transit(q0, tip, yaw, std::max(clear, tip.z()) + extra, &iterations);
    if (!keys) continue;
    reached = true;
    const Eigen::Vector3d retreat(tip.x(), tip.y(), base + 2 * extent + o_.places.hover);
    auto up = solveIk(toolDown(retreat, yaw), keys->back());
    iterations += ik_.lastIterations();
    if (!up) continue;
    // The last stretch is a straight descent onto y: through a pre-place key
    // above the place, or the transit's own key over it.
    std::vector<std::vector<Eigen::VectorXd>> candidates;
    auto pre =
        solveIk(toolDown(tip + Eigen::Vector3d(0, 0, o_.places.approach), yaw), keys->back());
    iterations += ik_.lastIterations();
    if (extra == 0.0 && pre) candidates.push_back({q0, *pre, keys->back()});
    if (extra == 0.0 && keys->size() > 3) candidates.push_back({q0, (*keys)[2], keys->back()});
    candidates.push_back(*keys);
    for (auto& k : candidates) {
      MotionSpec put{k, carry, sim::GripperAction::kRelease, -1, to_descent};
      MotionSpec away{{k.back(), *up}, after, sim::GripperAction::kKeep};
      if (auto path = check({put, away}, iterations)) return path;
    }
  }
  return none(why, reached ? NoPath::kCollision : NoPath::kNoIk);
}

}  // namespace pegaso::planner
