// add_sensor_drivers: the entries a configuration gives the hub. "none" drivers are "not configured";
// the live drivers start against an empty loopback network, search, and stop at once.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "daemon/DaemonConfig.hpp"
#include "daemon/sensors/DriverFactory.hpp"
#include "daemon/sensors/SensorHub.hpp"

namespace thermolio::daemon {
namespace {

using ::testing::HasSubstr;

std::map<std::string, status::SensorStatus> by_name(const std::vector<status::SensorStatus>& entries) {
  std::map<std::string, status::SensorStatus> out;
  for (const auto& e : entries) out[e.name] = e;
  return out;
}

TEST(DriverFactory, DriversNoneGiveThreeNotConfiguredEntries) {
  DaemonConfig config;
  SensorHub hub(nullptr);
  EXPECT_EQ(add_sensor_drivers(config, hub), nullptr);
  hub.start();
  const auto entries = hub.status();
  hub.stop();
  ASSERT_EQ(entries.size(), 3u);
  const auto named = by_name(entries);
  for (const char* name : {"lidar", "imu", "thermal"}) {
    ASSERT_TRUE(named.count(name)) << name;
    EXPECT_EQ(named.at(name).state, thermolio_msg_SENSOR_NOT_CONFIGURED) << name;
  }
  EXPECT_THAT(named.at("imu").detail, HasSubstr("sensors.lidar.driver"));
  EXPECT_THAT(named.at("thermal").detail, HasSubstr("sensors.camera.driver"));
}

TEST(DriverFactory, InvalidConfigurationIsRefusedNamingTheKey) {
  DaemonConfig config;
  config.camera.driver = "aravis";  // and no camera selector
  SensorHub hub(nullptr);
  try {
    add_sensor_drivers(config, hub);
    FAIL() << "built an aravis camera without a selector";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.key(), "sensors.camera.serial_number");
  }
  EXPECT_TRUE(hub.status().empty());
}

TEST(DriverFactory, LiveDriversStartSearchingAgainstNothingAndStopPromptly) {
  DaemonConfig config;
  config.lidar.driver = "livox";
  config.lidar.livox.host_address = "127.0.0.1";
  config.lidar.livox.listen_address = "127.0.0.1";
  config.lidar.livox.broadcast_port = 0;  // ephemeral: no Livox device (or parallel test) sends there
  config.camera.driver = "aravis";
  // A loopback address where nothing listens (GigE servers of other tests bind 127.0.0.1 only), opened
  // directly: no discovery leaves the host.
  config.camera.aravis.selector.ip_address = "127.0.0.213";
  config.camera.aravis.reconnect_period_s = 0.1;
  SensorHub hub(nullptr);
  EXPECT_EQ(add_sensor_drivers(config, hub), nullptr);

  const auto before = by_name(hub.status());
  ASSERT_EQ(before.size(), 3u);
  for (const char* name : {"lidar", "imu", "thermal"}) {
    ASSERT_TRUE(before.count(name)) << name;
    EXPECT_EQ(before.at(name).state, thermolio_msg_SENSOR_NOT_CONFIGURED) << name << ": not started yet";
  }

  hub.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a few search rounds
  const auto running = by_name(hub.status());
  ASSERT_EQ(running.size(), 3u);
  EXPECT_EQ(running.at("lidar").state, thermolio_msg_SENSOR_SEARCHING) << running.at("lidar").detail;
  EXPECT_EQ(running.at("thermal").state, thermolio_msg_SENSOR_SEARCHING) << running.at("thermal").detail;
  // The IMU is searched for with the LiDAR (the model, hence whether it has one, is not known yet).
  EXPECT_EQ(running.at("imu").state, thermolio_msg_SENSOR_SEARCHING) << running.at("imu").detail;
  EXPECT_THAT(running.at("thermal").detail, HasSubstr("127.0.0.213"));
  EXPECT_EQ(running.at("lidar").received, 0u);

  // A hang check, not a speed test: stopping must not wait for a device that never answers.
  const auto t0 = std::chrono::steady_clock::now();
  hub.stop();
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(stop_s, 10.0);
  EXPECT_FALSE(hub.running());
}

}  // namespace
}  // namespace thermolio::daemon
