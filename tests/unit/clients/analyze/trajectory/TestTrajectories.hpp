#pragma once
// Analytic trajectories shared by the analyze tests.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

#include "clients/analyze/trajectory/TumTrajectory.hpp"

namespace thermolio::analyze::test {

inline constexpr int64_t kEpochNs = 1'700'000'000'000'000'000;   // a UTC stamp of 2023, as the rig writes

inline StampedPose make_pose(int64_t stamp_ns, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  StampedPose s;
  s.stamp_ns = stamp_ns;
  s.position_m = p;
  s.orientation = q.normalized();
  return s;
}

// Samples pose_at(stamp) every period_ns from start_ns for duration_ns (inclusive of the start).
inline Trajectory sample(const std::function<StampedPose(int64_t stamp_ns)>& pose_at, int64_t start_ns,
                         int64_t period_ns, int64_t duration_ns) {
  Trajectory out;
  for (int64_t t = 0; t <= duration_ns; t += period_ns) out.push_back(pose_at(start_ns + t));
  return out;
}

// A 3-D loop (figure of eight with height changes and a turning heading): positions span all axes, so
// an SE(3) alignment on them is well determined. Time from kEpochNs.
inline StampedPose lissajous(int64_t stamp_ns) {
  const double t_s = static_cast<double>(stamp_ns - kEpochNs) * 1e-9;
  const Eigen::Vector3d p(12 * std::cos(0.21 * t_s), 6 * std::sin(0.42 * t_s), 1.4 + 0.5 * std::sin(0.9 * t_s));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3 * t_s, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2 * std::sin(t_s), Eigen::Vector3d::UnitX()));
  return make_pose(stamp_ns, p, q);
}

}  // namespace thermolio::analyze::test
