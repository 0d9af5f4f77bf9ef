#include "clients/analyze/trajectory/DegenerateDrift.hpp"

#include <algorithm>

namespace thermolio::analyze {

DegenerateDrift degenerate_drift(std::span<const AssociatedPose> poses, const Alignment& alignment,
                                 const std::vector<util::DegenerateStretch>& stretches, double window_s) {
  DegenerateDrift d;
  d.stretches = stretches.size();
  if (poses.size() < 2 || !(window_s > 0)) return d;
  const int64_t first_ns = poses.front().stamp_ns, last_ns = poses.back().stamp_ns;
  for (const auto& s : stretches) {
    const int64_t a = std::max(s.start_ns, first_ns), b = std::min(s.end_ns, last_ns);
    if (b > a) d.degenerate_s += double(b - a) * 1e-9;
  }
  const auto flagged = [&](int64_t t) {
    return std::any_of(stretches.begin(), stretches.end(),
                       [&](const util::DegenerateStretch& s) { return t >= s.start_ns && t < s.end_ns; });
  };
  const Eigen::Matrix3d R = alignment.T_truth_estimate.linear();
  const auto window_ns = static_cast<int64_t>(window_s * 1e9);
  std::size_t start = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    if (poses[i].stamp_ns - poses[start].stamp_ns < window_ns && i + 1 < poses.size()) continue;
    const AssociatedPose &a = poses[start], &b = poses[i];
    const Eigen::Vector3d moved_est = R * (b.T_world_estimate.translation() - a.T_world_estimate.translation());
    const Eigen::Vector3d moved_true = b.T_world_truth.translation() - a.T_world_truth.translation();
    const double drift = (moved_est - moved_true).norm();
    const double span_s = double(b.stamp_ns - a.stamp_ns) * 1e-9;
    ++d.windows;
    d.drift_m += drift;
    if (flagged(a.stamp_ns + (b.stamp_ns - a.stamp_ns) / 2)) {
      ++d.degenerate_windows;
      d.degenerate_drift_m += drift;
    } else if (span_s > 0) {
      d.worst_tracking_drift_m_s = std::max(d.worst_tracking_drift_m_s, drift / span_s);
    }
    start = i;
  }
  return d;
}

}  // namespace thermolio::analyze
