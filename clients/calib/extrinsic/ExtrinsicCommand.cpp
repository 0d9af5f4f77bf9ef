// thermolio-calib extrinsic: targetless LiDAR-thermal extrinsic calibration (paper §3.3) on a recording of
// a static scene, on one the simulator makes (--sim), or on files of one or several still positions
// (--cloud/--image pairs). Capture(s) (common/calib/capture) -> LiDAR edges (common/calib/lidar_edges) +
// thermal edges per capture, one MLE solve over all of them (common/calib/extrinsic) -> T_cam_lidar, scored
// against a truth rig, optionally over many random initial errors (--trials).
#include "clients/calib/extrinsic/ExtrinsicCommand.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <numbers>
#include <random>

#include "clients/calib/command_config/CommandConfig.hpp"
#include "clients/calib/extrinsic/ExportStillCommand.hpp"
#include "clients/calib/extrinsic/InitialGuess.hpp"
#include "clients/calib/extrinsic/PoseScore.hpp"
#include "clients/calib/extrinsic/SimInput.hpp"
#include "clients/calib/extrinsic/TrialStatistics.hpp"
#include "clients/calib/sim_input/SimProgram.hpp"
#include "common/calib/extrinsic/ExtrinsicFigures.hpp"
#include "common/calib/extrinsic/ExtrinsicSolver.hpp"
#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdgeExtractor.hpp"
#include "common/calib/procedures/ExtrinsicProcedure.hpp"
#include "common/calib/recording_io/CaptureFromRecording.hpp"
#include "common/calib/recording_io/StillFiles.hpp"
#include "common/util/Logging.hpp"

namespace thermolio::calib_cli {
namespace {

using nlohmann::json;

struct ExtrinsicOptions {
  bool sim = false;
  std::string recording;
  std::vector<std::string> clouds, images;  // --cloud/--image: one pair per still position, in order
  std::string rig_path;
  std::string truth_path;
  std::string write_rig;
  std::string out_dir = "calib-out";
  std::string work_dir = "calib-work";
  bool json_output = false;
  bool no_figures = false;
  double init_error_deg = 3.0;
  double init_error_m = 0.10;
  bool init_error_given = false;
  std::uint64_t seed = 1;
  int trials = 0;
  bool unweighted = false;           // shorthand: extrinsic.solver.use_noise_model=false
  bool no_coarse_search = false;     // shorthand: extrinsic.solver.coarse_search=false
  std::optional<double> start_s;     // shorthand: extrinsic.capture.start_s
  std::optional<double> duration_s;  // shorthand: extrinsic.capture.duration_s
  double sim_frame_rate_hz = 50.0;
  std::string sim_scene = "calibration";
  std::string sim_trajectory = "calib-tripod";
  std::string sim_program;
  ConvergenceTolerance tolerance;
  std::optional<std::string> device_id;  // shorthand: extrinsic.capture.device_id
  CommandConfig config;                  // --config, --set, --print-default-config, --print-config
};

json score_json(const PoseScore& s) {
  return {{"rotation_error_deg", s.rotation_deg},
          {"translation_error_m", s.translation_m},
          {"rotation_error_axis_deg", axis_json(s.rotation_axis_deg)},
          {"translation_error_axis_m", axis_json(s.translation_axis_m)}};
}

calib::ExtrinsicSolverConfig solver_config(const ExtrinsicSettings& settings, bool noise_model) {
  calib::ExtrinsicSolverConfig c = settings.procedure.solver;
  c.use_noise_model = noise_model;
  return c;
}

// Prints the one JSON object (--json) or a readable summary, and writes it to <out>/extrinsic_report.json.
void emit(const ExtrinsicOptions& o, const json& report, const std::string& summary) {
  if (o.json_output) {
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    std::printf("%s", summary.c_str());
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  std::ofstream file(std::filesystem::path(o.out_dir) / "extrinsic_report.json");
  if (file) file << report.dump(2) << "\n";
  if (!file) spdlog::warn("could not write {}/extrinsic_report.json", o.out_dir);
}

std::string format_score(const char* label, const PoseScore& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s rotation %.4f deg (axes %+.4f %+.4f %+.4f), translation %.4f m (axes %+.4f %+.4f %+.4f)\n", label,
                s.rotation_deg, s.rotation_axis_deg.x(), s.rotation_axis_deg.y(), s.rotation_axis_deg.z(),
                s.translation_m, s.translation_axis_m.x(), s.translation_axis_m.y(), s.translation_axis_m.z());
  return line;
}

std::string format_statistics(const TrialStatistics& t) {
  const AxisStatistics r = t.rotation_deg(), x = t.translation_m();
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%-10s converged %zu/%zu (%.0f %%)\n"
                "           rotation deg   mean %+.4f %+.4f %+.4f  std %.4f %.4f %.4f  max|.| %.4f %.4f %.4f\n"
                "           translation m  mean %+.4f %+.4f %+.4f  std %.4f %.4f %.4f  max|.| %.4f %.4f %.4f\n",
                t.to_json()["solver"].get<std::string>().c_str(), t.converged(), t.trials(),
                100.0 * t.convergence_rate(), r.mean.x(), r.mean.y(), r.mean.z(), r.std_dev.x(), r.std_dev.y(),
                r.std_dev.z(), r.max_abs.x(), r.max_abs.y(), r.max_abs.z(), x.mean.x(), x.mean.y(), x.mean.z(),
                x.std_dev.x(), x.std_dev.y(), x.std_dev.z(), x.max_abs.x(), x.max_abs.y(), x.max_abs.z());
  return buf;
}

void write_figures(const ExtrinsicOptions& o, const ExtrinsicSettings& settings,
                   const calib::StaticCapture& capture, const calib::ThermalEdges& thermal,
                   const calib::LidarEdges& lidar, const camera::CameraIntrinsics& intrinsics,
                   const Eigen::Isometry3d& T, const std::string& prefix, json& report) {
  if (o.no_figures) return;
  calib::ExtrinsicFigureInput in;
  in.temperature_c = &capture.temperature_c;
  in.thermal_edges = &thermal;
  in.cloud_lidar_m = capture.points_lidar_m;
  in.lidar_edges = &lidar;
  in.intrinsics = intrinsics;
  in.T_cam_lidar = T;
  try {
    const calib::ExtrinsicFigurePaths paths =
        calib::write_extrinsic_figures(in, o.out_dir, prefix, settings.figures);
    report["figures"][prefix] = {{"thermal_edges", paths.thermal_edges_png},
                                 {"lidar_depth", paths.depth_overlay_png},
                                 {"colourised_cloud", paths.colourised_cloud_png}};
    spdlog::info("figures: {}, {}, {}", paths.thermal_edges_png, paths.depth_overlay_png, paths.colourised_cloud_png);
  } catch (const std::exception& e) {
    spdlog::warn("figures not written: {}", e.what());
  }
}

// One still position as the solver sees it: the capture and its edges.
struct Position {
  calib::StaticCapture capture;
  std::string image_kind = "raw_dn16";  // of the mean image, see calib::StillImageKind
  calib::LidarEdges lidar;
  calib::ThermalEdges thermal;
};

// The estimate as a 4x4 row-major matrix (--json's T_cam_lidar).
json matrix_json(const Eigen::Isometry3d& T) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

int run_extrinsic(const ExtrinsicOptions& o, const ExtrinsicSettings& settings) {
  util::setup_logging("thermolio-calib", "info");
  const bool files = !o.clouds.empty() || !o.images.empty();
  if (int(o.sim) + int(!o.recording.empty()) + int(files) != 1) {
    std::fprintf(stderr, "thermolio-calib extrinsic: give exactly one of --sim, --recording and --cloud/--image\n");
    return kExitBadInput;
  }
  if (o.clouds.size() != o.images.size()) {
    std::fprintf(stderr,
                 "thermolio-calib extrinsic: %zu --cloud but %zu --image: give them in pairs, one pair per still "
                 "position\n",
                 o.clouds.size(), o.images.size());
    return kExitBadInput;
  }
  if (!o.sim && o.rig_path.empty()) {
    std::fprintf(stderr, "thermolio-calib extrinsic: %s needs --rig RIG.yaml (the initial guess and camera)\n",
                 files ? "--cloud/--image" : "--recording");
    return kExitBadInput;
  }
  if (o.trials < 0 || !(o.init_error_deg >= 0) || !(o.init_error_m >= 0)) {
    std::fprintf(stderr, "thermolio-calib extrinsic: --trials, --init-error-deg and --init-error-m must be >= 0\n");
    return kExitBadInput;
  }

  // Inputs: the recording or files, the rig to start from, the truth to score against.
  std::optional<rig::RigCalibration> truth;
  rig::RigCalibration rig;
  std::string recording = o.recording;
  try {
    if (o.sim) {
      SimInputConfig sc;
      sc.work_dir = o.work_dir;
      sc.duration_s = std::max(settings.capture.duration_s + settings.capture.start_s, 1.0);
      sc.thermal_frame_rate_hz = o.sim_frame_rate_hz;
      sc.seed = o.seed;
      sc.scene = o.sim_scene;
      sc.trajectory = o.sim_trajectory;
      sc.sim_program = o.sim_program;
      const SimInput input = record_sim_input(sc);
      recording = input.recording;
      truth = input.truth;
      rig = input.truth;
    }
    if (!o.rig_path.empty()) rig = rig::RigCalibration::load_file(o.rig_path);
    if (!o.truth_path.empty()) truth = rig::RigCalibration::load_file(o.truth_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-calib extrinsic: %s\n", e.what());
    return kExitBadInput;
  }

  json report = {{"procedure", "extrinsic"}, {"source", o.sim ? "sim" : files ? "files" : recording}};
  if (!files) report["recording"] = recording;
  std::vector<Position> positions;
  try {
    const calib::CaptureConfig& cc = settings.capture;
    if (files) {
      for (std::size_t i = 0; i < o.clouds.size(); ++i) {
        spdlog::info("capture {}/{}: {} + {}", i + 1, o.clouds.size(), o.clouds[i], o.images[i]);
        calib::StillImageKind kind{};
        Position p;
        p.capture = calib::capture_from_files(o.clouds[i], o.images[i], rig.camera.radiometry, cc, &kind);
        p.image_kind = calib::still_image_kind_name(kind);
        positions.push_back(std::move(p));
      }
    } else {
      spdlog::info("capture: {} from {:.1f} s for {:.1f} s", recording, cc.start_s, cc.duration_s);
      Position p;
      p.capture = calib::capture_from_recording(recording, rig.camera.radiometry, cc);
      positions.push_back(std::move(p));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-calib extrinsic: %s\n", e.what());
    return kExitBadInput;
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const calib::StaticCapture& c = positions[i].capture;
    const std::string image = files ? o.images[i] : recording;
    if (c.temperature_c.cols != rig.camera.intrinsics.width_px || c.temperature_c.rows != rig.camera.intrinsics.height_px) {
      std::fprintf(stderr, "thermolio-calib extrinsic: %s: %dx%d %s but the rig's camera is %dx%d\n", image.c_str(),
                   c.temperature_c.cols, c.temperature_c.rows, files ? "image" : "thermal frames",
                   rig.camera.intrinsics.width_px, rig.camera.intrinsics.height_px);
      return kExitBadInput;
    }
  }
  json inputs = json::array();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const calib::StaticCapture& c = positions[i].capture;
    json entry = {{"points", c.points_lidar_m.size()}, {"thermal_frames", c.frames}};
    if (files) {
      entry["cloud"] = o.clouds[i];
      entry["image"] = o.images[i];
      entry["image_kind"] = positions[i].image_kind;
    } else {
      entry["lidar_duration_s"] = c.lidar_duration_s;
    }
    inputs.push_back(entry);
    spdlog::info("capture {}: {} LiDAR points, {} thermal frame(s){}", i + 1, c.points_lidar_m.size(), c.frames,
                 files ? ", image " + positions[i].image_kind : "");
  }
  // The single capture's figures keep the keys they had; several pairs are listed under "pairs".
  if (positions.size() == 1) {
    report["capture"] = inputs[0];
  } else {
    report["pairs"] = inputs;
  }

  const auto refuse = [&](const std::string& verdict) {
    report["converged"] = false;
    report["verdict"] = verdict;
    emit(o, report, "refused: " + verdict + "\n");
    spdlog::error("refused: {}", verdict);
    return kExitRefused;
  };

  std::vector<calib::ExtrinsicView> views;
  json lidar_json = json::array(), thermal_json = json::array();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Position& p = positions[i];
    const std::string which = positions.size() > 1 ? " (pair " + std::to_string(i + 1) + ")" : "";
    spdlog::info("LiDAR edges{}: voxels, planes, intersections ...", which);
    p.lidar = calib::extract_lidar_edges(p.capture.points_lidar_m, settings.procedure.lidar_edges);
    lidar_json.push_back({{"planes", p.lidar.plane_count}, {"lines", p.lidar.lines.size()}, {"points", p.lidar.points.size()}});
    spdlog::info("LiDAR edges{}: {} planes, {} depth-continuous lines, {} edge points", which, p.lidar.plane_count,
                 p.lidar.lines.size(), p.lidar.points.size());
    p.thermal = calib::detect_thermal_edges(p.capture.temperature_c, settings.procedure.thermal_edges);
    thermal_json.push_back({{"pixels", p.thermal.pixels.size()},
                            {"high_threshold_k_per_px", p.thermal.high_threshold_k_per_px}});
    spdlog::info("thermal edges{}: {} pixels", which, p.thermal.pixels.size());
  }
  report["lidar_edges"] = positions.size() == 1 ? lidar_json[0] : lidar_json;
  report["thermal_edges"] = positions.size() == 1 ? thermal_json[0] : thermal_json;
  // A pair without edges is refused when it is the only one; among several the others may still carry the
  // solve (the solver leaves it out), so only all of them failing refuses.
  std::string lidar_verdict, thermal_verdict;
  std::size_t with_lidar = 0, with_thermal = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const std::string prefix = positions.size() > 1 ? "pair " + std::to_string(i + 1) + ": " : "";
    if (std::string v = calib::lidar_edges_verdict(positions[i].lidar); !v.empty()) {
      if (lidar_verdict.empty()) lidar_verdict = prefix + v;
      if (positions.size() > 1) spdlog::warn("{}{}", prefix, v);
    } else {
      ++with_lidar;
    }
    if (!positions[i].thermal.pixels.empty()) {
      ++with_thermal;
    } else if (positions.size() > 1) {
      spdlog::warn("{}no thermal edges in the image", prefix);
    }
    views.push_back({&positions[i].lidar, &positions[i].thermal});
  }
  if (with_lidar == 0) return refuse(lidar_verdict);
  if (with_thermal == 0) return refuse("no thermal edges in the mean thermal image (no temperature contrast)");
  const Position& first = positions.front();

  const camera::CameraIntrinsics& intrinsics = rig.camera.intrinsics;
  std::mt19937_64 rng(o.seed);

  if (o.trials == 0) {
    // --sim without --rig starts from the truth rig: its T_cam_lidar is what is being estimated, so the
    // initial guess is always perturbed there (the CAD pose of a real rig is never exact either).
    Eigen::Isometry3d initial = rig.T_cam_lidar;
    if (o.init_error_given || (o.sim && o.rig_path.empty())) {
      initial = perturb_pose(rig.T_cam_lidar, o.init_error_deg, o.init_error_m, rng);
    }
    const calib::ExtrinsicSolverConfig& solver = settings.procedure.solver;
    const calib::ExtrinsicSolution s = calib::solve_extrinsic_best(views, intrinsics, initial, solver);
    report["solver"] = solver.use_noise_model ? "noise_model" : "unweighted";
    report["converged"] = s.converged;
    report["verdict"] = s.verdict;
    report["solution"] = calib::extrinsic_solution_json(s);
    if (positions.size() > 1) {
      // What each still position contributes to the last stage's matches.
      std::vector<std::size_t> per_pair(positions.size(), 0);
      for (const calib::EdgeMatch& m : s.final_matches) ++per_pair[m.view];
      report["solution"]["matches_per_pair"] = per_pair;
    }
    report["initial_T_cam_lidar"] = calib::transform_json(initial);
    // The estimate and the correction it applies to the initial guess (est * initial^-1, camera frame).
    report["T_cam_lidar"] = matrix_json(s.T_cam_lidar);
    const calib::PoseError correction = calib::pose_error(s.T_cam_lidar, initial);
    report["rotation_deg"] = correction.rotation_deg;
    report["translation_m"] = correction.translation_m;
    std::string summary = std::string(s.converged ? "converged" : "refused") + ": " + s.verdict + "\n";
    if (truth) {
      const PoseScore initial_score = score_pose(initial, truth->T_cam_lidar);
      const PoseScore score = score_pose(s.T_cam_lidar, truth->T_cam_lidar);
      report["initial_error"] = score_json(initial_score);
      report.update(score_json(score));
      report["within_tolerance"] = within_tolerance(score, o.tolerance);
      summary += format_score("initial ", initial_score) + format_score("estimate", score);
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
      write_figures(o, settings, positions[i].capture, positions[i].thermal, positions[i].lidar, intrinsics,
                    s.converged ? s.T_cam_lidar : initial, i == 0 ? "extrinsic" : "extrinsic_pair" + std::to_string(i + 1),
                    report);
    }
    if (!s.converged) return refuse(s.verdict);
    if (!o.write_rig.empty()) {
      rig::RigCalibration out = rig;
      out.T_cam_lidar = s.T_cam_lidar;
      try {
        out.save_file(o.write_rig);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "thermolio-calib extrinsic: %s\n", e.what());
        return kExitOutputError;
      }
      report["rig_written"] = o.write_rig;
    }
    emit(o, report, summary);
    return kExitOk;
  }

  // Trials: the same capture from random initial errors, both solvers from the same guesses.
  if (!truth) {
    std::fprintf(stderr, "thermolio-calib extrinsic: --trials needs a truth (--truth rig.yaml, or --sim)\n");
    return kExitBadInput;
  }
  TrialStatistics noise_model("noise_model", o.tolerance), baseline("unweighted", o.tolerance);
  json rows = json::array();
  for (int i = 0; i < o.trials; ++i) {
    const Eigen::Isometry3d initial = random_initial_guess(rig.T_cam_lidar, o.init_error_deg, o.init_error_m, rng);
    const PoseScore initial_score = score_pose(initial, truth->T_cam_lidar);
    json row = {{"trial", i}, {"initial_error", score_json(initial_score)}};
    for (const bool weighted : {true, false}) {
      const calib::ExtrinsicSolution s =
          calib::solve_extrinsic_best(views, intrinsics, initial, solver_config(settings, weighted));
      const PoseScore score = score_pose(s.T_cam_lidar, truth->T_cam_lidar);
      (weighted ? noise_model : baseline).add(s.converged, score);
      json r = score_json(score);
      r["solver_converged"] = s.converged;
      r["verdict"] = s.verdict;
      r["within_tolerance"] = s.converged && within_tolerance(score, o.tolerance);
      r["matches"] = s.matches;
      r["rms_residual_px"] = s.rms_residual_px;
      row[weighted ? "noise_model" : "unweighted"] = r;
      if (weighted && i == 0)
        write_figures(o, settings, first.capture, first.thermal, first.lidar, intrinsics, s.T_cam_lidar, "extrinsic",
                      report);
    }
    spdlog::info("trial {}/{}: initial {:.2f} deg {:.3f} m -> noise model {:.4f} deg {:.4f} m{}, unweighted {:.4f} deg "
                 "{:.4f} m{}",
                 i + 1, o.trials, initial_score.rotation_deg, initial_score.translation_m,
                 row["noise_model"]["rotation_error_deg"].get<double>(),
                 row["noise_model"]["translation_error_m"].get<double>(),
                 row["noise_model"]["within_tolerance"].get<bool>() ? "" : " (miss)",
                 row["unweighted"]["rotation_error_deg"].get<double>(),
                 row["unweighted"]["translation_error_m"].get<double>(),
                 row["unweighted"]["within_tolerance"].get<bool>() ? "" : " (miss)");
    rows.push_back(row);
  }
  report["trials"] = {{"count", o.trials},
                      {"max_initial_rotation_deg", o.init_error_deg},
                      {"max_initial_translation_m", o.init_error_m},
                      {"tolerance", {{"max_rotation_deg", o.tolerance.max_rotation_deg},
                                     {"max_translation_axis_m", o.tolerance.max_translation_axis_m}}},
                      {"noise_model", noise_model.to_json()},
                      {"unweighted", baseline.to_json()},
                      {"rows", rows}};
  report["convergence_rate"] = noise_model.convergence_rate();
  report["target_met"] = noise_model.convergence_rate() >= 0.95;
  // The headline figures of a trial set: the worst accepted noise-model trial (angle, translation norm,
  // and per axis the largest |error| over the trials).
  const AxisStatistics r = noise_model.rotation_deg(), t = noise_model.translation_m();
  const json summary = noise_model.to_json();
  report["rotation_error_deg"] = summary["max_rotation_error_deg"];
  report["translation_error_m"] = summary["max_translation_error_m"];
  report["rotation_error_axis_deg"] = axis_json(r.max_abs);
  report["translation_error_axis_m"] = axis_json(t.max_abs);
  char head[256];
  std::snprintf(head, sizeof head, "%d trials, initial errors up to %.2f deg and %.3f m; tolerance %.2f deg, %.3f m per axis\n",
                o.trials, o.init_error_deg, o.init_error_m, o.tolerance.max_rotation_deg,
                o.tolerance.max_translation_axis_m);
  emit(o, report, head + format_statistics(noise_model) + format_statistics(baseline));
  return kExitOk;
}

}  // namespace

void ExtrinsicSettings::validate(const std::string& where) const {
  const std::string prefix = where.empty() ? "" : where + ".";
  capture.validate(prefix + "capture");
  procedure.validate(where);
  figures.validate(prefix + "figures");
}

config::ConfigSchema extrinsic_schema(ExtrinsicSettings* settings) {
  config::ConfigSchema schema;
  schema.add_group("extrinsic", settings);
  return schema;
}

std::vector<Subcommand> add_extrinsic_commands(CLI::App& parent) {
  auto options = std::make_shared<ExtrinsicOptions>();
  CLI::App* app = parent.add_subcommand(
      "extrinsic",
      "Targetless LiDAR-thermal extrinsic calibration (paper §3.3) from a static scene: LiDAR edges from\n"
      "intersections of fitted planes matched to thermal edges, MLE solve of T_cam_lidar with the LiDAR/pixel\n"
      "noise model. Input: a recording of the rig standing still (raw/lidar + raw/thermal), --sim, or\n"
      "--cloud/--image pairs (one per still position: a PCD/PLY/LAS cloud in the LiDAR frame and a 16-bit raw DN,\n"
      "32-bit float degC, 8-bit grey or 8-bit colour image).");
  auto* sim = app->add_flag("--sim", options->sim,
                            "Record the simulator's calibration scene from a static tripod (thermolio-sim "
                            "--record, into --work-dir)");
  auto* rec = app->add_option("--recording", options->recording, "MCAP recording with raw/lidar and raw/thermal")
                  ->check(CLI::ExistingFile);
  sim->excludes(rec);
  auto* cloud = app->add_option("--cloud", options->clouds,
                                "Point cloud of one still position (.pcd, .ply, .las; LiDAR frame, metres); "
                                "repeatable, paired in order with --image")
                    ->check(CLI::ExistingFile);
  cloud->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  auto* image = app->add_option("--image", options->images,
                                "Thermal image of the same still position (.png, .tif): 16-bit = raw DN (the rig's "
                                "radiometric model makes degC), 32-bit float = degC, 8-bit grey or colour = "
                                "intensity; repeatable, paired in order with --cloud")
                    ->check(CLI::ExistingFile);
  image->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cloud->excludes(sim)->excludes(rec);
  image->excludes(sim)->excludes(rec);
  app->add_option("--rig", options->rig_path,
                  "Rig to start from (initial T_cam_lidar, camera model, radiometry); default for --sim: the truth rig")
      ->check(CLI::ExistingFile);
  app->add_option("--truth", options->truth_path, "Truth rig to score against (default for --sim: the simulator's)")
      ->check(CLI::ExistingFile);
  app->add_option("--write-rig", options->write_rig, "Write the rig with the estimated T_cam_lidar here (single run)");
  app->add_option("--out", options->out_dir, "Folder for the figures and extrinsic_report.json")->capture_default_str();
  app->add_option("--work-dir", options->work_dir, "--sim: folder for the recording and its truth")->capture_default_str();
  app->add_flag("--json", options->json_output, "Print one JSON object on stdout");
  app->add_flag("--no-figures", options->no_figures, "Do not write the PNG figures");
  auto* ideg = app->add_option("--init-error-deg", options->init_error_deg,
                               "Rotation error of the initial guess: single run exactly this about a random axis (applied when "
                               "given, and always for --sim without --rig), --trials up to this")
                   ->capture_default_str();
  auto* im = app->add_option("--init-error-m", options->init_error_m,
                             "Translation error of the initial guess (as --init-error-deg)")
                 ->capture_default_str();
  app->add_option("--seed", options->seed, "Seed of the simulation and of the random initial errors")->capture_default_str();
  app->add_option("--trials", options->trials,
                  "Solve this many times from random initial errors (noise model and unweighted baseline) and report "
                  "the convergence rate and per-axis errors (needs a truth)")
      ->capture_default_str();
  app->add_flag(
      "--unweighted", options->unweighted,
      "Single run: the unweighted point-to-line baseline solver (sets extrinsic.solver.use_noise_model "
      "false)");
  app->add_flag(
      "--no-coarse-search", options->no_coarse_search,
      "Skip the coarse rotation search (sets extrinsic.solver.coarse_search false; by default the solve "
      "runs with and without it and keeps the result matching more edges)");
  app->add_option(
      "--start-s", options->start_s,
      "Capture window start after the recording's first message, s (sets extrinsic.capture.start_s, "
      "default 0)");
  app->add_option("--duration-s", options->duration_s,
                  "Capture window length (and --sim recording length), s (sets extrinsic.capture.duration_s, "
                  "default 15)");
  app->add_option("--sim-frame-rate-hz", options->sim_frame_rate_hz, "--sim: thermal frame rate")->capture_default_str();
  app->add_option("--sim-scene", options->sim_scene, "--sim: a shipped scene's name or a scene file")
      ->capture_default_str();
  app->add_option("--sim-trajectory", options->sim_trajectory,
                  "--sim: a shipped trajectory's name or a trajectory file (the rig must stand still)")
      ->capture_default_str();
  add_sim_program_option(*app, options->sim_program);
  app->add_option("--device-id", options->device_id,
                  "Only this device's channels of the recording (sets extrinsic.capture.device_id)");
  app->add_option("--tolerance-deg", options->tolerance.max_rotation_deg, "Convergence: rotation error at most")
      ->capture_default_str();
  app->add_option("--tolerance-m", options->tolerance.max_translation_axis_m,
                  "Convergence: translation error per axis at most")
      ->capture_default_str();
  options->config.add_options(*app, "extrinsic");
  std::vector<Subcommand> commands;
  commands.push_back({app, [options, ideg, im] {
             ExtrinsicOptions o = *options;
             o.init_error_given = ideg->count() > 0 || im->count() > 0;
             if (o.init_error_given && ideg->count() == 0) o.init_error_deg = 0;
             if (o.init_error_given && im->count() == 0) o.init_error_m = 0;
             ExtrinsicSettings settings;
             config::ConfigSchema schema = extrinsic_schema(&settings);
             const auto shorthands = [&o](config::ConfigSchema& s) {
               if (o.unweighted) s.set("extrinsic.solver.use_noise_model", "false", true);
               if (o.no_coarse_search) s.set("extrinsic.solver.coarse_search", "false", true);
               if (o.start_s) s.set("extrinsic.capture.start_s", config::format_value(*o.start_s), true);
               if (o.duration_s)
                 s.set("extrinsic.capture.duration_s", config::format_value(*o.duration_s), true);
               if (o.device_id) s.set("extrinsic.capture.device_id", *o.device_id, true);
             };
             if (const auto exit = o.config.apply(schema, shorthands, [&settings] { settings.validate(); })) {
               return *exit;
             }
             return run_extrinsic(o, settings);
           }});
  for (Subcommand& c : add_export_still_command(parent)) commands.push_back(std::move(c));
  return commands;
}

}  // namespace thermolio::calib_cli
