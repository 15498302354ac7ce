#include "controller/trajectory.h"

#include <algorithm>
#include <cmath>

namespace pegaso::controller {

double minimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}

double segmentDuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const TimingOptions& o) {
  double d = (b - a).cwiseAbs().maxCoeff();
  // Peak velocity of a minimum-jerk move is 1.875 d/T, peak acceleration 5.774 d/T^2.
  return std::max(
      {o.min_duration, 1.875 * d / o.max_velocity, std::sqrt(5.774 * d / o.max_acceleration)});
}

namespace {

std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

Motion makeMotion(const std::vector<Eigen::VectorXd>& keys, const TimingOptions& o,
                  GripperCommand after) {
  Motion m;
  m.after = after;
  m.t.push_back(0.0);
  m.q.push_back(toStd(keys.front()));
  double t0 = 0;
  for (size_t k = 1; k < keys.size(); ++k) {
    const Eigen::VectorXd& a = keys[k - 1];
    const Eigen::VectorXd& b = keys[k];
    if ((b - a).cwiseAbs().maxCoeff() < 1e-9) continue;
    double T = segmentDuration(a, b, o);
    int n = std::max(1, static_cast<int>(std::ceil(T / o.sample)));
    for (int i = 1; i <= n; ++i) {
      double tau = static_cast<double>(i) / n;
      m.t.push_back(t0 + tau * T);
      m.q.push_back(toStd(a + minimumJerk(tau) * (b - a)));
    }
    t0 += T;
  }
  return m;
}

std::vector<Eigen::VectorXd> stopShortAndReturn(const std::vector<Eigen::VectorXd>& keys,
                                                double fraction) {
  double total = 0;
  for (size_t k = 1; k < keys.size(); ++k) total += (keys[k] - keys[k - 1]).cwiseAbs().maxCoeff();
  double left = std::clamp(fraction, 0.0, 1.0) * total;
  std::vector<Eigen::VectorXd> out{keys.front()};
  for (size_t k = 1; k < keys.size(); ++k) {
    double length = (keys[k] - keys[k - 1]).cwiseAbs().maxCoeff();
    if (length >= left) {
      double w = length > 0 ? left / length : 0.0;
      out.push_back(keys[k - 1] + w * (keys[k] - keys[k - 1]));
      break;
    }
    left -= length;
    out.push_back(keys[k]);
  }
  for (size_t k = out.size() - 1; k-- > 0;) out.push_back(out[k]);
  return out;
}

}  // namespace pegaso::controller
