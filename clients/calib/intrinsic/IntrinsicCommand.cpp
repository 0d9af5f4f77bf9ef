// `thermolio-calib intrinsic`: the thermal camera's lens model from heated-checkerboard views (paper §3.2b).
// Frames (simulator, image folder or recording) -> chessboard corners -> cv::calibrateCamera with bad-view
// rejection -> report (JSON, coverage map PNG), scored against a truth rig when one is known, and the rig
// file with the new intrinsics when asked.
#include "clients/calib/intrinsic/IntrinsicCommand.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "clients/calib/command_config/CommandConfig.hpp"
#include "clients/calib/intrinsic/IntrinsicInputs.hpp"
#include "clients/calib/sim_input/SimProgram.hpp"
#include "common/calib/intrinsic/ChessboardDetector.hpp"
#include "common/calib/intrinsic/CoverageMap.hpp"
#include "common/calib/intrinsic/IntrinsicCalibrator.hpp"
#include "common/calib/intrinsic/IntrinsicReport.hpp"
#include "common/calib/intrinsic/ModelDifference.hpp"
#include "common/rig/RigCalibration.hpp"

namespace thermolio::calib_cli {
namespace {

struct IntrinsicOptions {
  bool sim = false;
  std::string images_dir;
  std::string recording_path;
  double every_s = 0.5;
  std::string recording_device;  // --recording-device: only this device_id's frames
  SimulatedCheckerboardInput simulated;
  std::string board = "8x6";
  double square_m = 0.06;
  bool json = false;
  std::string truth_path;
  std::string out_dir = "calib-out";
  std::string rig_path;
  std::string write_rig_path;
  std::optional<int> min_views;      // shorthand: intrinsic.calibration.min_views
  std::optional<double> max_rms_px;  // shorthand: intrinsic.calibration.max_rms_px
  bool fix_k3 = false;               // shorthand: intrinsic.calibration.fix_k3=true
  bool no_clahe = false;             // shorthand: intrinsic.detector.preprocess.clahe_clip_limit=0
  CommandConfig config;              // --config, --set, --print-default-config, --print-config
  bool save_frames = false;
  double target_focal_percent = 0.5;
  double target_model_difference_px = 0.3;
};

// An output (a saved frame) could not be written: exit code 1.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DetectedFrame {
  std::string name;
  std::vector<cv::Point2f> corners;
  // Simulator only: |detected - true| over the corners (the better of the two orderings a symmetric board
  // allows).
  double corner_error_rms_px = 0, corner_error_max_px = 0;
};

// The detection against the true corners, trying the grid's 180-degree turn too (a board whose corner grid
// is symmetric under it may be read from either end).
std::optional<std::pair<double, double>> corner_error(const std::vector<cv::Point2f>& detected,
                                                      const std::vector<std::optional<cv::Point2d>>& truth) {
  if (truth.size() != detected.size()) return std::nullopt;
  for (const auto& t : truth) {
    if (!t) return std::nullopt;
  }
  std::optional<std::pair<double, double>> best;
  for (bool reversed : {false, true}) {
    double sum = 0, max = 0;
    for (std::size_t i = 0; i < detected.size(); ++i) {
      const cv::Point2d& t = *truth[reversed ? truth.size() - 1 - i : i];
      const double e = std::hypot(detected[i].x - t.x, detected[i].y - t.y);
      sum += e * e;
      max = std::max(max, e);
    }
    const double rms = std::sqrt(sum / static_cast<double>(detected.size()));
    if (!best || rms < best->first) best = std::pair{rms, max};
  }
  return best;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

int run_intrinsic(const IntrinsicOptions& o, const IntrinsicSettings& settings) {
  auto fail_input = [](const std::string& why) {
    std::fprintf(stderr, "thermolio-calib intrinsic: %s\n", why.c_str());
    return kExitBadInput;
  };
  const int sources = int(o.sim) + int(!o.images_dir.empty()) + int(!o.recording_path.empty());
  if (sources != 1) return fail_input("give exactly one input: --sim, --images DIR or --recording FILE.mcap");

  calib::ChessboardGeometry geometry;
  std::optional<rig::RigCalibration> rig, truth;
  try {
    geometry = calib::parse_chessboard_pattern(o.board, o.square_m, "--board");
    if (!o.rig_path.empty()) rig = rig::RigCalibration::load_file(o.rig_path);
    if (!o.truth_path.empty()) truth = rig::RigCalibration::load_file(o.truth_path);
    // --sim: the simulator's truth rig (read once it has run) is the default of both.
    if (!o.write_rig_path.empty() && !rig && !o.sim) {
      return fail_input("--write-rig needs --rig RIG.yaml (the rig whose intrinsics it replaces)");
    }
  } catch (const std::exception& e) {
    return fail_input(e.what());
  }

  const calib::ChessboardDetectorConfig& detector = settings.detector;
  std::vector<DetectedFrame> detected;
  std::vector<std::string> not_detected;
  std::optional<cv::Size> image_size;
  std::string preview_path;
  std::size_t frames = 0;
  const std::filesystem::path out_dir(o.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "thermolio-calib intrinsic: --out %s: %s\n", o.out_dir.c_str(),
                 ec.message().c_str());
    return kExitOutputError;
  }

  const std::filesystem::path frames_dir = out_dir / "frames";
  if (o.save_frames) {
    std::filesystem::create_directories(frames_dir, ec);
    if (ec) {
      std::fprintf(stderr, "thermolio-calib intrinsic: %s: %s\n", frames_dir.c_str(), ec.message().c_str());
      return kExitOutputError;
    }
  }
  const FrameSink sink = [&](InputFrame&& frame) {
    ++frames;
    if (!image_size) image_size = frame.image.size();
    if (o.save_frames) {
      // As a camera would store them (16-bit PNG of the DN): the input of a later --images run.
      const std::string path = (frames_dir / (frame.name + ".png")).string();
      if (!cv::imwrite(path, frame.image)) throw OutputError(path + ": cannot be written");
    }
    const calib::ChessboardDetection d = calib::detect_chessboard(frame.image, geometry, detector);
    if (!d.found) {
      std::fprintf(stderr, "intrinsic: %s: no %s board\n", frame.name.c_str(),
                   geometry.pattern_text().c_str());
      not_detected.push_back(frame.name);
      return;
    }
    DetectedFrame f{frame.name, d.corners};
    if (const auto error = corner_error(d.corners, frame.true_corners_px)) {
      f.corner_error_rms_px = error->first;
      f.corner_error_max_px = error->second;
    }
    std::fprintf(stderr, "intrinsic: %s: board found (%s%s)\n", frame.name.c_str(), d.method.c_str(),
                 d.inverted ? ", inverted" : "");
    if (preview_path.empty()) {
      // One frame as the detector saw it, with its corners: to check the preprocessing by eye.
      cv::Mat preview;
      cv::cvtColor(calib::preprocess_for_detection(frame.image, d.inverted, detector.preprocess), preview,
                   cv::COLOR_GRAY2BGR);
      cv::drawChessboardCorners(preview, geometry.pattern_size(), d.corners, true);
      preview_path = (out_dir / "intrinsic-detection.png").string();
      if (!cv::imwrite(preview_path, preview)) preview_path.clear();
    }
    detected.push_back(std::move(f));
  };

  try {
    if (o.sim) {
      SimulatedCheckerboardInput input = o.simulated;
      input.squares_cols = geometry.inner_corners_cols + 1;
      input.squares_rows = geometry.inner_corners_rows + 1;
      input.square_m = geometry.square_m;
      const std::string truth_rig = simulated_frames(input, sink);
      if (!rig) rig = rig::RigCalibration::load_file(truth_rig);
      if (!truth) truth = rig::RigCalibration::load_file(truth_rig);
    } else if (!o.images_dir.empty()) {
      folder_frames(o.images_dir, sink);
    } else {
      recording_frames(o.recording_path, o.every_s, o.recording_device, sink);
    }
  } catch (const OutputError& e) {
    std::fprintf(stderr, "thermolio-calib intrinsic: %s\n", e.what());
    return kExitOutputError;
  } catch (const std::exception& e) {
    return fail_input(e.what());
  }
  if (rig && (rig->camera.intrinsics.width_px != image_size->width ||
              rig->camera.intrinsics.height_px != image_size->height)) {
    return fail_input("the frames are " + std::to_string(image_size->width) + " x " +
                      std::to_string(image_size->height) + ", the rig's camera is " +
                      std::to_string(rig->camera.intrinsics.width_px) + " x " +
                      std::to_string(rig->camera.intrinsics.height_px));
  }

  std::vector<calib::CalibrationView> views;
  for (const DetectedFrame& f : detected) views.push_back({f.name, f.corners});
  std::fprintf(stderr, "intrinsic: calibrating on %zu of %zu frames\n", views.size(), frames);
  const calib::IntrinsicCalibrationResult result =
      calib::calibrate_intrinsics(views, geometry, *image_size, settings.calibration);

  nlohmann::json report = calib::intrinsic_result_json(result);
  report["source"] = o.sim ? "sim" : !o.images_dir.empty() ? "images" : "recording";
  report["board"] = {{"inner_corners", geometry.pattern_text()}, {"square_m", geometry.square_m}};
  report["frames"] = frames;
  report["detected_frames"] = detected.size();
  report["not_detected"] = not_detected;
  if (o.sim) {
    double rms_sum = 0, max = 0;
    for (const DetectedFrame& f : detected) {
      rms_sum += f.corner_error_rms_px * f.corner_error_rms_px;
      max = std::max(max, f.corner_error_max_px);
    }
    report["corner_detection_error"] = {
        {"rms_px", detected.empty() ? 0.0 : std::sqrt(rms_sum / static_cast<double>(detected.size()))},
        {"max_px", max}};
  }

  int rc = result.accepted ? kExitOk : kExitRefused;
  std::string verdict = result.verdict;
  nlohmann::json outputs;
  // Coverage of every detected board (rejected ones drawn red).
  try {
    std::vector<calib::CoverageView> coverage_views;
    for (std::size_t i = 0; i < views.size(); ++i) {
      coverage_views.push_back({views[i].corners, result.views[i].rejected});
    }
    const calib::Coverage coverage =
        calib::image_coverage(coverage_views, geometry, *image_size, settings.coverage);
    report["coverage"] = {{"area_fraction", coverage.area_fraction},
                          {"cell_fraction", coverage.cell_fraction},
                          {"max_overlap", coverage.max_overlap}};
    const std::string path = (out_dir / "intrinsic-coverage.png").string();
    if (!cv::imwrite(path, coverage.image)) throw std::runtime_error(path + ": cannot be written");
    outputs["coverage_png"] = path;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-calib intrinsic: %s\n", e.what());
    rc = rc == kExitOk ? kExitOutputError : rc;
  }
  if (!preview_path.empty()) outputs["detection_png"] = preview_path;

  if (truth && result.used_views > 0) {
    try {
      const calib::ModelDifference difference =
          calib::model_difference(truth->camera.intrinsics, result.intrinsics);
      nlohmann::json scored =
          calib::truth_comparison_json(truth->camera.intrinsics, result.intrinsics, difference);
      const bool focal_ok = std::abs(scored["fx_error_percent"].get<double>()) <= o.target_focal_percent &&
                            std::abs(scored["fy_error_percent"].get<double>()) <= o.target_focal_percent;
      const bool model_ok = difference.failed == 0 && difference.max_px <= o.target_model_difference_px;
      scored["targets"] = {{"focal_within_percent", o.target_focal_percent},
                           {"focal_ok", focal_ok},
                           {"model_difference_within_px", o.target_model_difference_px},
                           {"model_difference_ok", model_ok},
                           {"met", focal_ok && model_ok}};
      report["truth_comparison"] = scored;
      for (const char* key : {"fx_error_percent", "fy_error_percent", "model_difference_max_px"})
        report[key] = scored[key];
      if (result.accepted && !(focal_ok && model_ok)) {
        rc = kExitRefused;
        verdict = "refused: against the truth rig the targets are missed (focal lengths within " +
                  std::to_string(o.target_focal_percent) + " %, model difference within " +
                  std::to_string(o.target_model_difference_px) + " px)";
      }
    } catch (const std::invalid_argument& e) {
      report["truth_comparison"] = {{"error", e.what()}};
      if (result.accepted) {
        rc = kExitRefused;
        verdict = std::string("refused: cannot compare with the truth rig: ") + e.what();
      }
    }
  }
  report["verdict"] = verdict;
  report["accepted"] = rc != kExitRefused && result.accepted;

  if (!o.write_rig_path.empty()) {
    if (rc == kExitRefused) {
      report["rig_written"] = nullptr;
      std::fprintf(stderr, "intrinsic: %s: not written (refused)\n", o.write_rig_path.c_str());
    } else {
      try {
        rig::RigCalibration out = *rig;
        out.camera.intrinsics = result.intrinsics;
        out.save_file(o.write_rig_path);
        report["rig_written"] = o.write_rig_path;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "thermolio-calib intrinsic: %s\n", e.what());
        rc = kExitOutputError;
      }
    }
  }
  const std::string report_path = (out_dir / "intrinsic.json").string();
  outputs["report_json"] = report_path;
  report["outputs"] = outputs;
  try {
    write_text(report_path, report.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-calib intrinsic: %s\n", e.what());
    if (rc == kExitOk) rc = kExitOutputError;
  }

  if (o.json) {
    std::cout << report.dump() << "\n";
  } else {
    const camera::CameraIntrinsics& c = result.intrinsics;
    std::printf("%s\n", verdict.c_str());
    std::printf("  fx %.3f  fy %.3f  cx %.3f  cy %.3f px\n", c.fx_px, c.fy_px, c.cx_px, c.cy_px);
    std::printf("  k1 %.6f  k2 %.6f  p1 %.6f  p2 %.6f  k3 %.6f\n", c.k1, c.k2, c.p1, c.p2, c.k3);
    std::printf("  RMS %.4f px over %d views (%d rejected), %zu of %zu frames with a board\n", result.rms_px,
                result.used_views, result.rejected_views, detected.size(), frames);
    if (report.contains("truth_comparison") && report["truth_comparison"].contains("fx_error_percent")) {
      const auto& t = report["truth_comparison"];
      std::printf("  vs truth: fx %+.4f %%  fy %+.4f %%  model difference max %.4f px, RMS %.4f px\n",
                  t["fx_error_percent"].get<double>(), t["fy_error_percent"].get<double>(),
                  t["model_difference_max_px"].get<double>(), t["model_difference_rms_px"].get<double>());
    }
    std::printf("  report %s\n", report_path.c_str());
  }
  std::fflush(stdout);
  return rc;
}

}  // namespace

void IntrinsicSettings::validate(const std::string& where) const {
  const std::string prefix = where.empty() ? "" : where + ".";
  calib::validate(detector, prefix + "detector");
  calib::validate(calibration, prefix + "calibration");
  calib::validate(coverage, prefix + "coverage");
}

config::ConfigSchema intrinsic_schema(IntrinsicSettings* settings) {
  config::ConfigSchema schema;
  schema.add_group("intrinsic", settings);
  return schema;
}

std::vector<Subcommand> add_intrinsic_commands(CLI::App& parent) {
  auto options = std::make_shared<IntrinsicOptions>();
  CLI::App* app = parent.add_subcommand(
      "intrinsic",
      "Lens calibration of the thermal camera (paper 3.2b): heated-checkerboard views -> pinhole + "
      "distortion\n"
      "(k1 k2 p1 p2 k3) by Zhang's method and nonlinear refinement (OpenCV), bad views rejected. Writes\n"
      "OUT/intrinsic.json, OUT/intrinsic-coverage.png (where the boards fell) and "
      "OUT/intrinsic-detection.png.\n"
      "Exit 3 when refused (too few views, RMS too high, or the targets missed against --truth).");
  auto* sim_flag =
      app->add_flag("--sim", options->sim,
                    "simulate the input: a heated board at random poses through the simulator's true camera "
                    "(thermolio-sim checkerboard-views)");
  app->add_option("--views", options->simulated.views, "--sim: number of views")
      ->capture_default_str()
      ->check(CLI::Range(1, 500));
  app->add_option("--seed", options->simulated.seed, "--sim: random seed (poses and noise)")
      ->capture_default_str();
  app->add_option("--netd-mk", options->simulated.netd_mk, "--sim: the camera's NETD, mK")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app->add_option("--work-dir", options->simulated.work_dir,
                  "--sim: folder for the simulator's frames and truth (WORK/intrinsic-sim)")
      ->capture_default_str();
  add_sim_program_option(*app, options->simulated.sim_program);
  auto* images =
      app->add_option("--images", options->images_dir,
                      "a folder of board images (16-bit thermal PNG/TIFF or ordinary photographs)");
  auto* recording =
      app->add_option("--recording", options->recording_path, "an MCAP recording with raw/thermal frames");
  app->add_option("--every-s", options->every_s,
                  "--recording: use one frame every this many seconds (0: all)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app->add_option("--recording-device", options->recording_device,
                  "--recording: only this device_id's raw/thermal frames (needed when several rigs are recorded)");
  sim_flag->excludes(images)->excludes(recording);
  images->excludes(recording);
  app->add_option("--board", options->board, "inner corners COLSxROWS (a 9 x 7-square board is 8x6)")
      ->capture_default_str();
  app->add_option("--square-m", options->square_m, "square size, metres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_flag("--json", options->json, "print the result as one JSON object on stdout");
  app->add_option("--truth", options->truth_path,
                  "score against this rig's intrinsics (fx/fy error %, model difference); default for --sim: "
                  "the simulator's truth");
  app->add_option("--out", options->out_dir, "folder for the report and pictures")->capture_default_str();
  app->add_option(
      "--rig", options->rig_path,
      "the rig to start from (its image size is checked; default for --sim: the simulator's rig)");
  app->add_option("--write-rig", options->write_rig_path, "write the rig with the estimated intrinsics here");
  app->add_option("--min-views", options->min_views,
                  "refuse with fewer usable views (sets intrinsic.calibration.min_views, default 6)");
  app->add_option(
      "--max-rms-px", options->max_rms_px,
      "refuse above this reprojection RMS, px (sets intrinsic.calibration.max_rms_px, default 1)");
  app->add_flag("--fix-k3", options->fix_k3,
                "keep k3 = 0, narrow lenses (sets intrinsic.calibration.fix_k3)");
  app->add_flag("--no-clahe", options->no_clahe,
                "no adaptive histogram equalisation before detection (sets "
                "intrinsic.detector.preprocess.clahe_clip_limit 0)");
  app->add_flag("--save-frames", options->save_frames,
                "write every input frame to OUT/frames/NAME.png (16-bit for thermal)");
  app->add_option("--target-focal-percent", options->target_focal_percent,
                  "with a truth rig: refuse when fx or fy is further off than this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--target-model-difference-px", options->target_model_difference_px,
                  "with a truth rig: refuse when the model difference exceeds this anywhere in the image")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  options->config.add_options(*app, "intrinsic");
  return {Subcommand{
      app, [options] {
        const IntrinsicOptions& o = *options;
        IntrinsicSettings settings;
        config::ConfigSchema schema = intrinsic_schema(&settings);
        const auto shorthands = [&o](config::ConfigSchema& s) {
          if (o.min_views) s.set("intrinsic.calibration.min_views", std::to_string(*o.min_views), true);
          if (o.max_rms_px)
            s.set("intrinsic.calibration.max_rms_px", config::format_value(*o.max_rms_px), true);
          if (o.fix_k3) s.set("intrinsic.calibration.fix_k3", "true", true);
          if (o.no_clahe) s.set("intrinsic.detector.preprocess.clahe_clip_limit", "0", true);
        };
        if (const auto exit = o.config.apply(schema, shorthands, [&settings] { settings.validate(); }))
          return *exit;
        return run_intrinsic(o, settings);
      }}};
}

}  // namespace thermolio::calib_cli
