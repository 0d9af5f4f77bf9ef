// ScanAssembler fed the simulator's own Livox packets (what the device emulator sends) and hand-built ones:
// boundaries on multiples of the period, per-point host times, every point in exactly one scan, and the drop
// rules, each counted.
#include <gtest/gtest.h>

#include <set>

#include "common/livox/scan/ScanAssembler.hpp"
#include "sim/livox/AnalyticSources.hpp"
#include "sim/livox/LivoxPacketMaker.hpp"

namespace thermolio::livox {
namespace {

using lio::LidarPoint;
using lio::Scan;

constexpr int64_t kHostOffsetNs = 1'765'000'000'123'456'789;  // host clock = device clock + this (UTC-ish)

struct SimStream {
  sim::SphereSource source;
  sim::LivoxPacketMaker maker;
  explicit SimStream(std::uint8_t data_type, double clock_offset_s = 7.25)
      : source(sim::avia_scan_pattern_config(),
               sim::SphereSourceConfig{
                   .radius_m = 10.0, .second_return_extra_m = 2.5, .no_return_every_n_shots = 50}),
        maker(config(data_type, clock_offset_s), source, nullptr) {}
  static sim::LivoxEmulatorConfig config(std::uint8_t data_type, double clock_offset_s) {
    sim::LivoxEmulatorConfig c;
    c.device_type = livox::DeviceType::kAvia;
    c.data_type = data_type;
    c.clock_offset_s = clock_offset_s;
    return c;
  }
  livox::DataPacket packet(std::uint64_t n) {
    return livox::parse_data_packet(maker.point_packet(n, 0), livox::kAviaPointIntervalNs);
  }
};

std::vector<Scan> run(ScanAssembler& assembler, SimStream& stream, std::uint64_t packets,
                      std::uint64_t first = 0) {
  std::vector<Scan> scans;
  for (std::uint64_t n = first; n < first + packets; ++n) {
    const livox::DataPacket p = stream.packet(n);
    assembler.add_packet(kHostOffsetNs + p.timestamp_ns, p, scans);
  }
  while (auto s = assembler.flush()) scans.push_back(std::move(*s));
  return scans;
}

TEST(ScanAssembler, SimulatorStreamCutsScansOnPeriodBoundariesWithEveryPointOnce) {
  SimStream stream(2);  // extended cartesian, 96 shots a packet, 400 us each
  ScanAssembler assembler(ScanAssemblerConfig{});
  const std::uint64_t packets = 2600;  // 1.04 s: ten full scans and two partial ones
  const auto scans = run(assembler, stream, packets);

  const int64_t period = 100'000'000;
  std::set<int64_t> stamps;
  std::size_t total = 0;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const Scan& scan = scans[s];
    EXPECT_EQ(scan.start_ns % period, 0) << s;
    EXPECT_EQ(scan.end_ns - scan.start_ns, period);
    if (s > 0) {
      EXPECT_EQ(scan.start_ns, scans[s - 1].end_ns);  // consecutive, none skipped
    }
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      const LidarPoint& p = scan.points[i];
      ASSERT_GE(p.stamp_ns, scan.start_ns);
      ASSERT_LT(p.stamp_ns, scan.end_ns);
      if (i > 0) {
        ASSERT_LE(scan.points[i - 1].stamp_ns, p.stamp_ns);
      }
      EXPECT_TRUE(stamps.insert(p.stamp_ns).second) << "duplicate point at " << p.stamp_ns;
    }
    total += scan.points.size();
  }
  // Every shot that hit is in exactly one scan: shots fired - no-return shots (every 50th).
  const std::uint64_t shots = packets * stream.maker.shots_per_packet();
  std::uint64_t hits = 0;
  for (std::uint64_t k = 0; k < shots; ++k) hits += stream.source.truth(k, 0).hit ? 1 : 0;
  EXPECT_EQ(total, hits);
  EXPECT_EQ(assembler.stats().points_kept, hits);
  EXPECT_EQ(assembler.stats().dropped_zero, shots - hits);
  EXPECT_EQ(assembler.stats().dropped_range + assembler.stats().dropped_late +
                assembler.stats().dropped_second_return,
            0u);
  EXPECT_EQ(assembler.stats().scans, scans.size());
  // The stream starts 7.25 s after the device's power-on: host scan boundaries fall mid-packet.
  EXPECT_GE(scans.size(), 11u);
  EXPECT_LE(scans.size(), 12u);

  // Per-point host time is the shot's true device time + the host offset, and the point is the shot's.
  std::size_t checked = 0;
  for (const Scan& scan : scans) {
    for (std::size_t i = 0; i < scan.points.size(); i += 997) {
      const LidarPoint& p = scan.points[i];
      const double t_s = stream.maker.true_time_s(p.stamp_ns - kHostOffsetNs);
      const auto k = static_cast<std::uint64_t>(std::llround(t_s * stream.maker.shot_rate_hz()));
      EXPECT_NEAR(stream.maker.shot_time_s(k), t_s, 2e-9);  // lands on a shot, within ns rounding
      const sim::EmulatedReturn truth = stream.source.truth(k, 0);
      ASSERT_TRUE(truth.hit);
      EXPECT_NEAR(p.position_m.x(), truth.x_m, 6e-4f);  // mm on the wire
      EXPECT_NEAR(p.position_m.y(), truth.y_m, 6e-4f);
      EXPECT_NEAR(p.position_m.z(), truth.z_m, 6e-4f);
      EXPECT_EQ(p.intensity, float(truth.reflectivity));
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
}

TEST(ScanAssembler, Mid70StreamWithLostPacketsKeepsEveryPointThatArrived) {
  // A Mid-70 (a shot every 10 us, its own rosette) losing every 20th packet (5 %): each point of
  // the packets that did arrive is in exactly one scan, at its own time.
  sim::SphereSource source(sim::LivoxScanPatternConfig{});
  sim::LivoxEmulatorConfig c;
  c.device_type = livox::DeviceType::kMid70;
  c.clock_offset_s = 3.3;
  sim::LivoxPacketMaker maker(c, source, nullptr);
  const std::uint64_t per_packet = maker.shots_per_packet();  // 96 for the extended cartesian type
  ScanAssembler assembler(ScanAssemblerConfig{});
  std::vector<Scan> scans;
  std::uint64_t hits = 0;
  for (std::uint64_t n = 0; n < 3125; ++n) {  // 3 s
    if (n % 20 == 7) continue;
    const livox::DataPacket p =
        livox::parse_data_packet(maker.point_packet(n, 0), livox::kMid70PointIntervalNs);
    for (std::uint64_t k = n * per_packet; k < (n + 1) * per_packet; ++k)
      hits += source.truth(k, 0).hit ? 1 : 0;
    assembler.add_packet(kHostOffsetNs + p.timestamp_ns, p, scans);
  }
  while (auto s = assembler.flush()) scans.push_back(std::move(*s));
  std::set<int64_t> stamps;
  for (const Scan& scan : scans)
    for (const LidarPoint& p : scan.points) {
      ASSERT_GE(p.stamp_ns, scan.start_ns);
      ASSERT_LT(p.stamp_ns, scan.end_ns);
      ASSERT_TRUE(stamps.insert(p.stamp_ns).second);
      // Lands on a shot of a packet that was sent.
      const double t_s = maker.true_time_s(p.stamp_ns - kHostOffsetNs);
      const auto k = static_cast<std::uint64_t>(std::llround(t_s * maker.shot_rate_hz()));
      ASSERT_NEAR(maker.shot_time_s(k), t_s, 2e-9);
      ASSERT_NE((k / per_packet) % 20, 7u);
    }
  EXPECT_EQ(stamps.size(), hits);
  EXPECT_EQ(assembler.stats().dropped_late + assembler.stats().dropped_range, 0u);
  EXPECT_GE(scans.size(), 30u);
  EXPECT_LE(scans.size(), 31u);
}

TEST(ScanAssembler, ScansAreHandedOutOnceThePacketAfterTheirEndArrives) {
  SimStream stream(2, 0.0);  // device clock from 0: packet 250 starts exactly at 100 ms
  ScanAssembler assembler(ScanAssemblerConfig{});
  std::vector<Scan> scans;
  for (std::uint64_t n = 0; n < 250; ++n) {
    const livox::DataPacket p = stream.packet(n);
    assembler.add_packet(p.timestamp_ns, p, scans);  // host = device here
  }
  EXPECT_TRUE(scans.empty());  // the first scan's period has not ended at any point so far
  const livox::DataPacket p = stream.packet(250);
  ASSERT_EQ(p.timestamp_ns, 100'000'000);
  assembler.add_packet(p.timestamp_ns, p, scans);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].start_ns, 0);
  EXPECT_EQ(scans[0].end_ns, 100'000'000);
  // Shot 0 is a no-return shot (every 50th): the first point is shot 1's.
  EXPECT_EQ(scans[0].points.front().stamp_ns, stream.maker.device_time_ns(stream.maker.shot_time_s(1)));
  EXPECT_EQ(scans[0].points.size(), 24000u - 24000u / 50u);
}

TEST(ScanAssembler, RangeLimitsAndFirstReturnOnly) {
  {
    SimStream stream(2);
    ScanAssemblerConfig c;
    c.max_range_m = 5;  // the sphere is at 10 m: everything out of range
    ScanAssembler assembler(c);
    EXPECT_TRUE(run(assembler, stream, 300).empty());
    EXPECT_EQ(assembler.stats().points_kept, 0u);
    EXPECT_EQ(assembler.stats().dropped_range + assembler.stats().dropped_zero, assembler.stats().points_in);
    EXPECT_GT(assembler.stats().dropped_range, 0u);
  }
  {
    SimStream stream(2);
    ScanAssemblerConfig c;
    c.min_range_m = 10.5;  // closer than the sphere
    ScanAssembler assembler(c);
    EXPECT_TRUE(run(assembler, stream, 300).empty());
  }
  {
    SimStream stream(4);  // dual extended cartesian: second return 2.5 m behind the first
    ScanAssemblerConfig c;
    c.first_return_only = true;
    ScanAssembler assembler(c);
    const auto scans = run(assembler, stream, 600);
    ASSERT_FALSE(scans.empty());
    for (const Scan& s : scans)
      for (const LidarPoint& p : s.points) ASSERT_NEAR(p.position_m.norm(), 10.0f, 0.01f);
    // No-return shots send two zero points (counted as zero); of the rest, every second point is a second
    // return.
    EXPECT_EQ(assembler.stats().dropped_second_return,
              (assembler.stats().points_in - assembler.stats().dropped_zero) / 2);
  }
  {
    SimStream stream(4);  // both returns kept by default
    ScanAssembler assembler(ScanAssemblerConfig{});
    const auto scans = run(assembler, stream, 600);
    std::size_t far = 0, near = 0;
    for (const Scan& s : scans)
      for (const LidarPoint& p : s.points) (p.position_m.norm() > 11 ? far : near)++;
    EXPECT_EQ(far, near);
    EXPECT_GT(far, 0u);
  }
}

// A hand-built packet: n points at 10 us (Mid-70), all at (5, 0, 0) + i mm in y, device time first_ns.
livox::DataPacket hand_packet(int64_t first_ns, int n = 100) {
  livox::DataPacket p;
  p.header.data_type = 2;
  p.timestamp_ns = first_ns;
  for (int i = 0; i < n; ++i) {
    livox::LidarPoint q;
    q.x_m = 5.0f;
    q.y_m = 0.001f * i;
    q.reflectivity = 10;
    q.timestamp_ns = first_ns + 10'000 * i;
    p.points.push_back(q);
  }
  return p;
}

TEST(ScanAssembler, APacketStraddlingABoundaryIsSplitByPointTime) {
  ScanAssembler assembler(ScanAssemblerConfig{});
  std::vector<Scan> scans;
  const int64_t boundary = 5'000'000'000;  // a multiple of 100 ms
  // Host stamp differs from the device clock by an arbitrary offset: only differences of device stamps count.
  assembler.add_packet(boundary - 500'000, hand_packet(42'000'000), scans);  // 50 points before, 50 after
  EXPECT_TRUE(scans.empty());
  assembler.add_packet(boundary + 500'000, hand_packet(43'000'000), scans);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].end_ns, boundary);
  ASSERT_EQ(scans[0].points.size(), 50u);
  EXPECT_EQ(scans[0].points.back().stamp_ns, boundary - 10'000);
  const auto rest = assembler.flush();
  ASSERT_TRUE(rest.has_value());
  EXPECT_EQ(rest->start_ns, boundary);
  ASSERT_EQ(rest->points.size(), 150u);
  EXPECT_EQ(rest->points.front().stamp_ns, boundary);
  EXPECT_FLOAT_EQ(rest->points.front().position_m.y(), 0.050f);
  EXPECT_FALSE(assembler.flush().has_value());
  EXPECT_EQ(assembler.stats().points_kept, 200u);
}

TEST(ScanAssembler, LateOutOfOrderAndClockStepPackets) {
  ScanAssembler assembler(ScanAssemblerConfig{});
  std::vector<Scan> scans;
  const int64_t t0 = 10'000'000'000;
  assembler.add_packet(t0 + 20'000'000, hand_packet(0), scans);
  assembler.add_packet(t0 + 10'000'000, hand_packet(0),
                       scans);  // out of order, same scan: sorted on hand-out
  assembler.add_packet(t0 + 100'000'000, hand_packet(0), scans);
  ASSERT_EQ(scans.size(), 1u);
  ASSERT_EQ(scans[0].points.size(), 200u);
  for (std::size_t i = 1; i < scans[0].points.size(); ++i)
    EXPECT_LE(scans[0].points[i - 1].stamp_ns, scans[0].points[i].stamp_ns);
  EXPECT_EQ(scans[0].points.front().stamp_ns, t0 + 10'000'000);
  // A packet for the scan already handed out: its points are dropped and counted.
  assembler.add_packet(t0 + 50'000'000, hand_packet(0), scans);
  EXPECT_EQ(assembler.stats().dropped_late, 100u);
  EXPECT_EQ(scans.size(), 1u);
  // The host clock steps back 1 h: what is held is handed out and assembly starts over.
  assembler.add_packet(t0 - 3'600'000'000'000, hand_packet(0), scans);
  EXPECT_EQ(assembler.stats().clock_resets, 1u);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[1].start_ns, t0 + 100'000'000);
  const auto after = assembler.flush();
  ASSERT_TRUE(after.has_value());
  EXPECT_EQ(after->points.size(), 100u);
  EXPECT_EQ(after->start_ns, t0 - 3'600'000'000'000);
  // IMU packets are not points and do not move time.
  livox::DataPacket imu;
  imu.imu = livox::ImuSample{};
  assembler.add_packet(t0 + 10'000'000'000, imu, scans);
  EXPECT_EQ(scans.size(), 2u);
  EXPECT_FALSE(assembler.flush().has_value());
}

TEST(ScanAssembler, NegativeStampsUseFloorBoundaries) {
  ScanAssembler assembler(ScanAssemblerConfig{});
  std::vector<Scan> scans;
  assembler.add_packet(-50'000'000, hand_packet(0, 1), scans);
  const auto s = assembler.flush();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->start_ns, -100'000'000);
  EXPECT_EQ(s->end_ns, 0);
}

TEST(ScanAssemblerConfig, RefusesOutOfRangeValuesByName) {
  auto refused = [](auto edit, const char* key) {
    ScanAssemblerConfig c;
    edit(c);
    try {
      ScanAssembler a(c);
      ADD_FAILURE() << key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused([](ScanAssemblerConfig& c) { c.scan_period_s = 0; }, "scan_period_s");
  refused([](ScanAssemblerConfig& c) { c.min_range_m = -1; }, "min_range_m");
  refused([](ScanAssemblerConfig& c) { c.max_range_m = 0.1; }, "max_range_m");
  refused([](ScanAssemblerConfig& c) { c.max_range_m = NAN; }, "max_range_m");
  refused([](ScanAssemblerConfig& c) { c.backward_jump_reset_s = 0.01; }, "backward_jump_reset_s");
}

}  // namespace
}  // namespace thermolio::livox
