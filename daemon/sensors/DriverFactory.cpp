#include "daemon/sensors/DriverFactory.hpp"

#include <memory>
#include <stdexcept>

#include "daemon/drivers/camera/AravisCamera.hpp"
#include "daemon/drivers/imu/MavlinkImuDriver.hpp"
#include "daemon/drivers/lidar/LivoxDriver.hpp"
#include "daemon/replay/ReplaySource.hpp"
#include "daemon/sensors/SensorHub.hpp"

namespace thermolio::daemon {

ReplaySource* add_sensor_drivers(const DaemonConfig& config, SensorHub& hub) {
  config.validate("configuration");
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

  if (config.lidar.driver == "livox") {
    drivers::LivoxDriverConfig livox = config.lidar.livox;
    if (config.imu.driver != "lidar") {
      livox.enable_imu = false;  // the IMU is another's (mavlink) or none at all
      livox.report_imu_entry = config.imu.driver == "none" ? livox.report_imu_entry : false;
    }
    try {
      hub.add(std::make_unique<drivers::LivoxDriver>(livox, hub.lidar_callbacks()));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("sensors.lidar: the Livox driver refuses the configuration: ") +
                               e.what());
    }
  } else {
    hub.add_not_configured("lidar", "sensors.lidar.driver is none");
    if (config.imu.driver != "mavlink") hub.add_not_configured("imu", "sensors.lidar.driver is none");
  }

  if (config.imu.driver == "mavlink") {
    try {
      hub.add(std::make_unique<drivers::MavlinkImuDriver>(config.imu.mavlink, hub.lidar_callbacks().on_imu));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("sensors.imu: the MAVLink driver refuses the configuration: ") + e.what());
    }
  }

  if (config.camera.driver == "aravis") {
    try {
      hub.add(std::make_unique<drivers::camera::AravisCamera>(config.camera.aravis, hub.thermal_callback()));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("sensors.camera: the Aravis driver refuses the configuration: ") +
                               e.what());
    }
  } else {
    hub.add_not_configured("thermal", "sensors.camera.driver is none");
  }
  return nullptr;
}

}  // namespace thermolio::daemon
