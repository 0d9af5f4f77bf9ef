#pragma once
// The simulator's device clocks (ground truth only; a rig file carries no truth):
//   device_time_s = offset_s + (1 + drift_ppm * 1e-6) * true_time_s
// where true_time_s is the simulation's time since the start of the run (the time axis of trajectory.tum
// minus run.yaml's epoch_ns). Positive drift: the device clock runs fast. A run's truth folder holds them as
// clocks.yaml beside rig.yaml:
//   lidar:  {offset_s, drift_ppm}   the LiDAR's clock (the Avia's IMU runs on it)
//   camera: {offset_s, drift_ppm}   the camera's clock
#include <cmath>
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::sim {

struct DeviceClockTruth {
  double offset_s =
      config::key(&offset_s, "offset_s", 0.0, "Device clock at true time 0, s", config::required);
  double drift_ppm = config::key(&drift_ppm, "drift_ppm", 0.0,
                                 {"within +-1e5 ppm", [](const double& ppm) { return std::abs(ppm) < 1e5; }},
                                 "Rate error, ppm (positive: runs fast)", config::required);
  double device_time_s(double true_time_s) const { return offset_s + (1.0 + drift_ppm * 1e-6) * true_time_s; }
  double true_time_s(double device_time_s) const {
    return (device_time_s - offset_s) / (1.0 + drift_ppm * 1e-6);
  }
  bool operator==(const DeviceClockTruth&) const = default;
};

struct TruthClocks {
  DeviceClockTruth lidar = config::group(&lidar, "lidar", config::required);
  DeviceClockTruth camera = config::group(&camera, "camera", config::required);
  bool operator==(const TruthClocks&) const = default;
};

// clocks.yaml as above, numbers as the shortest text that reads back to the same double.
std::string truth_clocks_yaml(const TruthClocks& clocks);
// Reads it back. Throws config::ConfigError(source, key, why) on an unknown or missing key, a non-number, a
// non-finite value or a drift beyond +-1e5 ppm.
TruthClocks truth_clocks_from_yaml(const std::string& text, const std::string& source);
TruthClocks load_truth_clocks(const std::string& path);

}  // namespace thermolio::sim
