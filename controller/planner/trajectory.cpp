#include "controller/planner/trajectory.h"

#include <algorithm>
#include <cmath>

namespace pegaso::planner {

namespace {

std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

double minimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}

double velocityLimit(const TimingOptions& o, int j) {
  const auto& v = o.joint_velocity;
  return j < static_cast<int>(v.size()) ? std::min(o.max_velocity, v[j]) : o.max_velocity;
}

double accelerationLimit(const TimingOptions& o, int j) {
  const auto& a = o.joint_acceleration;
  return j < static_cast<int>(a.size()) ? std::min(o.max_acceleration, a[j]) : o.max_acceleration;
}

double segmentDuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const TimingOptions& o) {
  // Peak velocity of a minimum-jerk move is 1.875 d/T, peak acceleration 5.774 d/T^2.
  double T = o.min_duration;
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    const double d = std::abs(b[j] - a[j]);
    const int i = static_cast<int>(j);
    T = std::max(
        {T, 1.875 * d / velocityLimit(o, i), std::sqrt(5.774 * d / accelerationLimit(o, i))});
  }
  return T;
}

sim::ArmMotion makeMotion(const std::vector<Eigen::VectorXd>& keys, const TimingOptions& o,
                          sim::GripperAction after, int payload) {
  // Keys that move, with each segment's duration.
  std::vector<Eigen::VectorXd> k{keys.front()};
  std::vector<double> T;
  for (size_t i = 1; i < keys.size(); ++i) {
    if ((keys[i] - k.back()).cwiseAbs().maxCoeff() < 1e-9) continue;
    T.push_back(segmentDuration(k.back(), keys[i], o));
    k.push_back(keys[i]);
  }
  // Velocities at the keys: zero at both ends.
  const Eigen::Index n = k.front().size();
  std::vector<Eigen::VectorXd> v(k.size(), Eigen::VectorXd::Zero(n));
  for (size_t i = 1; i + 1 < k.size(); ++i) {
    Eigen::VectorXd in = (k[i] - k[i - 1]) / T[i - 1], out = (k[i + 1] - k[i]) / T[i];
    for (Eigen::Index j = 0; j < n; ++j)
      v[i][j] = in[j] * out[j] > 0 ? 0.5 * (in[j] + out[j]) : 0.0;
  }
  sim::ArmMotion m;
  m.after = after;
  m.payload = after == sim::GripperAction::kEngage ? payload : -1;
  m.t.push_back(0.0);
  m.q.push_back(toStd(k.front()));
  double t0 = 0;
  for (size_t s = 0; s < T.size(); ++s) {
    // Quintic Hermite from (k[s], v[s], 0) to (k[s+1], v[s+1], 0) over T[s].
    const double D = T[s];
    const Eigen::VectorXd d = k[s + 1] - k[s], va = v[s] * D, vb = v[s + 1] * D;
    const int steps = std::max(1, static_cast<int>(std::ceil(D / o.sample)));
    for (int i = 1; i <= steps; ++i) {
      const double u = static_cast<double>(i) / steps, u2 = u * u, u3 = u2 * u;
      const double h_d = u3 * (10 - 15 * u + 6 * u2);            // position blend
      const double h_a = u - 6 * u3 + 8 * u3 * u - 3 * u3 * u2;  // start velocity
      const double h_b = -4 * u3 + 7 * u3 * u - 3 * u3 * u2;     // end velocity
      m.t.push_back(t0 + u * D);
      m.q.push_back(toStd(k[s] + h_d * d + h_a * va + h_b * vb));
    }
    t0 += D;
  }
  return m;
}

sim::ArmMotion stopShortAndReturn(const sim::ArmMotion& m, double fraction,
                                  const TimingOptions& o) {
  // Arc length at each waypoint.
  std::vector<double> arc{0.0};
  for (size_t i = 1; i < m.q.size(); ++i) {
    double step = 0;
    for (size_t j = 0; j < m.q[i].size(); ++j)
      step = std::max(step, std::abs(m.q[i][j] - m.q[i - 1][j]));
    arc.push_back(arc.back() + step);
  }
  auto at = [&](double s) {
    size_t i = std::upper_bound(arc.begin(), arc.end(), s) - arc.begin();
    if (i == 0) return m.q.front();
    if (i >= arc.size()) return m.q.back();
    const double w = (s - arc[i - 1]) / (arc[i] - arc[i - 1]);
    std::vector<double> q(m.q[i].size());
    for (size_t j = 0; j < q.size(); ++j) q[j] = m.q[i - 1][j] + w * (m.q[i][j] - m.q[i - 1][j]);
    return q;
  };
  const double stop = std::clamp(fraction, 0.0, 1.0) * arc.back();
  // One way's duration: a minimum-jerk move of that length, within every
  // joint's limits, a joint moving at most `share` of the arc's rate.
  double T = o.min_duration;
  for (int j = 0; j < static_cast<int>(m.q.front().size()); ++j) {
    double share = 0;
    for (size_t i = 1; i < m.q.size() && arc[i - 1] < stop; ++i)
      if (arc[i] > arc[i - 1])
        share = std::max(share, std::abs(m.q[i][j] - m.q[i - 1][j]) / (arc[i] - arc[i - 1]));
    T = std::max({T, 1.875 * stop * share / velocityLimit(o, j),
                  std::sqrt(5.774 * stop * share / accelerationLimit(o, j))});
  }
  const int n = std::max(1, static_cast<int>(std::ceil(T / o.sample)));
  sim::ArmMotion out;
  for (int i = 0; i <= 2 * n; ++i) {
    const double phase = i <= n ? minimumJerk(static_cast<double>(i) / n)
                                : 1 - minimumJerk(static_cast<double>(i - n) / n);
    out.t.push_back(T * i / n);
    out.q.push_back(at(stop * phase));
  }
  return out;
}

}  // namespace pegaso::planner
