#include "daemon/sensors/DriverFactory.hpp"

#include <memory>

#include "daemon/replay/ReplaySource.hpp"
#include "daemon/sensors/SensorHub.hpp"

namespace thermolio::daemon {

ReplaySource* add_sensor_drivers(const DaemonConfig& config, SensorHub& hub) {
  if (!config.replay_file.empty()) {
    ReplayConfig rc;
    rc.path = config.replay_file;
    rc.device_id = config.replay_device_id;
    rc.rate = config.replay_rate;
    auto replay = std::make_unique<ReplaySource>(rc, hub.lidar_callbacks(), hub.thermal_callback());
    ReplaySource* raw = replay.get();
    hub.add(std::move(replay));
    return raw;
  }
  if (config.lidar_driver == "none") {
    hub.add_not_configured("lidar", "sensors.lidar.driver is none");
    hub.add_not_configured("imu", "sensors.lidar.driver is none");
  }
  if (config.camera_driver == "none") hub.add_not_configured("thermal", "sensors.camera.driver is none");
  return nullptr;
}

}  // namespace thermolio::daemon
