#pragma once
// One trajectory evaluation: association, ATE, RPE per segment length, end drift. Only wires the stages.
#include <string>
#include <vector>

#include "clients/analyze/trajectory/AbsoluteError.hpp"
#include "clients/analyze/trajectory/Association.hpp"
#include "clients/analyze/trajectory/DegenerateDrift.hpp"
#include "clients/analyze/trajectory/EndDrift.hpp"
#include "clients/analyze/trajectory/RelativeError.hpp"

namespace thermolio::analyze {

struct EvaluationConfig {
  AssociationConfig association;
  std::vector<double> rpe_segment_lengths_m{1.0, 10.0};
  EndDriftConfig end_drift;
  // Below this spread of the true positions across their main direction (a straight line, a static run)
  // the ATE alignment takes its rotation from the orientations; see align_positions().
  double min_alignment_spread_m = 0.05;
  // Fewer associated poses than this is "no overlap" (an alignment and its statistics need some).
  std::size_t min_associated_poses = 3;
};

struct TrajectoryEvaluation {
  std::size_t estimate_poses = 0, truth_poses = 0;
  Association association;            // poses (the associated pairs) and the skip counts
  double duration_s = 0;              // first to last associated pose
  double path_length_m = 0;           // of the truth at the associated stamps
  AbsoluteError ate;
  std::vector<RelativeError> rpe;     // one per EvaluationConfig::rpe_segment_lengths_m, same order
  EndDrift end_drift;
  // Filled by the caller that has the estimate's file (its degenerate-stretch comments): add_degenerate_drift.
  DegenerateDrift degenerate;
};

// Reads the degenerate stretches of the estimate's TUM file into ev.degenerate (window drift against them).
void add_degenerate_drift(TrajectoryEvaluation& ev, const std::string& estimate_path);

// Throws InputError naming both inputs when fewer than min_associated_poses estimates overlap the truth.
TrajectoryEvaluation evaluate_trajectory(const Trajectory& estimate, const Trajectory& truth,
                                         const EvaluationConfig& config, const std::string& estimate_name,
                                         const std::string& truth_name);

}  // namespace thermolio::analyze
