#pragma once
// Relative pose error over path-length segments, as the KITTI odometry benchmark defines it (Geiger et
// al. 2012, devkit evaluate_odometry.cpp): from every pose i, the first pose j at least L metres of TRUE
// path later; the error of the estimated relative motion, E = (T_truth_i^-1 T_truth_j)^-1 (T_est_i^-1
// T_est_j), as |t(E)| / L in percent and angle(E) / L in degrees per metre. Independent of any alignment.
#include <cstddef>
#include <span>
#include <vector>

#include "clients/analyze/trajectory/Association.hpp"

namespace thermolio::analyze {

struct RelativeError {
  double segment_length_m = 0;
  std::size_t segments = 0;        // 0 when the true path is shorter than the segment
  double translation_mean_pct = 0, translation_rmse_pct = 0;
  double rotation_mean_deg_per_m = 0, rotation_rmse_deg_per_m = 0;
};

// Cumulative true path length at every pose (first 0).
std::vector<double> true_path_distance_m(std::span<const AssociatedPose> poses);

RelativeError relative_error(std::span<const AssociatedPose> poses, double segment_length_m);

}  // namespace thermolio::analyze
