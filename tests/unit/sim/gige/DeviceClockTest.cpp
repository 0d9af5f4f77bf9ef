#include "sim/gige/DeviceClock.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace thermolio::sim::gige {
namespace {

TEST(DeviceClock, FollowsStartAndDrift) {
  DeviceClockConfig config;
  config.device_clock_at_start_s = 12.5;
  config.drift_ppm = 40.0;
  const int64_t host_start_ns = 1'800'000'000'000'000'000;
  const DeviceClock clock(config, host_start_ns);
  EXPECT_EQ(clock.device_ns(host_start_ns), 12'500'000'000);
  // 100 s of host time: 100 s + 40 ppm = 100.004 s of device time.
  EXPECT_EQ(clock.device_ns(host_start_ns + 100'000'000'000), 12'500'000'000 + 100'004'000'000);
  EXPECT_NEAR(clock.offset_at_start_s(), 1.8e9 - 12.5, 1e-6);
  for (int64_t elapsed_ns : {0LL, 1LL, 999'999'999LL, 3'600'000'000'000LL}) {
    EXPECT_NEAR(static_cast<double>(clock.host_ns(clock.device_ns(host_start_ns + elapsed_ns))),
                static_cast<double>(host_start_ns + elapsed_ns), 1.0);
  }
}

TEST(DeviceClock, RejectsImpossibleClocks) {
  EXPECT_THROW(DeviceClock({-1.0, 0.0}, 0), std::invalid_argument);
  EXPECT_THROW(DeviceClock({0.0, 1000.0}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::sim::gige
