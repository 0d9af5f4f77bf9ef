#pragma once
// Drift at the end of a run: the estimate aligned on its first seconds only (where an odometry starts at
// the truth's state), then the distance of its last position from the truth's. This is what a whole-run
// alignment (ATE) hides: ATE spreads the final error over the run.
#include <cstddef>
#include <span>

#include "clients/analyze/trajectory/Alignment.hpp"

namespace thermolio::analyze {

struct EndDriftConfig {
  double alignment_window_s = 2.0;            // align on the poses of the first 2 s ...
  std::size_t alignment_min_poses = 20;       // ... or the first 20 poses, whichever are more
};

struct EndDrift {
  Alignment alignment;                // from the window, by orientations (a static start fixes no rotation
                                      // from positions alone)
  std::size_t alignment_poses = 0;
  double alignment_span_s = 0;        // time from the first to the last pose of the window
  double drift_m = 0;                 // |p_est(end) - p_truth(end)| after the window's alignment
  double drift_pct = 0;               // of path_length_m; 0 when the path length is 0
};

EndDrift end_drift(std::span<const AssociatedPose> poses, double path_length_m, const EndDriftConfig& config);

}  // namespace thermolio::analyze
