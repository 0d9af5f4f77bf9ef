#include "clients/calib/extrinsic/ExportStillCommand.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "common/calib/capture/CaptureConfig.hpp"
#include "common/calib/recording_io/CaptureFromRecording.hpp"
#include "common/calib/recording_io/StillFiles.hpp"
#include "common/rig/RigCalibration.hpp"
#include "common/util/Logging.hpp"

namespace thermolio::calib_cli {
namespace {

struct ExportStillOptions {
  std::string recording;
  std::string rig_path;
  std::string out_dir;
  std::string stem = "still";
  calib::CaptureConfig capture;
  bool json_output = false;
};

int run_export_still(const ExportStillOptions& o) {
  util::setup_logging("thermolio-calib", "info");
  calib::StaticCapture capture;
  try {
    o.capture.validate("export-still");
    const rig::RigCalibration rig = rig::RigCalibration::load_file(o.rig_path);
    spdlog::info("export-still: {} from {:.1f} s for {:.1f} s", o.recording, o.capture.start_s, o.capture.duration_s);
    capture = calib::capture_from_recording(o.recording, rig.camera.radiometry, o.capture);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-calib export-still: %s\n", e.what());
    return kExitBadInput;
  }
  calib::StillFilePaths paths;
  try {
    paths = calib::write_still_files(capture, o.out_dir, o.stem);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-calib export-still: %s\n", e.what());
    return kExitOutputError;
  }
  const nlohmann::json report = {{"recording", o.recording},
                                 {"points", capture.points_lidar_m.size()},
                                 {"thermal_frames", capture.frames},
                                 {"lidar_duration_s", capture.lidar_duration_s},
                                 {"pcd", paths.pcd},
                                 {"ply", paths.ply},
                                 {"las", paths.las},
                                 {"dn16_png", paths.dn16_png},
                                 {"grey8_png", paths.grey8_png},
                                 {"colour_png", paths.colour_png}};
  if (o.json_output) {
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    std::printf("%zu LiDAR points and the mean of %zu thermal frames:\n  %s\n  %s\n  %s\n  %s\n  %s\n  %s\n",
                capture.points_lidar_m.size(), capture.frames, paths.pcd.c_str(), paths.ply.c_str(), paths.las.c_str(),
                paths.dn16_png.c_str(), paths.grey8_png.c_str(), paths.colour_png.c_str());
  }
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> add_export_still_command(CLI::App& parent) {
  auto options = std::make_shared<ExportStillOptions>();
  CLI::App* app = parent.add_subcommand(
      "export-still",
      "Write a recording's still capture (the window extrinsic --recording uses) as files: the accumulated\n"
      "LiDAR points (LiDAR frame, metres) as PCD, PLY and LAS, and the mean thermal image as 16-bit raw DN,\n"
      "8-bit grey and 8-bit colour (inferno) PNG - the input of extrinsic --cloud/--image and livox_camera_calib.");
  app->add_option("--recording", options->recording, "MCAP recording with raw/lidar and raw/thermal")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--rig", options->rig_path, "Rig whose radiometric model converts the mean DN to degC (grey/colour)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--out", options->out_dir, "Folder for the files")->required();
  app->add_option("--stem", options->stem, "File names: STEM.pcd, STEM.ply, STEM.las, STEM_dn16.png, ...")
      ->capture_default_str();
  app->add_option("--start-s", options->capture.start_s, "Capture window start after the first message, s")
      ->capture_default_str();
  app->add_option("--duration-s", options->capture.duration_s, "Capture window length, s")->capture_default_str();
  app->add_option("--device-id", options->capture.device_id, "Only this device's channels of the recording");
  app->add_option("--min-range-m", options->capture.min_range_m, "LiDAR points nearer than this are left out, m")
      ->capture_default_str();
  app->add_option("--max-range-m", options->capture.max_range_m, "LiDAR points farther than this are left out, m")
      ->capture_default_str();
  app->add_flag("--json", options->json_output, "Print the written files as one JSON object");
  return {{app, [options] { return run_export_still(*options); }}};
}

}  // namespace thermolio::calib_cli
