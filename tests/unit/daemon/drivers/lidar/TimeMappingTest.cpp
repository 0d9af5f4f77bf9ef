// Device clock -> host clock through the driver's ClockSync, against the emulator's known clock model
// (offset +123.456 s, drift +40 ppm): the mapped stamp of a packet's first point must be the host time at
// which the emulator's true clock fired it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/unit/daemon/drivers/lidar/LinkTestSupport.hpp"

namespace thermolio::test {
namespace {

// Loopback bound: the lower envelope follows the fastest packets, whose delay (emulator wake-up and
// sendto to kernel receive stamp) is tens of microseconds; 200 us leaves room for a loaded machine. Under
// AddressSanitizer every thread of the emulator and the driver runs several times slower and the wake-up
// jitter of two parallel tests reaches the envelope (measured 290 us in CI): 1 ms there, still three orders
// below the offset (1234 s) and the drift (30 ppm) that the mapping removes.
// GCC says __SANITIZE_ADDRESS__, Clang (the sanitizer pass's compiler) __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define THERMOLIO_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define THERMOLIO_UNDER_ASAN 1
#endif
#endif
#if defined(THERMOLIO_UNDER_ASAN)
constexpr double kBoundUs = 1000.0;
// The drift is fitted on the fastest packets' lower envelope; a sanitized, loaded sender leaves that envelope
// tens of microseconds off at either end (measured 69 us in CI: -5 ppm fitted from 2 s). Twice the data halves
// what that does to the fitted drift.
constexpr double kDataS = 4.0;
#else
constexpr double kBoundUs = 200.0;
// A loaded machine does the same to an unsanitized sender (a cold CI run: -5 ppm fitted from 2 s, 35 off).
constexpr double kDataS = 4.0;
#endif

TEST(LivoxLinkTimeMapping, OffsetAndDriftAreRemovedWithinTheLoopbackBound) {
  Link link(livox::DeviceType::kAvia, [](sim::LivoxEmulatorConfig& c) {
    c.clock_offset_s = 123.456;
    c.clock_drift_ppm = 40.0;
  });
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0))
      << link.lidar().detail;
  // kDataS of Avia data (2500 packets a second).
  ASSERT_TRUE(wait_until([&] { return link.recorder.point_count() > static_cast<std::size_t>(2500 * kDataS); },
                         4.0 + kDataS));
  const auto received = link.recorder.points();

  // The device stamps really carry the offset and drift (the test would prove nothing otherwise).
  const auto& first = received.front();
  EXPECT_GT(first.device_ns, 123'456'000'000);
  std::vector<double> errors_us;
  for (std::size_t i = received.size() / 2; i < received.size(); ++i) {  // the second second: locked
    const auto& p = received[i];
    ASSERT_TRUE(p.mapped);
    errors_us.push_back((p.host_ns - link.emulator->true_realtime_ns(p.device_ns)) * 1e-3);
  }
  std::sort(errors_us.begin(), errors_us.end());
  const double median = errors_us[errors_us.size() / 2];
  const double worst = std::max(std::abs(errors_us.front()), std::abs(errors_us.back()));
  const auto sent = link.emulator->counters();
  std::printf("time mapping error over %zu packets: min %.1f us, median %.1f us, max %.1f us "
              "(emulator send lateness: min %.1f us, max %.1f us)\n",
              errors_us.size(), errors_us.front(), median, errors_us.back(), sent.min_send_lateness_s * 1e6,
              sent.max_send_lateness_s * 1e6);
  EXPECT_LT(worst, kBoundUs);
  // Delays are never negative, so a lower-envelope mapping runs ahead of the truth only by what the fitted
  // drift makes of 2 s of data (a few us here; ~20 us under a thread sanitizer's slow sender).
  EXPECT_GT(errors_us.front(), -50.0);

  // Without the mapping the receive time would be off by the send latency only, but the raw device stamp
  // is off by the whole 123.456 s offset plus power-on: the mapping did the work.
  const auto& last = received.back();
  EXPECT_GT(std::abs(static_cast<double>(last.host_ns - last.device_ns)), 1e9);

  // The drift estimate, from kDataS of data: 80 us of accumulated drift a 2 s against the sender's jitter in
  // its fastest packets (a few us; tens under sanitizers), so only roughly here; the 30 s window tightens it.
  // ClockSync reports host rate / device rate - 1: a device clock 40 ppm fast is -40 ppm.
  EXPECT_NEAR(link.lidar().sync_drift_ppm, -40.0, 30.0);
  EXPECT_GE(link.lidar().sync_residual_s, 0.0);
}

TEST(LivoxLinkTimeMapping, ImuStampsMapOntoTheSameHostClock) {
  Link link(livox::DeviceType::kAvia, [](sim::LivoxEmulatorConfig& c) {
    c.clock_offset_s = 7.0;
    c.clock_drift_ppm = -25.0;
  });
  ASSERT_TRUE(wait_until([&] { return link.recorder.imu_count() > 250; }, 6.0)) << link.imu_status().detail;
  const auto imu = link.recorder.imu();
  double worst_us = 0;
  std::size_t mapped = 0;
  for (std::size_t i = imu.size() / 2; i < imu.size(); ++i) {
    if (!imu[i].mapped) continue;
    ++mapped;
    worst_us = std::max(worst_us, std::abs((imu[i].host_ns - link.emulator->true_realtime_ns(imu[i].device_ns)) * 1e-3));
  }
  EXPECT_GT(mapped, 100u);
  EXPECT_LT(worst_us, kBoundUs);
}

}  // namespace
}  // namespace thermolio::test
