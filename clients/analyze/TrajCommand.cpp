#include "clients/analyze/TrajCommand.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "clients/analyze/JsonFile.hpp"
#include "clients/analyze/trajectory/EvaluationReport.hpp"
#include "clients/analyze/trajectory/TrajectoryPlot.hpp"

namespace thermolio::analyze {

namespace {

struct TrajOptions {
  std::string estimate_path, truth_path, truth_dir, png_path, json_path, name;
  EvaluationConfig evaluation;
  TrajectoryPlotConfig plot;
};

std::string resolve_truth(const TrajOptions& o) {
  if (o.truth_dir.empty()) return o.truth_path;
  std::error_code ec;
  if (!std::filesystem::is_directory(o.truth_dir, ec)) {
    throw InputError(o.truth_dir + ": not a folder (--truth-dir takes the simulator's FILE.truth folder)");
  }
  return (std::filesystem::path(o.truth_dir) / "trajectory.tum").string();
}

int run_traj(const TrajOptions& o) {
  ReportInputs inputs;
  TrajectoryEvaluation ev;
  try {
    inputs.estimate_path = o.estimate_path;
    inputs.truth_path = resolve_truth(o);
    inputs.name = o.name.empty() ? std::filesystem::path(o.estimate_path).stem().string() : o.name;
    const Trajectory estimate = read_tum_trajectory(inputs.estimate_path);
    const Trajectory truth = read_tum_trajectory(inputs.truth_path);
    ev = evaluate_trajectory(estimate, truth, o.evaluation, inputs.estimate_path, inputs.truth_path);
    add_degenerate_drift(ev, inputs.estimate_path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "thermolio-analyze traj: %s\n", e.what());
    return kExitBadInput;
  }
  std::fputs(evaluation_table(ev, inputs, o.evaluation).c_str(), stdout);
  std::fflush(stdout);
  int rc = kExitOk;
  // Each output on its own: a plot that fails still leaves the JSON the scripts read.
  if (!o.json_path.empty()) {
    try {
      write_json_file(o.json_path, evaluation_json(ev, inputs, o.evaluation));
      std::printf("  report: %s\n", o.json_path.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "thermolio-analyze traj: %s\n", e.what());
      rc = kExitOutputError;
    }
  }
  if (!o.png_path.empty()) {
    try {
      TrajectoryPlotConfig plot = o.plot;
      plot.label = inputs.name;
      write_trajectory_plot(o.png_path, ev, plot);
      std::printf("  plot: %s (%dx%d)\n", o.png_path.c_str(), plot.width_px, plot.height_px);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "thermolio-analyze traj: %s\n", e.what());
      rc = kExitOutputError;
    }
  }
  return rc;
}

}  // namespace

Subcommand add_traj_command(CLI::App& parent) {
  auto o = std::make_shared<TrajOptions>();
  CLI::App* app = parent.add_subcommand(
      "traj",
      "Evaluate an estimated trajectory against the truth: ATE RMSE after SE(3) alignment, RPE over path-length\n"
      "segments (KITTI), end drift after aligning on the start. Both files in TUM format (t x y z qx qy qz qw,\n"
      "t in seconds); the truth is interpolated at the estimate's stamps.");
  app->add_option("-e,--estimate", o->estimate_path, "Estimated trajectory (TUM), e.g. from --trajectory-out")
      ->required();
  auto* truth = app->add_option("-t,--truth", o->truth_path, "Ground-truth trajectory (TUM)");
  auto* truth_dir =
      app->add_option("--truth-dir", o->truth_dir, "The simulator's FILE.truth folder (uses its trajectory.tum)");
  truth->excludes(truth_dir);
  truth_dir->excludes(truth);
  app->add_option("--png", o->png_path, "Write a plot of both trajectories (PNG)");
  app->add_option("--png-width", o->plot.width_px, "Plot width in pixels")
      ->check(CLI::Range(320, 10000))->capture_default_str();
  app->add_option("--png-height", o->plot.height_px, "Plot height in pixels")
      ->check(CLI::Range(240, 10000))->capture_default_str();
  app->add_flag("--colour-by-error,--color-by-error", o->plot.colour_by_error,
                "Colour the estimate in the plot by its ATE error");
  app->add_option("--json", o->json_path, "Write the figures as JSON (keys: ate_rmse_m, rpe_1m_trans_pct, ...)");
  app->add_option("--max-time-gap-s", o->evaluation.association.max_time_gap_s,
                  "Skip estimates whose bracketing truth samples are farther apart")
      ->check(CLI::Range(1e-6, 3600.0))->capture_default_str();
  app->add_option("--rpe-lengths-m", o->evaluation.rpe_segment_lengths_m, "RPE segment lengths (true path)")
      ->check(CLI::Range(0.01, 1e6))->capture_default_str();
  app->add_option("--drift-window-s", o->evaluation.end_drift.alignment_window_s,
                  "End drift: align on the poses of the first seconds ...")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  app->add_option("--drift-min-poses", o->evaluation.end_drift.alignment_min_poses,
                  "... or on at least this many first poses")
      ->check(CLI::Range(1, 1000000))->capture_default_str();
  app->add_option("-n,--name", o->name, "Label of the run in the table, JSON and plot (default: estimate's name)");
  app->callback([truth, truth_dir] {
    if (truth->count() == 0 && truth_dir->count() == 0) {
      throw CLI::RequiredError("traj: one of --truth or --truth-dir");
    }
  });
  return {app, [o] { return run_traj(*o); }};
}

}  // namespace thermolio::analyze
