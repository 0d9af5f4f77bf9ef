#pragma once
// Does the LIO's degeneracy flag catch the drift the truth shows? The run is cut into windows of window_s;
// each window's drift is |R_align (p_est(end) - p_est(start)) - (p_truth(end) - p_truth(start))| (the
// estimate's displacement against the true one, in the truth's frame), and a window belongs to a degenerate
// stretch when its middle does (the stretches the daemon wrote into the trajectory file,
// common/util/TumDegenerateNotes.hpp). An honest flag puts most of the drift inside the stretches; drift
// outside them, especially a fast one, is degeneracy the LIO did not report.
#include <span>
#include <vector>

#include "clients/analyze/trajectory/Alignment.hpp"
#include "clients/analyze/trajectory/Association.hpp"
#include "common/util/TumDegenerateNotes.hpp"

namespace thermolio::analyze {

struct DegenerateDrift {
  std::size_t stretches = 0;
  double degenerate_s = 0;              // flagged time overlapping the associated poses
  std::size_t windows = 0, degenerate_windows = 0;
  double drift_m = 0;                   // sum of the windows' drift
  double degenerate_drift_m = 0;        // of that, in windows inside a stretch
  double worst_tracking_drift_m_s = 0;  // the fastest drift (m per s of window) outside every stretch
  double caught_fraction() const { return drift_m > 0 ? degenerate_drift_m / drift_m : 0.0; }
};

DegenerateDrift degenerate_drift(std::span<const AssociatedPose> poses, const Alignment& alignment,
                                 const std::vector<util::DegenerateStretch>& stretches, double window_s = 1.0);

}  // namespace thermolio::analyze
