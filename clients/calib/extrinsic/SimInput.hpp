#pragma once
// --sim: a calibration capture recorded by the simulator's program (`thermolio-sim --record`, run as a
// separate process, see clients/calib/sim_input): the calibration scene seen from the static tripod for
// duration_s, raw/lidar, raw/imu and raw/thermal into <work_dir>/calib-extrinsic.mcap and the ground truth
// (rig.yaml) beside it. The procedure then reads the recording like any other.
#include <cstdint>
#include <string>

#include "common/rig/RigCalibration.hpp"

namespace thermolio::calib_cli {

struct SimInputConfig {
  std::string work_dir = "calib-work";
  std::string scene = "calibration";
  std::string trajectory = "calib-tripod";
  double duration_s = 15.0;
  double thermal_frame_rate_hz = 50.0;
  std::uint64_t seed = 1;
  std::string sim_program;  // empty: find_sim_program's default
};

struct SimInput {
  std::string recording;  // the MCAP file
  std::string truth_rig;  // its FILE.truth/rig.yaml
  rig::RigCalibration truth;
};

// Throws (naming the file, option or the simulator's command) when the scene, the trajectory or the work dir
// is unusable or the simulator fails.
SimInput record_sim_input(const SimInputConfig& config);

}  // namespace thermolio::calib_cli
