#pragma once
// Builds the sensor drivers the configuration asks for (or the replay source) and adds them to the hub:
//   - replay.file set: the replay source serves lidar, imu and thermal, whatever the drivers say;
//   - otherwise sensors.lidar.driver livox -> a LivoxDriver ("lidar" and "imu"), none -> both entries
//     "not configured" (with sensors.imu.driver mavlink the LiDAR's IMU is not asked for and a MavlinkImuDriver
//     serves "imu"); sensors.camera.driver aravis -> an AravisCamera ("thermal"), none -> "not configured".
// The drivers get the hub's callbacks; they start with the hub (SensorHub::start()).
#include "daemon/DaemonConfig.hpp"

namespace thermolio::daemon {

class SensorHub;
class ReplaySource;

// Returns the replay source when replay.file is set (owned by the hub), otherwise nullptr. Checks the
// configuration first (DaemonConfig::validate: config::ConfigError naming the key); throws
// std::runtime_error naming the key or the file when a driver cannot be built.
ReplaySource* add_sensor_drivers(const DaemonConfig& config, SensorHub& hub);

}  // namespace thermolio::daemon
