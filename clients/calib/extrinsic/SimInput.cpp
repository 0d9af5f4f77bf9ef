#include "clients/calib/extrinsic/SimInput.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "clients/calib/sim_input/SimProgram.hpp"

namespace thermolio::calib_cli {

SimInput record_sim_input(const SimInputConfig& config) {
  std::filesystem::create_directories(config.work_dir);
  SimInput input;
  input.recording = (std::filesystem::path(config.work_dir) / "calib-extrinsic.mcap").string();
  spdlog::info("sim: recording {:.0f} s of scene '{}' from trajectory '{}' into {}", config.duration_s,
               config.scene, config.trajectory, input.recording);
  // The camera integrates its edge pixels (--thermal-edge-integration, sim/app/EdgeSupersampler): the
  // calibration locates edges to a fraction of a pixel, which one ray per pixel centre cannot give (a ~0.5 px
  // bias along row-parallel edges).
  run_sim_program(
      find_sim_program(config.sim_program),
      {"--scene", config.scene, "--trajectory", config.trajectory, "--duration",
       exact_number(config.duration_s), "--thermal-rate-hz", exact_number(config.thermal_frame_rate_hz),
       "--seed", std::to_string(config.seed), "--thermal-edge-integration", "--record", input.recording});
  input.truth_rig = input.recording + ".truth/rig.yaml";
  input.truth = rig::RigCalibration::load_file(input.truth_rig);
  return input;
}

}  // namespace thermolio::calib_cli
