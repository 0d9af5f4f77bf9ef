#pragma once
// The emulator and scan-pattern settings of a run's LiDAR model, shared by the live and the record mode so
// that both produce the same packets.
#include "sim/app/SimOptions.hpp"
#include "sim/livox/LivoxDeviceModel.hpp"
#include "sim/livox/LivoxEmulatorConfig.hpp"
#include "sim/sensors/LivoxScanPattern.hpp"

namespace thermolio::sim {

struct LivoxSetup {
  LivoxDeviceModel model;
  ImuMode imu = ImuMode::kBuiltin;  // resolved from --imu
  LivoxEmulatorConfig emulator;
  LivoxScanPatternConfig pattern;
};

// Throws std::invalid_argument naming --lidar for an unknown model, --imu or --lidar-packet-loss for values
// that do not fit it.
LivoxSetup livox_setup(const SimOptions& options);

}  // namespace thermolio::sim
