// What the driver delivers is what the emulator sent: byte for byte, every data type, with loss accounted
// for, and hostile datagrams counted and kept out of the stream.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "common/livox/Commands.hpp"
#include "common/net/UdpSocket.hpp"
#include "tests/unit/daemon/drivers/lidar/LinkTestSupport.hpp"

namespace thermolio::test {
namespace {

using livox::DeviceType;

std::int64_t stamp_of(const livox::Bytes& packet) {
  return static_cast<std::int64_t>(livox::load_u64_le(packet.data() + 10));
}

// Every received packet equals the sent packet with its stamp; sent packets between the first and the
// last received one were either received or counted as dropped.
void expect_stream_identical(const std::vector<livox::Bytes>& sent, const std::vector<ReceivedPoints>& received,
                             std::uint64_t dropped) {
  ASSERT_FALSE(received.empty());
  std::map<std::int64_t, std::size_t> sent_by_stamp;
  for (std::size_t i = 0; i < sent.size(); ++i) sent_by_stamp[stamp_of(sent[i])] = i;
  std::size_t first = sent.size(), last = 0;
  for (const auto& r : received) {
    const auto it = sent_by_stamp.find(r.device_ns);
    ASSERT_NE(it, sent_by_stamp.end()) << "received a packet the emulator never sent, stamp " << r.device_ns;
    const livox::Bytes& s = sent[it->second];
    ASSERT_EQ(r.bytes.size(), s.size());
    ASSERT_EQ(0, std::memcmp(r.bytes.data(), s.data(), s.size())) << "packet " << it->second << " differs";
    first = std::min(first, it->second);
    last = std::max(last, it->second);
  }
  EXPECT_EQ(received.size() + dropped, last - first + 1);
  EXPECT_GE(received.size(), (last - first + 1) * 9 / 10) << "more than 10% lost on loopback";
}

TEST(LivoxLinkStream, PointAndImuStreamsAreWhatTheEmulatorSent) {
  Link link(DeviceType::kAvia, [](sim::LivoxEmulatorConfig& c) { c.record_sent = true; });
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0))
      << link.lidar().detail;
  ASSERT_TRUE(wait_until([&] { return link.recorder.point_count() > 1500 && link.recorder.imu_count() > 100; }, 5.0));
  link.emulator->stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let the last datagrams in

  const auto received = link.recorder.points();
  const auto lidar = link.lidar();
  EXPECT_EQ(lidar.received, received.size());
  EXPECT_EQ(lidar.malformed, 0u);
  expect_stream_identical(link.emulator->sent_point_packets(), received, lidar.dropped);

  // IMU: each received sample is the sent one with the same stamp.
  const auto sent_imu = link.emulator->sent_imu_packets();
  std::map<std::int64_t, livox::ImuSample> sent_by_stamp;
  for (const auto& b : sent_imu) sent_by_stamp[stamp_of(b)] = *livox::parse_data_packet(b, 0).imu;
  const auto imu = link.recorder.imu();
  ASSERT_GT(imu.size(), 100u);
  for (const auto& r : imu) {
    const auto it = sent_by_stamp.find(r.device_ns);
    ASSERT_NE(it, sent_by_stamp.end());
    EXPECT_EQ(r.sample, it->second);
    EXPECT_NEAR(r.sample.acc_z_g, 1.0, 0.05);  // standing still: 1 g up, plus noise and bias
  }
  std::map<std::int64_t, std::size_t> imu_index;
  for (std::size_t i = 0; i < sent_imu.size(); ++i) imu_index[stamp_of(sent_imu[i])] = i;
  const std::size_t imu_span = imu_index.at(imu.back().device_ns) - imu_index.at(imu.front().device_ns) + 1;
  EXPECT_EQ(imu.size() + link.imu_status().dropped, imu_span);

  // And the points are the analytic sphere: every coordinate within the 1 mm wire resolution.
  const auto& packet = received[received.size() / 2];
  const std::uint64_t shot0 = first_shot_of(link.emulator_config, link.points, packet.device_ns);
  ASSERT_EQ(packet.points.size(), 96u);
  for (std::size_t i = 0; i < 96; ++i) {
    const sim::EmulatedReturn truth = link.points.truth(shot0 + i, 0);
    EXPECT_NEAR(packet.points[i].x_m, truth.x_m, 0.0006);
    EXPECT_NEAR(packet.points[i].y_m, truth.y_m, 0.0006);
    EXPECT_NEAR(packet.points[i].z_m, truth.z_m, 0.0006);
    EXPECT_EQ(packet.points[i].reflectivity, truth.reflectivity);
    EXPECT_EQ(packet.points[i].timestamp_ns, packet.device_ns + std::llround(i * livox::kAviaPointIntervalNs));
  }
}

TEST(LivoxLinkStream, LiveEmulatorSendsExactlyThePacketMakersBytes) {
  // The simulator's as-fast-as-possible mode calls LivoxPacketMaker directly; the live mode must agree.
  Link link(DeviceType::kMid70, [](sim::LivoxEmulatorConfig& c) { c.record_sent = true; });
  ASSERT_TRUE(wait_until([&] { return link.recorder.point_count() > 200; }, 5.0)) << link.lidar().detail;
  link.emulator->stop();
  sim::SphereSource source(sim::LivoxScanPatternConfig{});
  sim::LivoxPacketMaker maker(link.emulator_config, source, nullptr);
  const auto sent = link.emulator->sent_point_packets();
  ASSERT_GT(sent.size(), 200u);
  for (const auto& packet : sent) {
    const std::uint64_t n = first_shot_of(link.emulator_config, source, stamp_of(packet)) / maker.shots_per_packet();
    ASSERT_EQ(maker.point_packet(n, 0), packet);
  }
}

// ---- every point data type, end to end ----

class LivoxLinkDataType : public ::testing::TestWithParam<int> {};

TEST_P(LivoxLinkDataType, RoundTripsTheSphere) {
  const auto type = static_cast<std::uint8_t>(GetParam());
  sim::SphereSourceConfig sphere;
  sphere.radius_m = 10.0;
  Link link(
      DeviceType::kMid70, [&](sim::LivoxEmulatorConfig& c) { c.data_type = type; },
      [&](drivers::LivoxDriverConfig& c) { c.expected_data_type = type; }, sphere);
  ASSERT_TRUE(wait_until([&] { return link.recorder.point_count() > 50; }, 5.0)) << link.lidar().detail;
  const auto received = link.recorder.points();
  const auto layout = *livox::layout_of(type);
  const bool spherical = type == 1 || type == 3 || type == 5;
  // Spherical: depth to 1 mm and angles to 0.005 deg (0.9 mm at 10 m): 2 mm; cartesian: 0.5 mm per axis.
  const double tolerance_m = spherical ? 0.002 : 0.0006;
  std::size_t checked = 0, empty = 0;
  for (std::size_t k = 0; k < received.size(); k += 7) {
    const auto& packet = received[k];
    ASSERT_EQ(packet.data_type, type);
    ASSERT_EQ(packet.points.size(), layout.firings * layout.returns);
    const std::uint64_t shot0 = first_shot_of(link.emulator_config, link.points, packet.device_ns);
    for (std::size_t i = 0; i < packet.points.size(); ++i) {
      const std::size_t shot = i / layout.returns, ret = i % layout.returns;
      const sim::EmulatedReturn truth = link.points.truth(shot0 + shot, ret);
      const livox::LidarPoint& p = packet.points[i];
      EXPECT_EQ(p.return_index, ret);
      EXPECT_EQ(p.timestamp_ns, packet.device_ns + static_cast<std::int64_t>(shot) * 10'000);
      if (!truth.hit) {
        EXPECT_NEAR(std::hypot(p.x_m, p.y_m, p.z_m), 0.0, 1e-6);  // no return: a zero point
        ++empty;
        continue;
      }
      EXPECT_NEAR(p.x_m, truth.x_m, tolerance_m);
      EXPECT_NEAR(p.y_m, truth.y_m, tolerance_m);
      EXPECT_NEAR(p.z_m, truth.z_m, tolerance_m);
      EXPECT_NEAR(std::hypot(p.x_m, p.y_m, p.z_m), 10.0 + 2.5 * ret, spherical ? 0.001 : 0.001);
      EXPECT_EQ(p.reflectivity, truth.reflectivity);
      ++checked;
    }
  }
  EXPECT_GT(checked, 500u);
  EXPECT_GT(empty, 0u);  // every 50th shot has no return
  EXPECT_EQ(link.lidar().malformed, 0u);
}

INSTANTIATE_TEST_SUITE_P(AllPointTypes, LivoxLinkDataType, ::testing::Values(0, 1, 2, 3, 4, 5));

TEST(LivoxLinkStream, UnexpectedDataTypeIsCountedAsMalformed) {
  Link link(
      DeviceType::kMid70, [](sim::LivoxEmulatorConfig& c) { c.data_type = 0; },
      [](drivers::LivoxDriverConfig& c) { c.expected_data_type = 2; });
  ASSERT_TRUE(wait_until([&] { return link.lidar().malformed > 20; }, 5.0)) << link.lidar().detail;
  EXPECT_EQ(link.recorder.point_count(), 0u);
  EXPECT_NE(link.lidar().detail.find("device sends data type 0 (cartesian), the config expects 2"), std::string::npos)
      << link.lidar().detail;
}

// ---- hostile input ----

TEST(LivoxLinkStream, MalformedDatagramsAreCountedAndDoNotDisturbTheStream) {
  Link link(DeviceType::kMid70, [](sim::LivoxEmulatorConfig& c) { c.record_sent = true; });
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0))
      << link.lidar().detail;
  const auto ports = link.driver->ports();
  net::UdpSocket attacker("127.0.0.1", 0);
  const sockaddr_in data_port = net::ipv4_address("127.0.0.1", ports.data);
  const sockaddr_in cmd_port = net::ipv4_address("127.0.0.1", ports.cmd);
  const sockaddr_in broadcast_port = net::ipv4_address("127.0.0.1", ports.broadcast);

  // A valid type-2 packet to start from.
  livox::DataPacketHeader h;
  h.data_type = 2;
  h.timestamp_raw = 5;
  const livox::Bytes good = livox::encode_data_packet(h, std::vector<livox::CartesianSample>(96));
  std::vector<livox::Bytes> junk;
  junk.push_back({});                                                     // empty datagram
  junk.push_back(livox::Bytes(good.begin(), good.begin() + 17));          // shorter than a header
  junk.push_back(livox::Bytes(good.begin(), good.end() - 1));             // one byte short
  livox::Bytes longer = good;
  longer.push_back(std::byte{0});
  junk.push_back(longer);                                                 // one byte long
  livox::Bytes unknown = good;
  unknown[9] = std::byte{9};
  junk.push_back(unknown);                                                // unknown data type
  livox::Bytes hostile_time = good;
  for (int i = 10; i < 18; ++i) hostile_time[i] = std::byte{0xFF};
  junk.push_back(hostile_time);                                           // stamp beyond int64
  junk.push_back(livox::Bytes(70000 / 100, std::byte{0xAA}));             // command-looking garbage
  std::mt19937 rng(3);
  for (int i = 0; i < 43; ++i) {
    livox::Bytes random(rng() % 1500);
    for (auto& b : random) b = static_cast<std::byte>(rng());
    if (random.size() > 9) random[9] = std::byte{200};  // never a valid type by chance
    junk.push_back(random);
  }
  ASSERT_EQ(junk.size(), 50u);
  for (const auto& j : junk) {
    ASSERT_TRUE(attacker.send_to(data_port, j));
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  // Garbage at the command and broadcast ports too (a corrupted ack, a foreign protocol).
  livox::Bytes bad_ack = livox::encode_message(livox::HeartbeatAck{0, 1, 0, 0}, 1);
  bad_ack.back() ^= std::byte{1};  // CRC-32 wrong
  ASSERT_TRUE(attacker.send_to(cmd_port, bad_ack));
  ASSERT_TRUE(attacker.send_to(broadcast_port, livox::Bytes(20, std::byte{1})));

  ASSERT_TRUE(wait_until([&] { return link.lidar().malformed == 52; }, 2.0)) << link.lidar().malformed;
  const std::size_t before = link.recorder.point_count();
  ASSERT_TRUE(wait_until([&] { return link.recorder.point_count() > before + 100; }, 3.0));
  EXPECT_EQ(link.lidar().state, thermolio_msg_SENSOR_STREAMING);
  link.emulator->stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(link.lidar().malformed, 52u);
  expect_stream_identical(link.emulator->sent_point_packets(), link.recorder.points(), link.lidar().dropped);
}

TEST(LivoxLinkStream, DeviceStatusBitsReachTheHealthDetail) {
  Link link(DeviceType::kAvia);
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0));
  livox::LidarStatus warm;
  warm.temperature = 1;
  warm.dirty_blocked = 1;
  link.emulator->set_status_code(livox::encode_lidar_status(warm));
  ASSERT_TRUE(wait_until([&] { return link.lidar().detail.find("temperature high or low") != std::string::npos; }, 2.0))
      << link.lidar().detail;
  EXPECT_NE(link.lidar().detail.find("window dirty or blocked"), std::string::npos);
  EXPECT_EQ(link.lidar().state, thermolio_msg_SENSOR_STREAMING);  // a warning, not an error

  livox::LidarStatus broken;
  broken.motor = 2;
  link.emulator->set_status_code(livox::encode_lidar_status(broken));
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_ERROR); }, 2.0)) << link.lidar().detail;
  EXPECT_NE(link.lidar().detail.find("motor error"), std::string::npos);

  link.emulator->set_status_code(0);
  EXPECT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 2.0)) << link.lidar().detail;
}

}  // namespace
}  // namespace thermolio::test
