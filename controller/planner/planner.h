// The local planner: for each primitive action the target poses of the tool
// (pre-grasp, grasp, lift, transfer, place, retreat, home), inverse
// kinematics for each, smooth joint-space motions between them, and the
// whole trajectory checked collision-free with FCL. The robot's kinematic
// model is a MuJoCo model (the world's); controller/ never runs physics.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "controller/planner/collision.h"
#include "controller/planner/ik.h"
#include "controller/planner/trajectory.h"
#include "reasoning/action.h"
#include "reasoning/scenario.h"

namespace pegaso::planner {

// Where the tool goes, as the world defines its places (bench fills this
// from sim/ so both agree).
struct PlaceGeometry {
  // goTo(payload or landmark): the tool tip this far above its top face (m).
  double hover = 0.02;
  // grasp: the payload is lifted this far off its support (m).
  double lift = 0.03;
  // moveTo: the payload's bottom this far above the destination when released (m),
  // after a straight descent of at least `approach` (m).
  double place_gap = 0.003;
  double approach = 0.03;
  // grasp: the tool tip this far above the payload's top when it engages (m).
  double contact_gap = 0.001;
  // Transfers pass at least this far above everything on the pallet (m).
  double clearance = 0.05;
  // The end effector is at no place when the tool tip (holding nothing) or
  // the held payload's bottom is more than this far above everything under
  // it, and farther than home_radius from the tip at l0 (m).
  double at_above = 0.10;
  double home_radius = 0.05;
  // The arm at l0 (ArmModel order).
  std::vector<double> home;
};

struct PlannerOptions {
  PlaceGeometry places;
  IkOptions ik;
  TimingOptions timing;
  CollisionOptions collision;
  // Collision checks along a segment are this far apart at most, measured
  // as the largest displacement of any point of the arm or held payload (m).
  double max_link_step = 0.005;
};

// The motions of one action, with what the planning cost.
struct ActionPath {
  std::vector<sim::ArmMotion> motions;
  // The key configurations of each motion (for stopping short).
  std::vector<std::vector<Eigen::VectorXd>> keys;
  int ik_iterations = 0;
  int collision_checks = 0;
};

// Why an action has no path.
enum class NoPath { kNotPossible, kNoIk, kCollision };

// Everything the planner needs to know of the world at one moment: the full
// qpos of the model (arm and payloads as they are), and what is held.
struct PlanningScene {
  std::vector<double> qpos;
  int held = -1;     // payload index (Domain order), or -1
  Pose held_offset;  // the held payload's body in the tool body's frame
};

class Planner {
 public:
  // The model is borrowed (it must outlive the planner) and only read.
  Planner(const mjModel* m, const Scenario& scenario, PlannerOptions options = {});

  // findPath(a, s): the motions that execute a from the scene, or why there
  // are none (Poss false in s, no IK, or every candidate collides). Success
  // means the whole trajectory is collision-free.
  std::optional<ActionPath> findPath(const Action& a, const State& s, const PlanningScene& scene,
                                     NoPath* why = nullptr);
  // findPath on the nominal scene of s alone (towers centred on their
  // landmarks; ground payloads where `reference` puts them): the guard
  // PossG(a, s) of the task language.
  bool possG(const Action& a, const State& s, const PlanningScene* reference = nullptr);
  // The scene of s as it should be physically (see possG).
  PlanningScene nominalScene(const State& s, const PlanningScene* reference = nullptr);

  // A motion from the scene's arm configuration to a random tool position
  // near, but farther than `margin` from, every reference place (the places
  // of s, l0 included): a slip. nullopt when no such motion was found.
  std::optional<ActionPath> findLostPath(const State& s, const PlanningScene& scene, double margin,
                                         std::mt19937_64& rng);

  // The tool pose of goTo(y) in the scene (y a payload, landmark or l0).
  Pose placePose(PlaceId y, const PlanningScene& scene);
  // The tool's yaw (tool down) natural for reaching toward point p.
  double naturalYaw(const Eigen::Vector3d& p) const {
    return std::atan2(p.y(), p.x()) + yaw_offset_;
  }
  // The arm configuration at l0.
  Eigen::VectorXd home() const { return home_; }
  // Arm configuration of a full qpos.
  Eigen::VectorXd armOf(const std::vector<double>& qpos) const { return arm_.armOf(qpos.data()); }
  const ArmModel& arm() const { return arm_; }
  const PlannerOptions& options() const { return o_; }
  const Domain& domain() const { return domain_; }
  int payloadBody(int x) const { return payload_body_[x]; }
  // Solves IK for a tool pose, seeded at q; nullopt when unreachable.
  std::optional<Eigen::VectorXd> solveIk(const Pose& target, const Eigen::VectorXd& seed);
  // True when the straight segment a -> b collides anywhere (bounded
  // steps; a itself only `with_start`).
  bool segmentCollides(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                       const CollisionScene& scene, int* checks = nullptr, bool with_start = true);

 private:
  // One motion to check: its keys, the world it moves in, the gripper after
  // it (an engage holds `payload`).
  struct MotionSpec {
    std::vector<Eigen::VectorXd> keys;
    CollisionScene scene;
    sim::GripperAction after = sim::GripperAction::kKeep;
    int payload = -1;
    // The world of every stretch before the last key's (where scene may let
    // the motion come near a payload, as a descent onto it does), or none.
    std::optional<CollisionScene> approach = std::nullopt;
  };
  // The motions when every one is collision-free, else nullopt.
  std::optional<ActionPath> check(const std::vector<MotionSpec>& motions, int ik_iterations);
  std::optional<ActionPath> goToPath(PlaceId y, const PlanningScene& scene, NoPath* why);
  // support_body: the payload x rests on, or -1.
  std::optional<ActionPath> graspPath(int x, int support_body, const PlanningScene& scene,
                                      NoPath* why);
  std::optional<ActionPath> moveToPath(int x, PlaceId y, const PlanningScene& scene, NoPath* why);
  // The held payload's pose in the tool site's frame.
  Pose heldInSite(const PlanningScene& scene) const;
  // The body pose of payload x in the scene, and its top.
  Pose payloadPose(int x, const PlanningScene& scene) const;
  double topOf(PlaceId y, const PlanningScene& scene) const;
  // Where a payload put on y is centred, in the horizontal plane.
  Eigen::Vector2d overOf(PlaceId y, const PlanningScene& scene) const;
  double highestTop(const PlanningScene& scene, int except) const;
  // How far payload x reaches above (and below) its centre when turned by R.
  double extentOf(int x, const Eigen::Matrix3d& R) const;
  double graspYaw(int x, const PlanningScene& scene) const;
  Pose toolDown(const Eigen::Vector3d& p, double yaw) const;
  Pose toolPose(const Eigen::VectorXd& q);
  std::optional<std::vector<Eigen::VectorXd>> transit(const Eigen::VectorXd& from,
                                                      const Eigen::Vector3d& to, double yaw,
                                                      double z_travel, int* iterations);

  const mjModel* m_;
  Scenario scenario_;
  Domain domain_;
  PlannerOptions o_;
  ArmModel arm_;
  Ik ik_;
  CollisionModel collision_;
  std::vector<int> payload_body_, payload_qpos_;  // Domain order
  std::vector<double> reach_plain_, reach_held_;
  Eigen::VectorXd home_;
  // The tool's yaw when the arm reaches along direction 0 (from the home pose).
  double yaw_offset_ = 0;
};

// The tool down (its z axis along world -z) turned by yaw about world z.
Eigen::Matrix3d toolDownRotation(double yaw);

}  // namespace pegaso::planner
