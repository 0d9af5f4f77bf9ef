#include <gtest/gtest.h>

#include <cstdint>

#include "daemon/drivers/lidar/LivoxDriverConfig.hpp"
#include "daemon/drivers/lidar/TimestampGapCounter.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::drivers {
namespace {

TEST(TimestampGapCounter, CountsMissingPacketsFromStampGaps) {
  TimestampGapCounter c(400'000.0, 60e9);  // Avia type 2: 96 x 4.167 us
  EXPECT_EQ(c.observe(1'000'000'000), 0u);
  EXPECT_EQ(c.observe(1'000'400'000), 0u);
  EXPECT_EQ(c.observe(1'001'600'000), 2u);  // two packets missing
  EXPECT_EQ(c.observe(1'002'000'016), 0u);  // drift of a few ppm is not loss
  EXPECT_EQ(c.discontinuities(), 0u);
}

TEST(TimestampGapCounter, BackwardsOrHugeStepsAreDiscontinuitiesNotLoss) {
  TimestampGapCounter c(400'000.0, 60e9);
  c.observe(5'000'000'000);
  EXPECT_EQ(c.observe(1'000), 0u);              // device rebooted
  EXPECT_EQ(c.observe(1'000 + 400'000), 0u);    // counting resumes from the new stamp
  EXPECT_EQ(c.observe(INT64_MAX), 0u);          // hostile stamp
  EXPECT_EQ(c.observe(INT64_MIN), 0u);
  EXPECT_EQ(c.observe(INT64_MIN), 0u);          // duplicate
  EXPECT_EQ(c.discontinuities(), 4u);
  c.forget();
  EXPECT_EQ(c.observe(42), 0u);
}

TEST(LivoxDriverConfig, RefusesOutOfRangeFieldsByName) {
  auto refused = [](auto edit, const char* field) {
    LivoxDriverConfig c;
    edit(c);
    test::expect_throw_naming([&] { validate(c); }, field);
  };
  refused([](LivoxDriverConfig& c) { c.host_address = "localhost"; }, "host_address");
  refused([](LivoxDriverConfig& c) { c.devices = {{"", ""}}; }, "devices[0]");
  refused([](LivoxDriverConfig& c) { c.devices = {{"", "1.2.3"}}; }, "devices[0].ip");
  refused([](LivoxDriverConfig& c) { c.expected_data_type = 6; }, "expected_data_type");
  refused([](LivoxDriverConfig& c) { c.reconnect_after_s = 0; }, "reconnect_after_s");
  refused([](LivoxDriverConfig& c) { c.heartbeat_period_s = -1; }, "heartbeat_period_s");
  EXPECT_NO_THROW(validate(LivoxDriverConfig{}));
}

}  // namespace
}  // namespace thermolio::drivers
