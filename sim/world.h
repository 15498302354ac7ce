// The MuJoCo world of one scenario: its own model (grasping toggles welds
// in mjModel), its data, stepping with the arm's gravity compensation, the
// grasp, and the true state read back from physics.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "reasoning/domain.h"
#include "reasoning/scenario.h"
#include "reasoning/state.h"
#include "sim/model_query.h"
#include "sim/mujoco_handles.h"
#include "sim/settings.h"
#include "sim/sleep.h"
#include "sim/truth.h"

namespace pegaso::sim {

// Steps settle() runs: 0.6 s at the default 2 ms step.
constexpr int kSettleSteps = 300;

class World {
 public:
  // Builds and compiles the model of `s` (sim/mjcf.h), ground payloads
  // placed by `seed`, and puts everything in its initial configuration: the
  // arm at l0 holding its pose, payloads as the initial towers. Throws
  // InputError when the ground payloads find no room, MujocoError when the
  // model does not compile.
  World(const Scenario& s, const SimSpec& sim, const RenderSpec& render, uint64_t seed);
  // A copy that goes on from where `o` is, bit for bit as `o` would: its own
  // model and data (mj_copyModel, mj_copyData) and sleeping islands; no
  // watcher (watchSteps).
  World(const World& o);
  World& operator=(const World&) = delete;
  World(World&&) noexcept = default;
  World& operator=(World&&) noexcept = default;

  const mjModel* model() const { return model_.get(); }
  // The model this world owns, for what lives there in MuJoCo 2.2.2 (eq_active).
  mjModel* mutableModel() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const Domain& domain() const { return domain_; }
  const ModelIndex& index() const { return index_; }
  // The generated world.xml (assets/arm.xml is included by name).
  const std::string& mjcf() const { return mjcf_; }
  // The physics step (s) and the full qpos now (arm and payloads, model order).
  double timestep() const { return model_->opt.timestep; }
  std::vector<double> qpos() const;

  // n physics steps. Before each, the arm's joints get their gravity and
  // Coriolis forces (qfrc_bias, one step old) as qfrc_applied, as a
  // position-controlled arm's controller would, and the weight of the
  // payload the grasp holds (its mass is known): a heavy payload sags no
  // lower than a light one. Afterwards data() is current
  // (mj_forward): poses and contacts match qpos. Splitting n into several
  // calls gives the same trajectory, bit for bit.
  void step(int n = 1) {
    advance(n);
    sync();
  }
  // The same n steps without the final mj_forward: qpos, qvel and ctrl are
  // current, poses and contacts are one step old. The same trajectory as
  // step(n) (the forward changes nothing the next step uses), for loops
  // that read only joint positions and velocities.
  void advance(int n);
  // mj_forward, keeping the warm start and qpos as mj_step left them:
  // poses and contacts match qpos.
  void sync();
  // Called after every physics step of advance() and step() (with data()'s
  // poses and contacts as mj_step left them, one step old) until replaced;
  // an empty function calls nothing. What it does must not change the
  // data's physics (rendering reads it): a run watched this way is the
  // same run, bit for bit. The steps counted from the world's creation.
  void watchSteps(std::function<void(World&)> watcher) { watcher_ = std::move(watcher); }
  long steps() const { return steps_; }
  // kSettleSteps steps, letting the payloads come to rest.
  void settle() { step(kSettleSteps); }
  // True when physics can no longer be trusted: it diverged (a bad
  // position, velocity or acceleration, a non-finite qpos) or ran out of
  // room for contacts.
  bool unstable() const;

  // Adds to `force` (nv entries) what the held payload, if any, takes from
  // the arm's joints to follow the joint accelerations `acc` (nv entries,
  // the arm's read): for a feedforward that knows the payload's inertia.
  void addHeldInertia(const std::vector<mjtNum>& acc, std::vector<mjtNum>& force);

  // Arm joint positions and their commanded targets (j1..j7).
  std::array<double, kArmJoints> armQpos() const;
  void setArmTarget(const std::array<double, kArmJoints>& q);
  // Places the arm at `q` at rest with its target there too (no dynamics).
  void teleportArm(const std::array<double, kArmJoints>& q);

  // Grasp: holds payload x where it is, relative to the gripper, by
  // enabling weld grasp_<x> with the current relative pose (no jump). At
  // most one payload is held; engaging another releases the first.
  void engageGrasp(int x);
  void releaseGrasp();
  // The held payload, or State::kNone.
  int held() const;
  // Payload x's body in the gripper body's frame, as its weld holds it
  // (meaningful while x is held).
  LocalPose graspOffset(int x) const;

  // Positions in the world frame (m): the tool tip, a payload's centre.
  Vec3 eePosition() const;
  PayloadExtent payloadExtent(int x) const;
  // Payload x's body pose in the world frame: position (m), then the
  // orientation as a unit quaternion (w, x, y, z).
  std::array<double, 7> payloadPose(int x) const;
  // Where goTo(y) puts the tool tip: kApproachClearance above the top of a
  // payload or the surface of a landmark, or the home tip for l0.
  Vec3 preGraspPosition(PlaceId y) const;

  // The sleeping payloads (sim/sleep.h); null when the scenario's sim
  // block turns sleep off.
  const Sleeper* sleeper() const { return sleeper_.get(); }
  // Wakes every sleeping payload: before a payload's qpos or qvel is written
  // by hand (a sleeping payload's are put back after every step).
  void wakeAll() {
    if (sleeper_) sleeper_->wakeAll(model_.get());
  }

  // The true state, from physics (sim/truth.h), in names or in ids. The
  // contacts of sleeping payloads are read as if they were awake.
  State trueState() const;
  Towers trueTowers() const { return trueState().toTowers(domain_); }

 private:
  // The held payload's body, jacobian_ then holding the gripper's
  // translational Jacobian at the payload's centre of mass (3 x nv) and its
  // rotational one (3 x nv); -1 when nothing is held.
  int heldJacobians();
  // Adds the held payload's weight, as the arm's joints feel it, to bias_.
  void addHeldLoad();

  Domain domain_;
  std::string mjcf_;
  ModelPtr model_;
  DataPtr data_;
  ModelIndex index_;
  std::array<double, kArmJoints> bias_{};  // the gravity compensation applied next
  std::vector<mjtNum> scratch_;            // for step()
  std::vector<mjtNum> jacobian_;           // for heldJacobians()
  std::function<void(World&)> watcher_;
  std::unique_ptr<Sleeper> sleeper_;
  long steps_ = 0;
};

}  // namespace pegaso::sim
