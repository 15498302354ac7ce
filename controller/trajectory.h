// Smooth joint-space trajectories: straight lines between key
// configurations, each timed by a minimum-jerk profile (at rest at every key).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace pegaso::controller {

// What the gripper does when a motion has ended.
enum class GripperCommand { kKeep, kEngage, kRelease };

// One motion of the arm, as plain data: waypoints of the arm joints (model
// order of ArmModel) at increasing times from 0; between samples a tracker
// interpolates linearly. The samples are dense (TimingOptions::sample).
struct Motion {
  std::vector<double> t;
  std::vector<std::vector<double>> q;
  GripperCommand after = GripperCommand::kKeep;
  double duration() const { return t.empty() ? 0.0 : t.back(); }
};

struct TimingOptions {
  double max_velocity = 2.5;       // rad/s, every joint
  double max_acceleration = 12.0;  // rad/s^2
  double min_duration = 0.08;      // s, per straight segment
  double sample = 0.01;            // s between waypoints
};

// The duration of a minimum-jerk move from a to b within the limits.
double segmentDuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const TimingOptions& o);

// The minimum-jerk position at phase tau in [0, 1] (0 at a, 1 at b).
double minimumJerk(double tau);

// A motion through the keys (at least one), stopping at each.
Motion makeMotion(const std::vector<Eigen::VectorXd>& keys, const TimingOptions& o,
                  GripperCommand after = GripperCommand::kKeep);

// The keys of a path through `keys` that stops at `fraction` in (0, 1) of
// its length (the largest joint's travel) and comes back along itself to
// its start: a failed action that stops short and returns.
std::vector<Eigen::VectorXd> stopShortAndReturn(const std::vector<Eigen::VectorXd>& keys,
                                                double fraction);

}  // namespace pegaso::controller
