#pragma once
// Absolute trajectory error (Sturm et al. 2012, TUM RGB-D): the estimate aligned onto the truth by one
// rigid transform over the whole run, then the position error per pose (and the rotation error of the
// aligned orientation).
#include <span>
#include <vector>

#include "clients/analyze/trajectory/Alignment.hpp"
#include "clients/analyze/trajectory/ErrorStatistics.hpp"

namespace thermolio::analyze {

struct AbsoluteError {
  Alignment alignment;
  ErrorStatistics position_m;            // |T p_estimate - p_truth|
  ErrorStatistics rotation_deg;          // angle of R_truth^T (R_align R_estimate)
  std::vector<double> position_error_m;  // per pose, in the order of the poses (for plots)
};

// min_alignment_spread_m: see align_positions().
AbsoluteError absolute_error(std::span<const AssociatedPose> poses, double min_alignment_spread_m);

// The per-pose errors of `poses` under a given alignment.
AbsoluteError absolute_error(std::span<const AssociatedPose> poses, const Alignment& alignment);

}  // namespace thermolio::analyze
