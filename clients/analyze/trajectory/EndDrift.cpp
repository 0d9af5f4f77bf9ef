#include "clients/analyze/trajectory/EndDrift.hpp"

#include <algorithm>
#include <stdexcept>

namespace thermolio::analyze {

EndDrift end_drift(std::span<const AssociatedPose> poses, double path_length_m, const EndDriftConfig& config) {
  if (poses.empty()) throw std::invalid_argument("end_drift: no poses");
  const int64_t window_ns = static_cast<int64_t>(config.alignment_window_s * 1e9);
  std::size_t n = 0;
  while (n < poses.size() && poses[n].stamp_ns - poses.front().stamp_ns <= window_ns) ++n;
  n = std::min(poses.size(), std::max(n, config.alignment_min_poses));
  EndDrift out;
  out.alignment = align_orientations(poses.first(n));
  out.alignment_poses = n;
  out.alignment_span_s = static_cast<double>(poses[n - 1].stamp_ns - poses.front().stamp_ns) * 1e-9;
  const AssociatedPose& last = poses.back();
  out.drift_m =
      (out.alignment.T_truth_estimate * last.T_world_estimate.translation() - last.T_world_truth.translation()).norm();
  out.drift_pct = path_length_m > 0 ? 100.0 * out.drift_m / path_length_m : 0.0;
  return out;
}

}  // namespace thermolio::analyze
