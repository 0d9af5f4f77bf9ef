#pragma once
// Pairs every estimated pose with the truth at the same instant: the truth (200 Hz in the simulator) is
// interpolated between the two samples that bracket the estimate's stamp, linearly in position and by
// slerp in rotation. Estimates outside the truth's time span, or whose bracketing samples are farther
// apart than max_time_gap_s (a hole in the truth), are skipped and counted, never extrapolated.
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "clients/analyze/trajectory/TumTrajectory.hpp"

namespace thermolio::analyze {

struct AssociationConfig {
  // Largest spacing of the two truth samples around an estimate; 0.02 s = four 200 Hz periods.
  double max_time_gap_s = 0.02;
};

struct AssociatedPose {
  int64_t stamp_ns = 0;
  Eigen::Isometry3d T_world_estimate = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_truth = Eigen::Isometry3d::Identity();
};

struct Association {
  std::vector<AssociatedPose> poses;
  std::size_t skipped_outside_truth = 0;   // stamp before the first or after the last truth sample
  std::size_t skipped_truth_gap = 0;       // bracketing truth samples more than max_time_gap_s apart
  std::size_t skipped() const { return skipped_outside_truth + skipped_truth_gap; }
};

// The pose between `a` and `b` (a.stamp_ns <= stamp_ns <= b.stamp_ns, a before b) at stamp_ns.
Eigen::Isometry3d interpolate_pose(const StampedPose& a, const StampedPose& b, int64_t stamp_ns);

// Both trajectories must have increasing stamps (read_tum_trajectory guarantees it); throws
// std::invalid_argument otherwise.
Association associate(const Trajectory& estimate, const Trajectory& truth, const AssociationConfig& config);

}  // namespace thermolio::analyze
