// ClockSync outside the steady state: no data, start-up, clock jumps, host steps, stamps out of order,
// glitches, calibration offset and refused configurations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "SyntheticLink.hpp"
#include "common/timesync/ClockSync.hpp"

namespace thermolio::timesync {
namespace {

using testing::feed;
using testing::max_mapping_error_s;
using testing::Sample;
using testing::SyntheticLink;
using testing::TrueClock;

constexpr int64_t kSecondNs = 1'000'000'000;

TEST(ClockSyncEvents, NoSamplesMeansNoMapping) {
  const ClockSync sync;
  EXPECT_EQ(sync.state(), ClockSyncState::kInitialising);
  EXPECT_FALSE(sync.to_host(testing::kDeviceStartNs).has_value());
  EXPECT_EQ(sync.offset_s(), 0.0);
  EXPECT_EQ(sync.accepted_count(), 0);
  EXPECT_EQ(sync.rejected_count(), 0);
}

TEST(ClockSyncEvents, LocksAfterMinSamples) {
  ClockSyncConfig config;
  config.min_samples = 20;
  ClockSync sync(config);
  SyntheticLink link(TrueClock{}, 1000.0, 3);
  const auto samples = link.stream(testing::kDeviceStartNs, 1.0);
  for (int i = 0; i < 19; ++i) sync.add(samples[i].device_ns, samples[i].host_ns);
  EXPECT_EQ(sync.state(), ClockSyncState::kInitialising);
  EXPECT_FALSE(sync.to_host(testing::kDeviceStartNs).has_value());
  sync.add(samples[19].device_ns, samples[19].host_ns);
  EXPECT_EQ(sync.state(), ClockSyncState::kLocked);
  EXPECT_TRUE(sync.to_host(testing::kDeviceStartNs).has_value());
}

TEST(ClockSyncEvents, FixedOffsetIsAddedToEveryMappedTime) {
  ClockSyncConfig with_offset;
  with_offset.fixed_offset_s = 0.0125;
  ClockSync plain;
  ClockSync shifted(with_offset);
  SyntheticLink link(TrueClock{}, 50.0, 4);
  const auto samples = link.stream(testing::kDeviceStartNs, 5.0);
  feed(plain, samples);
  feed(shifted, samples);
  for (int64_t d : {testing::kDeviceStartNs, testing::kDeviceStartNs + 2 * kSecondNs, testing::kDeviceStartNs + 9 * kSecondNs}) {
    ASSERT_TRUE(plain.to_host(d) && shifted.to_host(d));
    EXPECT_EQ(*shifted.to_host(d) - *plain.to_host(d), 12'500'000);
  }
  EXPECT_NEAR(shifted.offset_s() - plain.offset_s(), 0.0125, 1e-9);
  EXPECT_EQ(shifted.drift_ppm(), plain.drift_ppm());
}

// Device reboot: its clock restarts near zero, so host - device steps by an hour.
TEST(ClockSyncEvents, ClockJumpIsDetectedAndRecovered) {
  TrueClock before;
  SyntheticLink link(before, 1000.0, 5);
  ClockSync sync;
  feed(sync, link.stream(testing::kDeviceStartNs, 10.0));
  ASSERT_EQ(sync.state(), ClockSyncState::kLocked);
  ASSERT_EQ(sync.jump_count(), 0);

  TrueClock after = before;
  after.offset_ns = before.host_of(testing::kDeviceStartNs + 10 * kSecondNs) + 2 * kSecondNs;  // rebooted, 2 s to boot
  after.drift_ppm = -30.0;
  link.set_clock(after);
  const auto rebooted = link.stream(0, 5.0);
  const auto first_bad = sync.rejected_count();
  // Until confirmed the old mapping stays in force; the first candidates are rejected.
  for (int i = 0; i < 4; ++i) sync.add(rebooted[i].device_ns, rebooted[i].host_ns);
  EXPECT_EQ(sync.jump_count(), 0);
  EXPECT_EQ(sync.state(), ClockSyncState::kLocked);
  EXPECT_EQ(sync.rejected_count(), first_bad + 4);
  sync.add(rebooted[4].device_ns, rebooted[4].host_ns);
  EXPECT_EQ(sync.jump_count(), 1);
  EXPECT_EQ(sync.state(), ClockSyncState::kJumped);
  EXPECT_FALSE(sync.to_host(rebooted[4].device_ns).has_value());
  EXPECT_EQ(sync.rejected_count(), first_bad) << "confirmed candidates are used, not rejected";

  for (std::size_t i = 5; i < rebooted.size(); ++i) sync.add(rebooted[i].device_ns, rebooted[i].host_ns);
  EXPECT_EQ(sync.state(), ClockSyncState::kLocked);
  EXPECT_EQ(sync.jump_count(), 1);
  const double error_s =
      max_mapping_error_s(sync, after, rebooted.front().device_ns, rebooted.back().device_ns);
  std::cout << "  max error 5 s after the jump = " << error_s * 1e6 << " us\n";
  EXPECT_LE(error_s, 50e-6);
}

TEST(ClockSyncEvents, IsolatedGlitchesAreRejectedNotJumps) {
  TrueClock truth;
  SyntheticLink link(truth, 1000.0, 6);
  ClockSync sync;
  auto samples = link.stream(testing::kDeviceStartNs, 10.0);
  // A corrupted stamp every 500 packets (device stamp off by 7 s) and a burst of four more.
  for (std::size_t i = 1000; i < samples.size(); i += 500) samples[i].device_ns += 7 * kSecondNs;
  for (std::size_t i = 6000; i < 6004; ++i) samples[i].device_ns -= 3 * kSecondNs;
  feed(sync, samples);
  EXPECT_EQ(sync.jump_count(), 0);
  EXPECT_EQ(sync.state(), ClockSyncState::kLocked);
  EXPECT_LE(max_mapping_error_s(sync, truth, testing::kDeviceStartNs, samples.back().device_ns), 50e-6);
}

// A host clock step smaller than jump_threshold_s but far beyond any delay: re-acquired, not ignored forever.
TEST(ClockSyncEvents, ModerateStepIsReacquired) {
  TrueClock truth;
  SyntheticLink link(truth, 1000.0, 7);
  ClockSync sync;
  feed(sync, link.stream(testing::kDeviceStartNs, 10.0));
  TrueClock stepped = truth;
  stepped.offset_ns += 80'000'000;  // 80 ms
  link.set_clock(stepped);
  const auto after = link.stream(testing::kDeviceStartNs + 10 * kSecondNs, 8.0);
  feed(sync, after);
  EXPECT_EQ(sync.jump_count(), 1);
  EXPECT_EQ(sync.state(), ClockSyncState::kLocked);
  const int64_t newest = after.back().device_ns;
  EXPECT_LE(max_mapping_error_s(sync, stepped, newest - 4 * kSecondNs, newest), 50e-6);
}

TEST(ClockSyncEvents, OutOfOrderStampsWithinTheWindowAreUsed) {
  TrueClock truth;
  SyntheticLink link(truth, 1000.0, 8);
  auto samples = link.stream(testing::kDeviceStartNs, 10.0);
  // Reorder in blocks of 64 packets, as a receive thread pool or a NIC with several queues would.
  for (std::size_t i = 0; i + 64 <= samples.size(); i += 64) {
    std::shuffle(samples.begin() + static_cast<std::ptrdiff_t>(i),
                 samples.begin() + static_cast<std::ptrdiff_t>(i + 64), link.rng());
  }
  ClockSync sync;
  feed(sync, samples);
  EXPECT_EQ(sync.jump_count(), 0);
  const int64_t newest = testing::kDeviceStartNs + 10 * kSecondNs;
  EXPECT_LE(max_mapping_error_s(sync, truth, testing::kDeviceStartNs, newest), 50e-6);

  // A stamp older than the window is refused and changes nothing.
  const auto before = *sync.to_host(newest);
  const auto rejected = sync.rejected_count();
  ClockSync longer(sync);
  feed(longer, link.stream(testing::kDeviceStartNs + 10 * kSecondNs, 30.0));
  const auto newest_longer = *longer.to_host(newest);
  const auto rejected_longer = longer.rejected_count();
  longer.add(testing::kDeviceStartNs + kSecondNs, truth.host_of(testing::kDeviceStartNs + kSecondNs) - 1'000'000);
  EXPECT_EQ(longer.rejected_count(), rejected_longer + 1);
  EXPECT_EQ(*longer.to_host(newest), newest_longer);
  EXPECT_EQ(*sync.to_host(newest), before);
  EXPECT_EQ(sync.rejected_count(), rejected);
}

TEST(ClockSyncEvents, ExtremeStampsNeverOverflow) {
  ClockSync sync;
  constexpr int64_t kMax = std::numeric_limits<int64_t>::max();
  constexpr int64_t kMin = std::numeric_limits<int64_t>::min();
  sync.add(kMin, kMax);  // host - device overflows
  EXPECT_EQ(sync.rejected_count(), 1);
  SyntheticLink link(TrueClock{}, 1000.0, 9);
  feed(sync, link.stream(testing::kDeviceStartNs, 2.0));
  ASSERT_EQ(sync.state(), ClockSyncState::kLocked);
  sync.add(kMax, kMax);
  sync.add(kMin, 0);
  EXPECT_EQ(sync.jump_count(), 0);
  EXPECT_FALSE(sync.to_host(kMax).has_value());
  EXPECT_FALSE(sync.to_host(kMin).has_value());
  EXPECT_TRUE(sync.to_host(testing::kDeviceStartNs).has_value());
}

TEST(ClockSyncEvents, BadConfigurationsAreRefusedByName) {
  const auto message_of = [](ClockSyncConfig config) -> std::string {
    try {
      ClockSync sync(config);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  ClockSyncConfig c;
  c.window_s = 0;
  EXPECT_NE(message_of(c).find("window_s"), std::string::npos) << message_of(c);
  c = {};
  c.bucket_s = 60;
  EXPECT_NE(message_of(c).find("bucket_s"), std::string::npos) << message_of(c);
  c = {};
  c.min_samples = 0;
  EXPECT_NE(message_of(c).find("min_samples"), std::string::npos) << message_of(c);
  c = {};
  c.max_drift_ppm = -1;
  EXPECT_NE(message_of(c).find("max_drift_ppm"), std::string::npos) << message_of(c);
  c = {};
  c.jump_threshold_s = 0.001;
  EXPECT_NE(message_of(c).find("jump_threshold_s"), std::string::npos) << message_of(c);
  c = {};
  c.fixed_offset_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of(c).find("fixed_offset_s"), std::string::npos) << message_of(c);
  EXPECT_EQ(message_of(ClockSyncConfig{}), "accepted");
}

TEST(ClockSyncEvents, StateNames) {
  EXPECT_STREQ(to_string(ClockSyncState::kInitialising), "initialising");
  EXPECT_STREQ(to_string(ClockSyncState::kLocked), "locked");
  EXPECT_STREQ(to_string(ClockSyncState::kJumped), "jumped");
}

}  // namespace
}  // namespace thermolio::timesync
