#include "clients/analyze/trajectory/EvaluationReport.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace thermolio::analyze {

namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

}  // namespace

std::string segment_key(double length_m) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%gm", length_m);
  return buf;
}

nlohmann::json evaluation_json(const TrajectoryEvaluation& ev, const ReportInputs& inputs,
                               const EvaluationConfig& config) {
  nlohmann::json j;
  j["name"] = inputs.name;
  j["estimate"] = inputs.estimate_path;
  j["truth"] = inputs.truth_path;
  j["estimate_poses"] = ev.estimate_poses;
  j["truth_poses"] = ev.truth_poses;
  j["poses"] = ev.association.poses.size();
  j["skipped"] = ev.association.skipped();
  j["skipped_outside_truth"] = ev.association.skipped_outside_truth;
  j["skipped_truth_gap"] = ev.association.skipped_truth_gap;
  j["max_time_gap_s"] = config.association.max_time_gap_s;
  j["duration_s"] = ev.duration_s;
  j["path_length_m"] = ev.path_length_m;
  j["ate_rmse_m"] = ev.ate.position_m.rmse;
  j["ate_mean_m"] = ev.ate.position_m.mean;
  j["ate_median_m"] = ev.ate.position_m.median;
  j["ate_max_m"] = ev.ate.position_m.max;
  j["ate_rot_rmse_deg"] = ev.ate.rotation_deg.rmse;
  j["ate_rot_mean_deg"] = ev.ate.rotation_deg.mean;
  j["ate_rot_max_deg"] = ev.ate.rotation_deg.max;
  const Eigen::Isometry3d& T = ev.ate.alignment.T_truth_estimate;
  const Eigen::Quaterniond q(T.linear());
  j["alignment_method"] = ev.ate.alignment.method == AlignmentMethod::Positions ? "positions" : "orientations";
  j["alignment_translation_m"] = {T.translation().x(), T.translation().y(), T.translation().z()};
  j["alignment_quaternion_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
  j["alignment_angle_deg"] = rotation_angle_deg(T.linear());
  for (const RelativeError& r : ev.rpe) {
    const std::string k = "rpe_" + segment_key(r.segment_length_m) + "_";
    const auto value = [&](double v) { return r.segments > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); };
    j[k + "segments"] = r.segments;
    j[k + "trans_pct"] = value(r.translation_mean_pct);
    j[k + "trans_rmse_pct"] = value(r.translation_rmse_pct);
    j[k + "rot_deg_per_m"] = value(r.rotation_mean_deg_per_m);
    j[k + "rot_rmse_deg_per_m"] = value(r.rotation_rmse_deg_per_m);
  }
  j["end_drift_m"] = ev.end_drift.drift_m;
  j["end_drift_pct"] = ev.end_drift.drift_pct;
  j["end_drift_alignment_poses"] = ev.end_drift.alignment_poses;
  j["end_drift_alignment_span_s"] = ev.end_drift.alignment_span_s;
  const DegenerateDrift& d = ev.degenerate;
  j["degenerate_stretches"] = d.stretches;
  j["degenerate_s"] = d.degenerate_s;
  j["window_drift_m"] = d.drift_m;
  j["degenerate_window_drift_m"] = d.degenerate_drift_m;
  j["drift_caught_pct"] = 100 * d.caught_fraction();
  j["worst_tracking_drift_m_s"] = d.worst_tracking_drift_m_s;
  return j;
}

std::string evaluation_table(const TrajectoryEvaluation& ev, const ReportInputs& inputs,
                             const EvaluationConfig& config) {
  std::string s;
  s += format("trajectory evaluation%s%s\n", inputs.name.empty() ? "" : ": ", inputs.name.c_str());
  s += format("  estimate  %s (%zu poses)\n", inputs.estimate_path.c_str(), ev.estimate_poses);
  s += format("  truth     %s (%zu poses)\n", inputs.truth_path.c_str(), ev.truth_poses);
  s += format("  associated %zu poses, skipped %zu (%zu outside the truth, %zu at truth gaps > %g s)\n",
              ev.association.poses.size(), ev.association.skipped(), ev.association.skipped_outside_truth,
              ev.association.skipped_truth_gap, config.association.max_time_gap_s);
  s += format("  duration %.2f s, true path length %.2f m\n\n", ev.duration_s, ev.path_length_m);
  const DegenerateDrift& d = ev.degenerate;
  s += format("  degenerate: %zu stretches, %.1f s; of the drift over %zu 1-s windows (%.2f m) %.0f %% inside them; "
              "fastest drift while tracking %.1f cm/s\n\n",
              d.stretches, d.degenerate_s, d.windows, d.drift_m, 100 * d.caught_fraction(),
              100 * d.worst_tracking_drift_m_s);
  s += format("  %-40s %-6s %10s %10s %10s %10s\n", "metric", "unit", "rmse", "mean", "median", "max");
  const auto& p = ev.ate.position_m;
  const auto& r = ev.ate.rotation_deg;
  s += format("  %-40s %-6s %10.2f %10.2f %10.2f %10.2f\n", "ATE position", "cm", 100 * p.rmse, 100 * p.mean,
              100 * p.median, 100 * p.max);
  s += format("  %-40s %-6s %10.3f %10.3f %10.3f %10.3f\n", "ATE rotation", "deg", r.rmse, r.mean, r.median,
              r.max);
  for (const RelativeError& e : ev.rpe) {
    const std::string label = format("RPE %g m", e.segment_length_m);
    if (e.segments == 0) {
      s += format("  %-40s %-6s %10s   (true path shorter than %g m)\n", (label + " (0 segments)").c_str(), "",
                  "n/a", e.segment_length_m);
      continue;
    }
    s += format("  %-40s %-6s %10.3f %10.3f\n", format("%s translation (%zu segments)", label.c_str(), e.segments).c_str(),
                "%", e.translation_rmse_pct, e.translation_mean_pct);
    s += format("  %-40s %-6s %10.4f %10.4f\n", (label + " rotation").c_str(), "deg/m", e.rotation_rmse_deg_per_m,
                e.rotation_mean_deg_per_m);
  }
  s += format("\n  ATE alignment: %s, rotation %.3f deg, translation %.3f m\n", to_string(ev.ate.alignment.method),
              rotation_angle_deg(ev.ate.alignment.T_truth_estimate.linear()),
              ev.ate.alignment.T_truth_estimate.translation().norm());
  s += format("  end drift %.3f m = %.3f %% of the path (aligned on the first %zu poses, %.2f s)\n",
              ev.end_drift.drift_m, ev.end_drift.drift_pct, ev.end_drift.alignment_poses,
              ev.end_drift.alignment_span_s);
  return s;
}

}  // namespace thermolio::analyze
