// Resting payloads asleep (docs/design.md, "Sleeping payloads"): an island
// of payloads (payloads within kWakeMargin of each other; the pallet and
// the ground do not join islands) whose speeds stay under kSleepSpeed and
// kSleepSpin for kSleepWindow steps, with no moving part of the arm within
// the margin, sleeps: its geoms leave collision (in the world's own model,
// conaffinity 0 and contype kAsleepType, a bit no geom's conaffinity has:
// what the compiled model makes collide still reads so, for the planner)
// and its poses are held exactly, its velocities at 0. The whole island
// wakes before a step that has an awake geom (the arm's, an awake
// payload's) within the margin of it.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "sim/truth.h"

namespace pegaso::sim {

constexpr double kSleepSpeed = 0.005;  // m/s, a payload's centre
constexpr double kSleepSpin = 0.05;    // rad/s
constexpr int kSleepWindow = 50;       // steps (0.1 s at 2 ms)
constexpr double kWakeMargin = 0.02;   // m, between bounding spheres and boxes
constexpr int kAsleepType = 1 << 30;

class Sleeper {
 public:
  Sleeper(const mjModel* m, const ModelIndex& ix);
  // Before a step: wakes every island that an awake geom has come within
  // the margin of (poses as data() holds them).
  void beforeStep(mjModel* m, mjData* d);
  // After a step: puts the asleep payloads back where they sleep, then puts
  // to sleep the islands that have rested long enough. `held`: the payload
  // the grasp holds, or State::kNone (it never sleeps).
  void afterStep(mjModel* m, mjData* d, int held);
  // Wakes every island, or payload x's (before a payload is moved by hand
  // or grasped).
  void wakeAll(mjModel* m);
  void wakePayload(mjModel* m, int x);
  // Restores (true) or removes (false) the collision of the asleep geoms,
  // to read contacts as if nothing slept.
  void asleepCollide(mjModel* m, bool on) const;
  bool asleep(int x) const { return payloads_[x].island >= 0; }
  int asleepCount() const { return asleep_; }
  // Times an island went to sleep and woke up, since construction.
  long sleeps() const { return sleeps_; }
  long wakes() const { return wakes_; }

 private:
  struct Box {
    std::array<mjtNum, 3> lo{}, hi{};
  };
  struct Payload {
    int geom, qadr, dadr;
    int contype, conaffinity;
    int island = -1;            // -1: awake; else the island's root payload
    int still = 0;              // consecutive steps under the thresholds
    std::array<mjtNum, 7> q{};  // where it sleeps
    Box box;                    // its bounding sphere's box, the margin added
  };
  static void boxOf(const mjModel* m, const mjData* d, Payload& p);
  // Whether the sphere of radius r around c comes within box b.
  static bool sphereNearBox(const mjtNum* c, mjtNum r, const Box& b);
  // Its geom's collision as compiled (on) or as asleep (off).
  static void collide(mjModel* m, const Payload& p, bool on);
  // Back where it sleeps, at rest, with no warm start.
  static void hold(mjData* d, const Payload& p);
  bool nearAsleep(const mjModel* m, const mjData* d, int geom, const Payload& p) const;
  // Whether `geom` comes within the box of a member of `island`.
  bool nearIsland(const mjModel* m, const mjData* d, int geom, int island) const;
  void sleepRested(mjModel* m, mjData* d);
  void wake(mjModel* m, int island);

  std::vector<Payload> payloads_;
  std::vector<int> movers_;   // the arm's colliding geoms: movable, no payload's
  std::vector<Box> islands_;  // by island (its root payload): its members' boxes' box
  int asleep_ = 0;
  long sleeps_ = 0, wakes_ = 0;
};

}  // namespace pegaso::sim
