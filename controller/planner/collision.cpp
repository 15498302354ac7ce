#include "controller/planner/collision.h"

#include <algorithm>
#include <functional>

namespace pegaso::planner {

namespace {

Eigen::Matrix3d quatToMatrix(const double* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> fclShape(const sim::GeomInfo& g, double pad) {
  const double* s = g.size.data();
  auto grow = [pad](double v) { return std::max(v + pad, 1e-4); };
  switch (g.type) {
    case mjGEOM_SPHERE:
      return std::make_shared<fcl::Sphered>(grow(s[0]));
    case mjGEOM_CAPSULE:
      return std::make_shared<fcl::Capsuled>(grow(s[0]), 2 * s[1]);
    case mjGEOM_CYLINDER:
      return std::make_shared<fcl::Cylinderd>(grow(s[0]), 2 * grow(s[1]));
    case mjGEOM_BOX:  // FCL takes full lengths
      return std::make_shared<fcl::Boxd>(2 * grow(s[0]), 2 * grow(s[1]), 2 * grow(s[2]));
    case mjGEOM_ELLIPSOID:
      return std::make_shared<fcl::Ellipsoidd>(grow(s[0]), grow(s[1]), grow(s[2]));
    case mjGEOM_PLANE:  // the half-space below the plane, z up in its frame
      return std::make_shared<fcl::Halfspaced>(Eigen::Vector3d::UnitZ(), pad);
    default:
      return nullptr;
  }
}

CollisionModel::CollisionModel(const ArmModel& arm, CollisionOptions options)
    : model_(arm),
      o_(options),
      d_(sim::makeData(arm.model())),
      qpos0_(sim::referenceQpos(arm.model())),
      bodies_(sim::bodies(arm.model())),
      geoms_(sim::geoms(arm.model())) {
  // Bodies moved by an arm joint, and bodies of payloads (under a free joint).
  const size_t nbody = bodies_.size();
  moving_body_.assign(nbody, false);
  std::vector<bool> payload_body(nbody, false);
  for (size_t b = 1; b < nbody; ++b) {
    const int parent = bodies_[b].parent;
    moving_body_[b] = bodies_[b].hinge_or_slide || moving_body_[parent];
    payload_body[b] = bodies_[b].free || payload_body[parent];
  }
  for (const sim::GeomInfo& g : geoms_) {
    if (!g.collides) continue;
    const int b = g.body;
    bool payload = payload_body[b];
    auto shape = fclShape(g, payload ? -o_.payload_shrink : 0.0);
    if (!shape) continue;
    Geom geom{g.id, b, std::make_unique<fcl::CollisionObjectd>(shape), nullptr};
    if (payload && o_.clearance > 0)
      geom.grown = std::make_unique<fcl::CollisionObjectd>(fclShape(g, o_.clearance));
    (payload ? payload_ : moving_body_[b] ? arm_ : static_).push_back(std::move(geom));
  }
  // Pairs checked: arm geoms on bodies neither equal nor parent and child,
  // apart in every design pose; the same for the arm against static geoms
  // (the base carries the first link).
  auto linked = [this](int a, int b) {
    return a == b || bodies_[a].parent == b || bodies_[b].parent == a;
  };
  std::vector<std::vector<bool>> self(arm_.size(), std::vector<bool>(arm_.size(), true));
  std::vector<std::vector<bool>> fixed(arm_.size(), std::vector<bool>(static_.size(), true));
  std::vector<Eigen::VectorXd> poses{arm.armOf(qpos0_.data())};
  for (const auto& q : o_.design_poses)
    poses.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), q.size()));
  for (const auto& q : poses) {
    kinematics(q, qpos0_.data());
    for (auto& g : arm_) placeFromData(g);
    for (auto& g : static_) placeFromData(g);
    for (size_t i = 0; i < arm_.size(); ++i) {
      for (size_t j = i + 1; j < arm_.size(); ++j)
        if (linked(arm_[i].body, arm_[j].body) || hit(arm_[i], arm_[j])) self[i][j] = false;
      for (size_t j = 0; j < static_.size(); ++j)
        if (linked(arm_[i].body, static_[j].body) || hit(arm_[i], static_[j])) fixed[i][j] = false;
    }
  }
  for (size_t i = 0; i < arm_.size(); ++i) {
    for (size_t j = i + 1; j < arm_.size(); ++j)
      if (self[i][j]) self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    for (size_t j = 0; j < static_.size(); ++j)
      if (fixed[i][j]) static_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
  }
}

void CollisionModel::kinematics(const Eigen::VectorXd& q, const double* qpos) {
  std::copy(qpos, qpos + qpos0_.size(), d_->qpos);
  model_.writeArm(q, d_->qpos);
  mj_kinematics(model_.model(), d_.get());
}

void CollisionModel::place(Geom& g, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  g.object->setTransform(R, p);
  g.object->computeAABB();
}

void CollisionModel::placeFromData(Geom& g) {
  Eigen::Map<const Eigen::Vector3d> p(d_->geom_xpos + 3 * g.id);
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d_->geom_xmat + 9 * g.id);
  place(g, p, R);
}

void CollisionModel::placePayload(Geom& g, const Pose& body) {
  const sim::LocalPose& local = geoms_[g.id].local;
  Eigen::Map<const Eigen::Vector3d> p(local.pos.data());
  const Eigen::Vector3d at = body.p + body.R * p;
  const Eigen::Matrix3d R = body.R * quatToMatrix(local.quat.data());
  place(g, at, R);
  if (g.grown) {
    g.grown->setTransform(R, at);
    g.grown->computeAABB();
  }
}

bool CollisionModel::hit(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b) {
  if (!a->getAABB().overlap(b->getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(a, b, request, result) > 0;
}

bool CollisionModel::hit(const Geom& a, const Geom& b) {
  return hit(a.object.get(), b.object.get());
}

bool CollisionModel::hitPayload(const Geom& a, const Geom& p, bool involved) {
  return hit(a.object.get(), involved || !p.grown ? p.object.get() : p.grown.get());
}

bool CollisionModel::selfCollides(const Eigen::VectorXd& q) {
  kinematics(q, qpos0_.data());
  for (auto& g : arm_) placeFromData(g);
  for (auto& [i, j] : self_pairs_)
    if (hit(arm_[i], arm_[j])) return true;
  return false;
}

Pose CollisionModel::bodyPose(const Eigen::VectorXd& q, const double* qpos, int body) {
  kinematics(q, qpos);
  Pose p;
  p.p = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * body);
  p.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * body);
  return p;
}

bool CollisionModel::collides(const Eigen::VectorXd& q, const CollisionScene& scene) {
  kinematics(q, scene.qpos);
  for (auto& g : arm_) placeFromData(g);
  // Payloads where their free joints put them; the held one under the tool.
  Pose tool;
  if (scene.held_body >= 0) {
    int tb = model_.toolBody();
    tool.p = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * tb);
    tool.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * tb);
  }
  for (auto& g : payload_) {
    Pose body;
    if (g.body == scene.held_body) {
      body.p = tool.p + tool.R * scene.held_offset.p;
      body.R = tool.R * scene.held_offset.R;
    } else {
      body.p = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * g.body);
      body.R =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * g.body);
    }
    placePayload(g, body);
  }
  const int tool_body = model_.toolBody();
  for (auto& [i, j] : static_pairs_)
    if (hit(arm_[i], static_[j])) return true;
  // Payloads the motion is meant to be near are checked as they are; every
  // other one with the clearance.
  auto involved = [&scene](const Geom& p) {
    return p.body == scene.held_body || p.body == scene.touch_body || p.body == scene.near_body;
  };
  for (auto& a : arm_) {
    for (auto& p : payload_) {
      bool attached = p.body == scene.held_body && a.body == tool_body;
      bool touching = p.body == scene.touch_body && a.body == tool_body;
      if (!attached && !touching && hitPayload(a, p, involved(p))) return true;
    }
  }
  for (auto& [i, j] : self_pairs_)
    if (hit(arm_[i], arm_[j])) return true;
  if (scene.held_body >= 0) {
    for (auto& h : payload_) {
      if (h.body != scene.held_body) continue;
      for (auto& s : static_)
        if (hit(h, s)) return true;
      for (auto& p : payload_)
        if (p.body != scene.held_body && hitPayload(h, p, involved(p))) return true;
    }
  }
  return false;
}

std::vector<double> CollisionModel::jointReach(double held_radius) const {
  const int nbody = static_cast<int>(bodies_.size());
  // reach(b, p): the farthest any point of b's subtree can be from point p of b's frame.
  std::function<double(int, const Eigen::Vector3d&)> reach = [&](int b, const Eigen::Vector3d& p) {
    double r = b == model_.toolBody() ? p.norm() + held_radius : 0.0;
    for (const sim::GeomInfo& g : geoms_)
      if (g.body == b)
        r = std::max(r,
                     (Eigen::Map<const Eigen::Vector3d>(g.local.pos.data()) - p).norm() + g.rbound);
    for (int c = b + 1; c < nbody; ++c)
      if (bodies_[c].parent == b)
        r = std::max(r, (Eigen::Map<const Eigen::Vector3d>(bodies_[c].pos.data()) - p).norm() +
                            reach(c, Eigen::Vector3d::Zero()));
    return r;
  };
  std::vector<double> out;
  for (int j = 0; j < model_.dof(); ++j) {
    const sim::JointInfo& joint = model_.joint(j);
    if (joint.slide) {
      out.push_back(1.0);
      continue;
    }
    out.push_back(reach(joint.body, Eigen::Map<const Eigen::Vector3d>(joint.pos.data())));
  }
  return out;
}

}  // namespace pegaso::planner
