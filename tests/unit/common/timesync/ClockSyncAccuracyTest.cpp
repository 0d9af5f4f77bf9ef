// How close ClockSync gets to a known device clock through a delaying link, at the packet rates of the rig:
// Livox LiDAR (1000 packets/s) and the thermal camera (50 frames/s). Bounds asserted: mapping error over the
// window <= 50 us (LiDAR) and <= 200 us (camera) after 5 s, drift within 2 ppm after 30 s. The figures
// actually reached are printed (RecordProperty and stdout) so a regression shows before it fails.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <string>

#include "SyntheticLink.hpp"
#include "common/timesync/ClockSync.hpp"

namespace thermolio::timesync {
namespace {

using testing::feed;
using testing::max_mapping_error_s;
using testing::SyntheticLink;
using testing::TrueClock;


struct RateCase {
  const char* name;
  double rate_hz;
  double drift_ppm;
  double bound_after_5s_s;
};

class ClockSyncAccuracy : public ::testing::TestWithParam<RateCase> {};

void report(const std::string& key, double value) {
  ::testing::Test::RecordProperty(key, std::to_string(value));
  std::cout << "  " << key << " = " << value << "\n";
}

TEST_P(ClockSyncAccuracy, MappingErrorAfter5sIsWithinBound) {
  const RateCase c = GetParam();
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    TrueClock truth;
    truth.drift_ppm = c.drift_ppm;
    truth.ref_device_ns = testing::kDeviceStartNs + 17'000'000'000;
    SyntheticLink link(truth, c.rate_hz, seed);
    ClockSync sync;
    const auto samples = link.stream(testing::kDeviceStartNs, 5.0);
    feed(sync, samples);
    ASSERT_EQ(sync.state(), ClockSyncState::kLocked);
    const double error_s =
        max_mapping_error_s(sync, truth, samples.front().device_ns, samples.back().device_ns);
    report(std::string(c.name) + "_seed" + std::to_string(seed) + "_max_error_5s_us", error_s * 1e6);
    EXPECT_LE(error_s, c.bound_after_5s_s) << c.name << " seed " << seed;
    EXPECT_GT(sync.rejected_count(), 0) << "the 20 ms spikes should have been rejected";
    EXPECT_NEAR(
        sync.offset_s() - 1234.5 -
            c.drift_ppm * 1e-6 * static_cast<double>(sync.reference_device_ns() - truth.ref_device_ns) * 1e-9,
        0.0, c.bound_after_5s_s);
  }
}

TEST_P(ClockSyncAccuracy, DriftAfter30sIsWithin2ppm) {
  const RateCase c = GetParam();
  for (uint64_t seed = 11; seed <= 13; ++seed) {
    TrueClock truth;
    truth.drift_ppm = c.drift_ppm;
    SyntheticLink link(truth, c.rate_hz, seed);
    ClockSync sync;
    const auto samples = link.stream(testing::kDeviceStartNs, 30.0);
    feed(sync, samples);
    report(std::string(c.name) + "_seed" + std::to_string(seed) + "_drift_error_30s_ppm",
           sync.drift_ppm() - c.drift_ppm);
    EXPECT_NEAR(sync.drift_ppm(), c.drift_ppm, 2.0);
    EXPECT_FALSE(sync.drift_limited());
    const double error_s =
        max_mapping_error_s(sync, truth, samples.front().device_ns, samples.back().device_ns);
    report(std::string(c.name) + "_seed" + std::to_string(seed) + "_max_error_30s_us", error_s * 1e6);
    EXPECT_LE(error_s, c.bound_after_5s_s);
    // The residual is the typical lowest delay per sub-window: tens of microseconds, not the spikes.
    EXPECT_LT(sync.residual_s(), 100e-6);
  }
}

// Beyond the window the drift keeps being followed: 90 s, so the window has slid twice.
TEST_P(ClockSyncAccuracy, SlidingWindowKeepsTheBound) {
  const RateCase c = GetParam();
  TrueClock truth;
  truth.drift_ppm = c.drift_ppm;
  SyntheticLink link(truth, c.rate_hz, 21);
  ClockSync sync;
  const auto samples = link.stream(testing::kDeviceStartNs, 90.0);
  feed(sync, samples);
  const int64_t newest = samples.back().device_ns;
  const double error_s = max_mapping_error_s(sync, truth, newest - 30'000'000'000, newest);
  report(std::string(c.name) + "_max_error_90s_us", error_s * 1e6);
  EXPECT_LE(error_s, c.bound_after_5s_s);
  EXPECT_LE(sync.window_bucket_count(), 121);
}

// A loaded link: 5x the queueing delay, 5 % spikes, and every 1.7 s a 20 ms stall after which everything
// queued is delivered at once (a busy receive thread), so the spikes come in runs.
TEST_P(ClockSyncAccuracy, LoadedLinkWithStallsKeepsTheBound) {
  const RateCase c = GetParam();
  TrueClock truth;
  truth.drift_ppm = c.drift_ppm;
  testing::DelayModel loaded;
  loaded.exponential_mean_s = 750e-6;
  loaded.jitter_sigma_s = 100e-6;
  loaded.spike_probability = 0.05;
  SyntheticLink link(truth, c.rate_hz, 31, loaded);
  auto samples = link.stream(testing::kDeviceStartNs, 10.0);
  const int64_t first_host = samples.front().host_ns;
  for (testing::Sample& s : samples) {
    const int64_t since_ns = (s.host_ns - first_host) % 1'700'000'000;
    if (since_ns < 20'000'000) s.host_ns += 20'000'000 - since_ns;
  }
  ClockSync sync;
  feed(sync, samples);
  EXPECT_EQ(sync.jump_count(), 0);
  const double error_s =
      max_mapping_error_s(sync, truth, samples.front().device_ns, samples.back().device_ns);
  report(std::string(c.name) + "_loaded_max_error_10s_us", error_s * 1e6);
  EXPECT_LE(error_s, c.bound_after_5s_s);
}

INSTANTIATE_TEST_SUITE_P(Rates, ClockSyncAccuracy,
                         ::testing::Values(RateCase{"lidar_plus50ppm", 1000.0, 50.0, 50e-6},
                                           RateCase{"lidar_minus50ppm", 1000.0, -50.0, 50e-6},
                                           RateCase{"camera_plus50ppm", 50.0, 50.0, 200e-6},
                                           RateCase{"camera_minus50ppm", 50.0, -50.0, 200e-6}),
                         [](const ::testing::TestParamInfo<RateCase>& case_info) {
                           return case_info.param.name;
                         });

}  // namespace
}  // namespace thermolio::timesync
