// Smooth joint-space trajectories through key configurations: quintic
// segments, at rest at the first and last key, passing the keys between
// without stopping where every joint keeps its direction. A motion is the
// executor's sim::ArmMotion: waypoints of the arm joints (ArmModel order)
// at increasing times from 0, dense (TimingOptions::sample).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "sim/executor.h"

namespace pegaso::planner {

struct TimingOptions {
  double max_velocity = 5.0;       // rad/s, every joint
  double max_acceleration = 40.0;  // rad/s^2
  // Lower limits of single joints (ArmModel order), or empty: what the
  // executor can track (sim::driveLimits; the Planner fills them).
  std::vector<double> joint_velocity, joint_acceleration;
  double min_duration = 0.08;  // s, per straight segment
  double sample = 0.01;        // s between waypoints
};

// Joint j's velocity and acceleration limits.
double velocityLimit(const TimingOptions& o, int j);
double accelerationLimit(const TimingOptions& o, int j);

// The duration of a minimum-jerk move from a to b within every joint's limits.
double segmentDuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const TimingOptions& o);

// The minimum-jerk position at phase tau in [0, 1] (0 at a, 1 at b).
double minimumJerk(double tau);

// A motion through the keys (at least one). Each segment takes the time a
// minimum-jerk move would (segmentDuration); at an inner key a joint moves
// on at the mean of its two neighbouring segments' mean velocities when they
// have one sign, else it stops there. Accelerations are zero at the keys.
// Then the gripper does `after` (kEngage holds payload `payload`).
sim::ArmMotion makeMotion(const std::vector<Eigen::VectorXd>& keys, const TimingOptions& o,
                          sim::GripperAction after = sim::GripperAction::kKeep, int payload = -1);

// A failed action that stops short and returns: along the very path of m
// (its waypoints), out to `fraction` in (0, 1) of its length (the largest
// joint's travel, summed over waypoints) and back to its start, each way
// timed by a minimum-jerk profile. Nothing is held or released after it.
sim::ArmMotion stopShortAndReturn(const sim::ArmMotion& m, double fraction, const TimingOptions& o);

}  // namespace pegaso::planner
