// The MAVLink IMU driver against the flight-controller emulator (sim/mavlink) over loopback UDP: what the FC
// measured arrives in the driver's units, the FC's clock (42 s since boot, 15 ppm fast) is mapped onto the host
// clock within a millisecond of the emulator's truth, by the stream and by TIMESYNC alike, and bad input is
// counted, never delivered.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "common/mavlink/MavlinkMessages.hpp"
#include "common/net/UdpSocket.hpp"
#include "daemon/drivers/imu/MavlinkImuDriver.hpp"
#include "sim/livox/AnalyticSources.hpp"
#include "sim/mavlink/FlightControllerEmulator.hpp"

namespace thermolio::drivers {
namespace {

bool wait_until(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

// A rotating IMU: known gyro and gravity, the same at every time, so the units can be checked exactly.
class KnownImu : public sim::ImuSource {
 public:
  livox::ImuSample sample(double) override {
    livox::ImuSample s;
    s.gyro_x_rad_s = 0.01f;
    s.gyro_y_rad_s = -0.02f;
    s.gyro_z_rad_s = 0.5f;
    s.acc_x_g = 0.1f;
    s.acc_y_g = 0.0f;
    s.acc_z_g = 1.0f;
    return s;
  }
};

struct Received {
  std::mutex mutex;
  std::vector<ImuReading> readings;
  std::size_t size() {
    std::lock_guard lock(mutex);
    return readings.size();
  }
};

struct Rig {
  KnownImu imu;
  Received received;
  std::unique_ptr<MavlinkImuDriver> driver;
  std::unique_ptr<sim::FlightControllerEmulator> fc;

  explicit Rig(const std::string& message = "highres_imu") {
    MavlinkImuConfig dc;
    dc.listen_address = "127.0.0.1";
    dc.listen_port = 0;
    dc.timesync_period_s = 0.1;
    dc.lost_after_s = 0.5;
    driver = std::make_unique<MavlinkImuDriver>(dc, [this](const ImuReading& r) {
      std::lock_guard lock(received.mutex);
      received.readings.push_back(r);
    });
    driver->start();
    sim::FlightControllerConfig fcc;
    fcc.bind_port = 0;
    fcc.target_port = driver->port();
    fcc.imu_message = message;
    fc = std::make_unique<sim::FlightControllerEmulator>(fcc, imu);
    fc->start();
  }
};

TEST(MavlinkImuDriver, HighresImuArrivesInGAndRadPerSecondOnTheHostClock) {
  Rig rig;
  ASSERT_TRUE(wait_until([&] { return rig.received.size() >= 600; }, 10.0))
      << rig.received.size() << " samples; " << rig.driver->status()[0].detail;
  const auto status = rig.driver->status()[0];
  EXPECT_EQ(status.name, "imu");
  EXPECT_EQ(status.state, thermolio_msg_SENSOR_STREAMING) << status.detail;
  EXPECT_EQ(status.malformed, 0u);
  EXPECT_NE(status.detail.find("PX4"), std::string::npos) << status.detail;

  std::lock_guard lock(rig.received.mutex);
  const auto& r = rig.received.readings;
  EXPECT_FLOAT_EQ(r.back().sample.gyro_z_rad_s, 0.5f);
  EXPECT_NEAR(r.back().sample.acc_z_g, 1.0f, 1e-6f);  // m/s^2 on the wire, g delivered
  EXPECT_NEAR(r.back().sample.acc_x_g, 0.1f, 1e-6f);
  // The FC's own stamps: 42 s since boot at the start, every 5 ms.
  EXPECT_GT(r.front().device_stamp_ns, 42'000'000'000);
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double step_ms = (r[i].device_stamp_ns - r[i - 1].device_stamp_ns) * 1e-6;
    ASSERT_NEAR(step_ms, 5.0, 0.01) << i;
  }
  // The second half is mapped (the sync has locked): each stamp within 1 ms of the truth.
  double worst_ms = 0;
  std::size_t mapped = 0;
  for (std::size_t i = r.size() / 2; i < r.size(); ++i) {
    if (!r[i].host_stamp_mapped) continue;
    ++mapped;
    worst_ms = std::max(worst_ms, std::abs(r[i].host_stamp_ns - rig.fc->true_realtime_ns(r[i].device_stamp_ns)) * 1e-6);
  }
  std::printf("stream mapping: %zu mapped samples, worst %.3f ms from the truth\n", mapped, worst_ms);
  EXPECT_GT(mapped, r.size() / 4);
  EXPECT_LT(worst_ms, 1.0);
}

TEST(MavlinkImuDriver, TimesyncMeasuresTheFlightControllersOffsetWithinAMillisecond) {
  Rig rig;
  ASSERT_TRUE(wait_until([&] { return rig.driver->timesync().answers >= 10; }, 10.0)) << rig.driver->status()[0].detail;
  const auto t = rig.driver->timesync();
  // Truth: host time minus FC time now (it moves by the FC's 15 ppm drift: 15 us a second), from the
  // emulator's clock model, at the FC time of the latest sample.
  std::int64_t fc_now = 0;
  {
    std::lock_guard lock(rig.received.mutex);
    ASSERT_FALSE(rig.received.readings.empty());
    fc_now = rig.received.readings.back().device_stamp_ns;
  }
  const double truth_s = (rig.fc->true_realtime_ns(fc_now) - fc_now) * 1e-9;
  std::printf("TIMESYNC: offset %.6f s (truth %.6f s), round trip %.3f ms\n", t.offset_s, truth_s, t.round_trip_s * 1e3);
  EXPECT_LT(std::abs(t.offset_s - truth_s), 1e-3);
  EXPECT_LT(t.round_trip_s, 0.05);
  EXPECT_GE(rig.fc->counters().timesync_answered, 10u);
  EXPECT_NE(rig.driver->status()[0].detail.find("TIMESYNC offset"), std::string::npos);
}

TEST(MavlinkImuDriver, ScaledImuAsArduPilotSendsIt) {
  Rig rig("scaled_imu");
  ASSERT_TRUE(wait_until([&] { return rig.received.size() >= 50; }, 10.0)) << rig.driver->status()[0].detail;
  std::lock_guard lock(rig.received.mutex);
  const auto& s = rig.received.readings.back().sample;
  EXPECT_NEAR(s.gyro_z_rad_s, 0.5f, 1e-3f);  // mrad/s on the wire
  EXPECT_NEAR(s.acc_z_g, 1.0f, 1e-3f);       // mG on the wire
  // SCALED_IMU's stamps are whole milliseconds.
  EXPECT_EQ(rig.received.readings.back().device_stamp_ns % 1'000'000, 0);
}

TEST(MavlinkImuDriver, GarbageAndBadChecksumsAreCountedNotDelivered) {
  Rig rig;
  ASSERT_TRUE(wait_until([&] { return rig.received.size() >= 20; }, 10.0));
  net::UdpSocket attacker("127.0.0.1", 0);
  const sockaddr_in to = net::ipv4_address("127.0.0.1", rig.driver->port());
  mavlink::HighresImu forged;
  forged.time_usec = 1;
  forged.acc_m_s2 = {100, 100, 100};
  forged.fields_updated = mavlink::HighresImu::kAccAndGyro;
  auto bad = mavlink::frame_v2(forged, 0, 1, 1);
  bad[12] ^= std::byte{0x40};  // a flipped bit: the checksum no longer matches
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(attacker.send_to(to, bad));
    ASSERT_TRUE(attacker.send_to(to, std::vector<std::byte>(40, std::byte{0x33})));
  }
  ASSERT_TRUE(wait_until([&] { return rig.driver->status()[0].malformed >= 10; }, 3.0))
      << rig.driver->status()[0].malformed;
  std::lock_guard lock(rig.received.mutex);
  for (const auto& r : rig.received.readings) ASSERT_LT(r.sample.acc_x_g, 1.0f);  // nothing forged got through
}

TEST(MavlinkImuDriver, ASilentFlightControllerIsLostThenFoundAgain) {
  Rig rig;
  ASSERT_TRUE(wait_until([&] { return rig.received.size() >= 20; }, 10.0));
  rig.fc->stop();
  ASSERT_TRUE(wait_until([&] { return rig.driver->status()[0].state == thermolio_msg_SENSOR_LOST; }, 3.0))
      << rig.driver->status()[0].detail;
  rig.fc->start();
  ASSERT_TRUE(wait_until([&] { return rig.driver->status()[0].state == thermolio_msg_SENSOR_STREAMING; }, 5.0))
      << rig.driver->status()[0].detail;
  EXPECT_EQ(rig.driver->status()[0].reconnects, 1u);
}

}  // namespace
}  // namespace thermolio::drivers
