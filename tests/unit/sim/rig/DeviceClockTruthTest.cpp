// The simulator's true device clocks: the clock model inverts, clocks.yaml reads back to the same doubles,
// and its errors name the file and the key.
#include <gtest/gtest.h>

#include <string>

#include "common/config/ConfigSchema.hpp"
#include "sim/rig/DeviceClockTruth.hpp"

namespace thermolio::sim {
namespace {

TEST(DeviceClockTruth, Inverts) {
  const DeviceClockTruth c{3.5, 40.0};
  EXPECT_DOUBLE_EQ(c.device_time_s(0.0), 3.5);
  EXPECT_NEAR(c.device_time_s(1000.0), 3.5 + 1000.04, 1e-9);
  EXPECT_NEAR(c.true_time_s(c.device_time_s(123.456)), 123.456, 1e-12);
}

TEST(DeviceClockTruth, ClocksFileRoundTripsExactly) {
  const TruthClocks clocks{{12.345678901234567, 37.5}, {-0.1234567, -12.25}};
  const std::string text = truth_clocks_yaml(clocks);
  EXPECT_EQ(truth_clocks_from_yaml(text, "clocks.yaml"), clocks);
  EXPECT_NE(text.find("lidar:\n  offset_s: 12.345678901234567\n"), std::string::npos) << text;
}

TEST(DeviceClockTruth, ClocksFileErrorsNameTheKey) {
  auto key_of = [](const std::string& yaml) {
    try {
      (void)truth_clocks_from_yaml(yaml, "bad.yaml");
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.source(), "bad.yaml");
      return e.key();
    }
    return std::string("(no error)");
  };
  const std::string camera = "camera: {offset_s: 1.0, drift_ppm: 2.0}\n";
  EXPECT_EQ(key_of("lidar: {offset_s: 1.0, drift_ppm: \"fast\"}\n" + camera), "lidar.drift_ppm");
  EXPECT_EQ(key_of("lidar: {offset_s: 1.0, drift_ppm: 2e5}\n" + camera), "lidar.drift_ppm");
  EXPECT_EQ(key_of("lidar: {offset_s: 1.0}\n" + camera), "lidar.drift_ppm");
  EXPECT_EQ(key_of(camera), "lidar");
  EXPECT_EQ(key_of("lidar: {offset_s: 1.0, drift_ppm: 2.0}\n" + camera + "imu: {offset_s: 0}\n"), "imu");
}

}  // namespace
}  // namespace thermolio::sim
