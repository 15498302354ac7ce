// Collision checks of arm configurations with FCL, on shapes taken one to
// one from the MuJoCo model's geoms: the arm against the static scene (the
// pallet and the arm's base), the payloads, a held payload that moves with
// the gripper, and itself. The arm and a held payload keep a clearance from
// every payload the motion has no business near (docs/design.md, "Motions").
#pragma once

#include <fcl/fcl.h>

#include <memory>
#include <vector>

#include "controller/planner/ik.h"

namespace pegaso::planner {

// The world a configuration is checked in.
struct CollisionScene {
  // A full qpos of the model: the payloads' free joints say where they are;
  // its arm part is ignored.
  const double* qpos = nullptr;
  // The body of the held payload, or -1, and its pose in the tool body's frame.
  int held_body = -1;
  Pose held_offset;
  // A payload body the gripper may touch (the one being grasped or released), or -1.
  int touch_body = -1;
  // A payload body the motion comes close to by design without touching it
  // (the support a grasped payload is lifted from, the payload a held one is
  // put on), or -1: checked without the clearance, as touch_body and the
  // held payload are.
  int near_body = -1;
};

struct CollisionOptions {
  // Payload shapes are shrunk by this much on every side, so that payloads
  // resting on one another or on the pallet do not count as colliding.
  double payload_shrink = 0.0015;
  // Every other payload is grown by this much on every side (m): the arm
  // and a held payload keep at least this far from it, room for how far the
  // tracked arm strays from its planned path (sim/executor.h).
  double clearance = 0.02;
  // Arm configurations (ArmModel order) whose contacts between arm geoms
  // are part of the arm's design (a folded wrist): those pairs are never
  // checked. The model's qpos0 always counts.
  std::vector<std::vector<double>> design_poses;
};

// Not thread-safe (one mjData and one set of FCL objects); one per thread.
class CollisionModel {
 public:
  explicit CollisionModel(const ArmModel& arm, CollisionOptions options = {});

  // True when arm configuration q collides in the scene.
  bool collides(const Eigen::VectorXd& q, const CollisionScene& scene);
  // True when the arm at q collides with itself (nothing else is looked at).
  bool selfCollides(const Eigen::VectorXd& q);
  // The pose of a body at arm configuration q (the tool body, for offsets).
  Pose bodyPose(const Eigen::VectorXd& q, const double* qpos, int body);
  // An upper bound of how far any point of the arm (and of a payload held
  // within `held_radius` of the tool body's origin) moves per radian of each joint.
  std::vector<double> jointReach(double held_radius) const;

  int numArmGeoms() const { return static_cast<int>(arm_.size()); }
  int numSelfPairs() const { return static_cast<int>(self_pairs_.size()); }

 private:
  struct Geom {
    int id = -1;    // MuJoCo geom
    int body = -1;  // its body
    std::unique_ptr<fcl::CollisionObjectd> object;
    // A payload's shape grown by the clearance (null for other geoms, or no clearance).
    std::unique_ptr<fcl::CollisionObjectd> grown;
  };
  void place(Geom& g, const Eigen::Vector3d& p, const Eigen::Matrix3d& R);
  void placeFromData(Geom& g);
  void placePayload(Geom& g, const Pose& body_pose);
  void kinematics(const Eigen::VectorXd& q, const double* qpos);
  static bool hit(const Geom& a, const Geom& b);
  static bool hit(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b);
  // a against payload p: the plain shape when p is involved in the motion,
  // else the grown one.
  static bool hitPayload(const Geom& a, const Geom& p, bool involved);

  const ArmModel& model_;
  CollisionOptions o_;
  sim::DataPtr d_;
  std::vector<double> qpos0_;  // the model's reference configuration
  std::vector<sim::BodyInfo> bodies_;
  std::vector<sim::GeomInfo> geoms_;
  std::vector<Geom> arm_, static_, payload_;
  std::vector<bool> moving_body_;                  // per body: moved by an arm joint
  std::vector<std::pair<int, int>> self_pairs_;    // indices into arm_
  std::vector<std::pair<int, int>> static_pairs_;  // into arm_, static_
};

// The FCL shape of a MuJoCo geom (nullptr for a type FCL cannot take), grown
// by `pad` on every side (negative: shrunk).
std::shared_ptr<fcl::CollisionGeometryd> fclShape(const sim::GeomInfo& geom, double pad);

}  // namespace pegaso::planner
