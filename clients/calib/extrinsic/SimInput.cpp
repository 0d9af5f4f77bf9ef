#include "clients/calib/extrinsic/SimInput.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "sim/app/SimRuns.hpp"

namespace thermolio::calib_cli {

SimInput record_sim_input(const SimInputConfig& config) {
  std::filesystem::create_directories(config.work_dir);
  sim::SimOptions o;
  o.world.scene = config.scene;
  o.world.trajectory = config.trajectory;
  o.duration_s = config.duration_s;
  o.thermal_frame_rate_hz = config.thermal_frame_rate_hz;
  o.seed = config.seed;
  // The camera integrates its edge pixels (sim/app/EdgeSupersampler): the calibration locates edges to a
  // fraction of a pixel, which one ray per pixel centre cannot give (a ~0.5 px bias along row-parallel edges).
  o.thermal_edge_integration = true;
  SimInput input;
  input.recording = (std::filesystem::path(config.work_dir) / "calib-extrinsic.mcap").string();
  o.record_path = input.recording;
  spdlog::info("sim: recording {:.0f} s of scene '{}' from trajectory '{}' into {}", o.duration_s, o.world.scene,
               o.world.trajectory, o.record_path);
  const sim::RecordReport report = sim::record_run(o);
  spdlog::info("sim: {} LiDAR packets, {} thermal frames in {:.1f} s", report.lidar_packets, report.thermal_frames,
               report.wall_s);
  input.truth_rig = input.recording + ".truth/rig.yaml";
  input.truth = rig::RigCalibration::load_file(input.truth_rig);
  return input;
}

}  // namespace thermolio::calib_cli
