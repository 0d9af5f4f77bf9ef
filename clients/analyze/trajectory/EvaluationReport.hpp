#pragma once
// An evaluation as a readable table and as flat JSON (keys with units, read by the benchmark scripts).
#include <nlohmann/json.hpp>
#include <string>

#include "clients/analyze/trajectory/Evaluation.hpp"

namespace thermolio::analyze {

struct ReportInputs {
  std::string name;            // the run's label
  std::string estimate_path, truth_path;
};

// Keys: name, estimate, truth, estimate_poses, truth_poses, poses (associated), skipped,
// skipped_outside_truth, skipped_truth_gap, max_time_gap_s, duration_s, path_length_m,
// ate_rmse_m, ate_mean_m, ate_median_m, ate_max_m, ate_rot_rmse_deg, ate_rot_mean_deg, ate_rot_max_deg,
// alignment_method, alignment_translation_m [x,y,z], alignment_quaternion_xyzw [x,y,z,w], alignment_angle_deg,
// per RPE length L (e.g. "1m", "10m", "0.5m"): rpe_<L>_segments, rpe_<L>_trans_pct (mean),
// rpe_<L>_trans_rmse_pct, rpe_<L>_rot_deg_per_m (mean), rpe_<L>_rot_rmse_deg_per_m (null when no segment),
// end_drift_m, end_drift_pct, end_drift_alignment_poses, end_drift_alignment_span_s,
// degenerate_stretches, degenerate_s, window_drift_m, degenerate_window_drift_m, drift_caught_pct,
// worst_tracking_drift_m_s (DegenerateDrift.hpp).
nlohmann::json evaluation_json(const TrajectoryEvaluation& ev, const ReportInputs& inputs,
                               const EvaluationConfig& config);

// "1m", "10m", "0.5m": the segment length as it appears in the JSON keys.
std::string segment_key(double length_m);

std::string evaluation_table(const TrajectoryEvaluation& ev, const ReportInputs& inputs,
                             const EvaluationConfig& config);

}  // namespace thermolio::analyze
