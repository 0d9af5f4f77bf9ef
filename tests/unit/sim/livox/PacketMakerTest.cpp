// The emulator's packets without sockets: timing, the device clock model, determinism, every data type.
#include <gtest/gtest.h>

#include "sim/livox/AnalyticSources.hpp"
#include "sim/livox/LivoxPacketMaker.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::sim {
namespace {

LivoxEmulatorConfig avia(std::uint8_t data_type = 2) {
  LivoxEmulatorConfig c;
  c.device_type = livox::DeviceType::kAvia;
  c.data_type = data_type;
  c.clock_offset_s = 123.456;
  c.clock_drift_ppm = 40.0;
  return c;
}

TEST(LivoxPacketMaker, DeviceClockIsTrueTimeWithDriftAndOffset) {
  SphereSource source(avia_scan_pattern_config());
  LivoxPacketMaker maker(avia(), source, nullptr);
  EXPECT_EQ(maker.device_time_ns(0.0), 123'456'000'000);
  // 10 s of true time read 10 s + 400 us on a +40 ppm clock.
  EXPECT_EQ(maker.device_time_ns(10.0) - maker.device_time_ns(0.0), 10'000'400'000);
  EXPECT_NEAR(maker.true_time_s(maker.device_time_ns(3.25)), 3.25, 1e-9);
}

TEST(LivoxPacketMaker, PacketTimingFollowsTheShotRate) {
  SphereSource source(avia_scan_pattern_config());
  LivoxEmulatorConfig c = avia();
  c.clock_offset_s = 0;
  c.clock_drift_ppm = 0;
  LivoxPacketMaker maker(c, source, nullptr);
  EXPECT_EQ(maker.shots_per_packet(), 96u);
  EXPECT_DOUBLE_EQ(maker.packet_first_shot_time_s(1), 96 / 240'000.0);  // 400 us per packet
  EXPECT_DOUBLE_EQ(maker.packet_ready_time_s(0), 95 / 240'000.0);
  EXPECT_EQ(maker.first_packet_at_or_after(0.0), 0u);
  EXPECT_EQ(maker.first_packet_at_or_after(1e-6), 1u);
  EXPECT_EQ(maker.first_packet_at_or_after(0.0004), 1u);
  const livox::DataPacket p = livox::parse_data_packet(maker.point_packet(2500, 0), livox::kAviaPointIntervalNs);
  EXPECT_EQ(p.timestamp_ns, 1'000'000'000);  // packet 2500 starts at 1 s
  EXPECT_EQ(p.header.timestamp_type, 0);
}

TEST(LivoxPacketMaker, SameConfigAndSourcesGiveTheSameBytes) {
  SphereSource a(avia_scan_pattern_config()), b(avia_scan_pattern_config());
  StationaryImuSource imu_a, imu_b;  // same default seed
  LivoxPacketMaker ma(avia(), a, &imu_a), mb(avia(), b, &imu_b);
  for (std::uint64_t n : {0ull, 1ull, 777ull, 123456ull}) EXPECT_EQ(ma.point_packet(n, 0), mb.point_packet(n, 0));
  for (std::uint64_t m = 0; m < 50; ++m) EXPECT_EQ(ma.imu_packet(m, 0), mb.imu_packet(m, 0));
  StationaryImuSource imu_c(ImuNoiseModelConfig{.seed = 2});
  LivoxPacketMaker mc(avia(), a, &imu_c);
  EXPECT_NE(mc.imu_packet(0, 0), mb.imu_packet(50, 0));  // another seed, other noise
}

TEST(LivoxPacketMaker, EveryPointTypeHasItsWireSizeAndDecodesToTheSource) {
  for (std::uint8_t type = 0; type <= 5; ++type) {
    SphereSource source(avia_scan_pattern_config());
    LivoxPacketMaker maker(avia(type), source, nullptr);
    const livox::Bytes bytes = maker.point_packet(10, 0);
    const auto layout = *livox::layout_of(type);
    EXPECT_EQ(bytes.size(), layout.packet_bytes()) << "type " << int(type);
    const livox::DataPacket p = livox::parse_data_packet(bytes, livox::kAviaPointIntervalNs);
    ASSERT_EQ(p.points.size(), layout.firings * layout.returns);
    const std::uint64_t shot0 = 10 * layout.firings;
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const EmulatedReturn t = source.truth(shot0 + i / layout.returns, i % layout.returns);
      const double tol = (type % 2 == 1) ? 0.002 : 0.0006;
      EXPECT_NEAR(p.points[i].x_m, t.hit ? t.x_m : 0.f, tol) << "type " << int(type) << " point " << i;
      EXPECT_NEAR(p.points[i].z_m, t.hit ? t.z_m : 0.f, tol) << "type " << int(type) << " point " << i;
    }
  }
}

TEST(LivoxPacketMaker, ImuPacketCarriesTheSourceSample) {
  SphereSource source(avia_scan_pattern_config());
  StationaryImuSource imu(ImuNoiseModelConfig{}, /*noise_free=*/true);
  LivoxPacketMaker maker(avia(), source, &imu);
  const livox::DataPacket p = livox::parse_data_packet(maker.imu_packet(200, 0), 0);
  ASSERT_TRUE(p.imu.has_value());
  EXPECT_FLOAT_EQ(p.imu->acc_z_g, 1.0f);
  EXPECT_FLOAT_EQ(p.imu->gyro_x_rad_s, 0.0f);
  EXPECT_EQ(p.timestamp_ns, maker.device_time_ns(1.0));  // IMU sample 200 at 200 Hz: t = 1 s
  LivoxPacketMaker no_imu(avia(), source, nullptr);
  EXPECT_THROW(no_imu.imu_packet(0, 0), std::logic_error);
}

TEST(LivoxEmulatorConfig, RefusesOutOfRangeFieldsByName) {
  SphereSource source(avia_scan_pattern_config());
  auto refused = [&](auto edit, const char* field) {
    LivoxEmulatorConfig c;
    edit(c);
    test::expect_throw_naming([&] { LivoxPacketMaker maker(c, source, nullptr); }, field);
  };
  refused([](LivoxEmulatorConfig& c) { c.data_type = 6; }, "data_type");
  refused([](LivoxEmulatorConfig& c) { c.broadcast_code = "0123456789abcdef"; }, "broadcast_code");
  refused([](LivoxEmulatorConfig& c) { c.device_type = livox::DeviceType::kHub; }, "device_type");
  refused([](LivoxEmulatorConfig& c) { c.clock_offset_s = -1; }, "clock_offset_s");
  refused([](LivoxEmulatorConfig& c) { c.heartbeat_timeout_s = 0; }, "heartbeat_timeout_s");
  refused([](LivoxEmulatorConfig& c) { c.packets_per_wake = 0; }, "LivoxEmulatorConfig.packets_per_wake");
  refused([](LivoxEmulatorConfig& c) { c.device_type = livox::DeviceType::kTele; },
          "one of: mid70, avia, horizon");
}

}  // namespace
}  // namespace thermolio::sim
