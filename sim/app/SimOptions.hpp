#pragma once
// What one thermolio-sim run does, from its command line (main.cpp documents each option).
#include <cstdint>
#include <string>

#include "common/rig/RigCalibration.hpp"
#include "sim/app/BlackbodySchedule.hpp"
#include "sim/app/SimulatedWorld.hpp"
#include "sim/rig/DeviceClockTruth.hpp"

namespace thermolio::sim {

struct SimOptions {
  SimulatedWorldConfig world;
  double duration_s = 30.0;          // record: length of the recording; live: 0 = until interrupted
  std::string record_path;           // as fast as possible into this MCAP file (FILE.truth/ beside it)
  bool live = false;                 // serve the Livox emulator and the GigE camera on the wire
  std::string truth_directory;       // empty: FILE.truth for --record, none for --live
  std::string device_id = "sim-rig";  // device_id of the recorded samples
  std::uint64_t seed = 1;

  // LiDAR: model "avia" (240 000 pts/s + 200 Hz IMU), "mid70" (100 000 pts/s, no IMU) or "horizon".
  std::string lidar_model = "avia";
  int lidar_data_type = 2;           // Livox SDK1 point data type 0..5
  double lidar_range_noise_m = 0.02;
  double lidar_clock_offset_s = 1234.5;  // device clock at power-on (s since its own epoch)
  double lidar_clock_drift_ppm = 30.0;
  std::string broadcast_code = "3GGDJ7600100321";
  // Fraction of LiDAR point packets lost on the way to the host (0 .. 1; which ones follows from the seed).
  double lidar_packet_loss = 0.0;
  // IMU: "auto" (the LiDAR's built-in IMU if the model has one, else an external IMU; live: none), "builtin",
  // "external" (a separate IMU at the body origin, where rig.yaml's T_imu_lidar puts it, on raw/imu at
  // 200 Hz; live: a flight controller's MAVLink stream to mavlink_port, as on a drone) or "none".
  std::string imu = "auto";
  // Live, --imu external: the flight controller's MAVLink stream goes to interface:mavlink_port (the companion
  // computer, PX4's onboard link port 14540) as mavlink_message (highres_imu as PX4, scaled_imu as ArduPilot).
  std::uint16_t mavlink_port = 14540;
  std::string mavlink_message = "highres_imu";
  // Camera. Frame rate 0: no camera at all (no raw/thermal; LIO-only runs).
  double thermal_frame_rate_hz = 50.0;
  std::string thermal_pixel_format = "Mono16";  // Mono16 or Mono14
  double thermal_netd_mk = 35.0;
  double thermal_fpn_sigma_dn = 0.0;
  double thermal_offset_drift_dn_per_min = 0.0;
  // Pixels on an edge between surfaces integrate their area (EdgeSupersampler: 4 sub-pixel rays each), so
  // edges land where the lens puts them to 1/8 px instead of to the pixel that holds the centre ray. What a
  // calibration or any sub-pixel edge measurement needs; it costs ~40-70 % more CPU per frame on edge-rich
  // views, so it is off unless asked for (tests/bench/README.md, bench_sim_realtime).
  bool thermal_edge_integration = false;
  double camera_clock_offset_s = 321.0;
  double camera_clock_drift_ppm = -20.0;
  std::string camera_serial = "TLSIM0001";
  // Blackbody mode (--blackbody-set-points): the camera sees a simulated blackbody stepping through set points
  // instead of the scene (BlackbodySchedule.hpp); the LiDAR and IMU go on in the scene.
  BlackbodyOptions blackbody;
  // Live wire endpoints (loopback by default: lo carries no broadcasts, so the emulator sends its
  // discovery broadcasts to this address).
  std::string interface = "127.0.0.1";
  std::string broadcast_address = "127.0.0.1";
  std::uint16_t broadcast_port = 55000;
  std::uint16_t command_port = 65000;
};

enum class ImuMode {
  kBuiltin,   // the Livox device's own IMU: Livox IMU packets (live) / raw/imu from them (record)
  kExternal,  // a separate IMU of the same noise model, sampled at the body origin, straight to raw/imu
  kNone,
};
const char* to_string(ImuMode mode) noexcept;
// The IMU of a run from --imu, the model and the mode (live or record). Throws std::invalid_argument naming
// --imu for builtin on a model without one, or external on a live run (the daemon has no wire protocol for
// a separate IMU).
ImuMode resolve_imu_mode(const SimOptions& options, bool model_has_imu);

// The rig the simulator uses (ground truth): the paper's rig (sim/rig default_rig) with the simulated lens
// and the imager's true gain and offset and the chosen LiDAR model.
rig::RigCalibration simulated_rig(const SimOptions& options);
// The device clocks of `options` (ground truth, the truth folder's clocks.yaml).
TruthClocks simulated_clocks(const SimOptions& options);

// UTC ns of a record run's t = 0: the scene's date at the start time of day in the scene's time zone, so a
// recording's stamps say when (in the simulated world) it was taken and repeat exactly from run to run.
std::int64_t record_epoch_ns(const SimulatedWorld& world);

}  // namespace thermolio::sim
