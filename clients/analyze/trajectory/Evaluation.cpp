#include "clients/analyze/trajectory/Evaluation.hpp"

#include <cstdio>

namespace thermolio::analyze {

namespace {

std::string span_text(const Trajectory& t) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.3f .. %.3f s", static_cast<double>(t.front().stamp_ns) * 1e-9,
                static_cast<double>(t.back().stamp_ns) * 1e-9);
  return buf;
}

}  // namespace

TrajectoryEvaluation evaluate_trajectory(const Trajectory& estimate, const Trajectory& truth,
                                         const EvaluationConfig& config, const std::string& estimate_name,
                                         const std::string& truth_name) {
  TrajectoryEvaluation ev;
  ev.estimate_poses = estimate.size();
  ev.truth_poses = truth.size();
  ev.association = associate(estimate, truth, config.association);
  const auto& poses = ev.association.poses;
  if (poses.size() < config.min_associated_poses || estimate.empty() || truth.empty()) {
    std::string why = estimate_name + ": only " + std::to_string(poses.size()) + " of " +
                      std::to_string(estimate.size()) + " poses overlap the truth " + truth_name;
    if (!estimate.empty() && !truth.empty()) {
      why += " (estimate " + span_text(estimate) + ", truth " + span_text(truth) + "; " +
             std::to_string(ev.association.skipped_outside_truth) + " outside the truth, " +
             std::to_string(ev.association.skipped_truth_gap) + " in truth gaps)";
    }
    throw InputError(why + "; at least " + std::to_string(config.min_associated_poses) + " needed");
  }
  ev.duration_s = static_cast<double>(poses.back().stamp_ns - poses.front().stamp_ns) * 1e-9;
  ev.path_length_m = true_path_distance_m(poses).back();
  ev.ate = absolute_error(poses, config.min_alignment_spread_m);
  for (double length_m : config.rpe_segment_lengths_m) ev.rpe.push_back(relative_error(poses, length_m));
  ev.end_drift = end_drift(poses, ev.path_length_m, config.end_drift);
  return ev;
}

void add_degenerate_drift(TrajectoryEvaluation& ev, const std::string& estimate_path) {
  ev.degenerate = degenerate_drift(ev.association.poses, ev.ate.alignment,
                                   util::read_degenerate_stretches(estimate_path));
}

}  // namespace thermolio::analyze
