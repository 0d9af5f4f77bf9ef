// livox::LivoxLioPipeline: what the Livox side adds to lio::LioPipeline. Packets are cut into scans of the
// configured period, IMU samples arrive in g, and a re-initialisation (requested, or an IMU gap) starts the
// scan assembly over, so that points from before it never reach the new world frame.
#include <gtest/gtest.h>

#include <cmath>

#include "common/livox/scan/LivoxLioPipeline.hpp"

namespace thermolio::livox {
namespace {

constexpr int64_t kMs = 1'000'000;

LivoxLioPipelineConfig test_config() {
  LivoxLioPipelineConfig c;
  c.lio = lio::lio_defaults_for("avia");
  return c;
}

// A packet of 10 points 5 m ahead, 0.1 ms apart, its first point at t_ms.
DataPacket packet_at(double t_ms) {
  DataPacket p;
  p.timestamp_ns = std::llround(t_ms * 1e6);
  for (int i = 0; i < 10; ++i) {
    livox::LidarPoint pt;
    pt.x_m = 5.0f;
    pt.y_m = 0.1f * float(i);
    pt.z_m = 0.5f;
    pt.timestamp_ns = p.timestamp_ns + i * 100'000;
    p.points.push_back(pt);
  }
  return p;
}

// At rest, level: 1 g up.
ImuSample at_rest() {
  ImuSample s;
  s.acc_z_g = 1.0f;
  return s;
}

// One packet a millisecond over [from_ms, to_ms), an IMU sample every 5 ms with it.
void feed(LivoxLioPipeline& p, int from_ms, int to_ms) {
  for (int t = from_ms; t < to_ms; ++t) {
    if (t % 5 == 0) p.add_imu(t * kMs, at_rest());
    const DataPacket packet = packet_at(t);
    p.add_packet(packet.timestamp_ns, packet);
  }
}

TEST(LivoxLioPipeline, CutsPacketsIntoScansOfThePeriod) {
  LivoxLioPipeline p(test_config());
  feed(p, 0, 350);
  std::vector<lio::LioPipelineScan> out = p.poll();
  // A scan is handed out by the first packet after its end, when the IMU covers it already (a sample every
  // 5 ms, each before its packet): [0, 100), [100, 200) and [200, 300) ms are done; [300, 400) is open.
  EXPECT_EQ(p.counters().lidar_packets, 350u);
  EXPECT_EQ(p.counters().imu_samples, 70u);
  EXPECT_EQ(p.counters().scans_added, 3u);
  ASSERT_EQ(out.size(), 3u);
  for (std::size_t i = 0; i < out.size(); ++i)
    EXPECT_EQ(out[i].result.state.stamp_ns, int64_t(i + 1) * 100 * kMs);
  // The end of the stream: the open scan goes too, once the IMU covers its end.
  p.add_imu(400 * kMs, at_rest());
  out = p.finish();
  EXPECT_EQ(p.counters().scans_added, 4u);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].result.state.stamp_ns, 400 * kMs);
}

TEST(LivoxLioPipeline, ImuInGInitialisesOnlyWithTheUnitG) {
  // At rest for 2 s: 1 g is 9.81 m/s^2, within the initialiser's gravity range; read as 1 m/s^2 it is not.
  LivoxLioPipeline right(test_config());
  LivoxLioPipelineConfig c = test_config();
  c.imu_g_m_s2 = 1.0;
  LivoxLioPipeline wrong(c);
  for (int t = 0; t <= 2000; t += 5) {
    right.add_imu(t * kMs, at_rest());
    wrong.add_imu(t * kMs, at_rest());
  }
  EXPECT_EQ(right.lio().latest().status, lio::LioStatus::Tracking) << right.lio().latest().detail;
  EXPECT_EQ(wrong.lio().latest().status, lio::LioStatus::Initialising);
}

TEST(LivoxLioPipeline, AResetStartsTheScanAssemblyOver) {
  // Points in [50, 90) ms, then a reset, then points in [100, 150) ms: without starting over, the first
  // scan would be handed out (with pre-reset points) when the second's points arrive.
  LivoxLioPipeline p(test_config());
  feed(p, 50, 90);
  p.reset("test");
  feed(p, 100, 150);
  p.add_imu(300 * kMs, at_rest());
  const std::vector<lio::LioPipelineScan> out = p.finish();
  EXPECT_EQ(p.counters().resets, 1u);
  EXPECT_EQ(p.counters().scans_added, 1u);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].result.state.stamp_ns, 200 * kMs);
}

TEST(LivoxLioPipeline, AnImuGapStartsTheScanAssemblyOver) {
  LivoxLioPipeline p(test_config());
  feed(p, 50, 90);
  // The sensors stop for a second (more than reset_after_gap_s) and start again.
  feed(p, 1100, 1150);
  p.add_imu(1300 * kMs, at_rest());
  const std::vector<lio::LioPipelineScan> out = p.finish();
  EXPECT_EQ(p.counters().resets, 1u);
  EXPECT_EQ(p.counters().scans_added, 1u) << "the scan of [0, 100) ms was handed out after the gap";
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].result.state.stamp_ns, 1200 * kMs);
}

TEST(LivoxLioPipeline, RefusesANonPositiveG) {
  LivoxLioPipelineConfig c = test_config();
  c.imu_g_m_s2 = 0;
  EXPECT_THROW(LivoxLioPipeline{c}, std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::livox
