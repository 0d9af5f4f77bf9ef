#include "clients/analyze/trajectory/RelativeError.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "clients/analyze/trajectory/Alignment.hpp"

namespace thermolio::analyze {

std::vector<double> true_path_distance_m(std::span<const AssociatedPose> poses) {
  std::vector<double> distance(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    distance[i] =
        distance[i - 1] + (poses[i].T_world_truth.translation() - poses[i - 1].T_world_truth.translation()).norm();
  }
  return distance;
}

RelativeError relative_error(std::span<const AssociatedPose> poses, double segment_length_m) {
  if (!(segment_length_m > 0)) {
    throw std::invalid_argument("relative_error: segment length " + std::to_string(segment_length_m) +
                                " m is not positive");
  }
  RelativeError out;
  out.segment_length_m = segment_length_m;
  const std::vector<double> distance = true_path_distance_m(poses);
  // A segment summed from many steps may miss L by rounding alone; that is still a segment of L.
  const double reach_m = segment_length_m * (1.0 - 1e-12);
  double sum_t = 0, sum_t2 = 0, sum_r = 0, sum_r2 = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (j < i) j = i;
    while (j < poses.size() && distance[j] - distance[i] < reach_m) ++j;   // j never moves back
    if (j == poses.size()) break;
    const Eigen::Isometry3d truth_motion = poses[i].T_world_truth.inverse() * poses[j].T_world_truth;
    const Eigen::Isometry3d estimate_motion = poses[i].T_world_estimate.inverse() * poses[j].T_world_estimate;
    const Eigen::Isometry3d error = truth_motion.inverse() * estimate_motion;
    const double t_pct = 100.0 * error.translation().norm() / segment_length_m;
    const double r_deg_per_m = rotation_angle_deg(error.linear()) / segment_length_m;
    sum_t += t_pct;
    sum_t2 += t_pct * t_pct;
    sum_r += r_deg_per_m;
    sum_r2 += r_deg_per_m * r_deg_per_m;
    ++out.segments;
  }
  if (out.segments > 0) {
    const double n = static_cast<double>(out.segments);
    out.translation_mean_pct = sum_t / n;
    out.translation_rmse_pct = std::sqrt(sum_t2 / n);
    out.rotation_mean_deg_per_m = sum_r / n;
    out.rotation_rmse_deg_per_m = std::sqrt(sum_r2 / n);
  }
  return out;
}

}  // namespace thermolio::analyze
