// Discovery, handshake, heartbeat timeout and recovery, emulator <-> driver (and a raw client) over UDP.
#include <gtest/gtest.h>

#include <array>

#include "common/livox/Commands.hpp"
#include "common/net/UdpSocket.hpp"
#include "tests/unit/daemon/drivers/lidar/LinkTestSupport.hpp"

namespace thermolio::test {
namespace {

using livox::DeviceType;

TEST(LivoxLinkDiscovery, AviaIsFoundHandshakenAndStreamsPointsAndImu) {
  Link link(DeviceType::kAvia);
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0))
      << link.lidar().detail;
  ASSERT_TRUE(wait_until([&] { return link.imu_status().state == thermolio_msg_SENSOR_STREAMING; }, 2.0))
      << link.imu_status().detail;

  const auto device = link.driver->device();
  ASSERT_TRUE(device.has_value());
  EXPECT_EQ(device->broadcast_code, link.emulator_config.broadcast_code);
  EXPECT_EQ(device->model, "avia");
  EXPECT_EQ(device->ip, "127.0.0.1");
  EXPECT_EQ(device->device_type, static_cast<std::uint8_t>(DeviceType::kAvia));

  // The emulator holds exactly the ports the driver bound and announced.
  const auto host = link.emulator->connected_host();
  ASSERT_TRUE(host.has_value());
  const auto ports = link.driver->ports();
  EXPECT_EQ(host->host_ip, "127.0.0.1");
  EXPECT_EQ(host->data_port, ports.data);
  EXPECT_EQ(host->cmd_port, ports.cmd);
  EXPECT_EQ(host->imu_port, ports.imu);
  EXPECT_TRUE(link.emulator->sampling());
  EXPECT_TRUE(link.emulator->imu_push_enabled());
  EXPECT_EQ(link.emulator->counters().handshakes, 1u);
  EXPECT_GT(link.recorder.point_count(), 0u);
  EXPECT_GT(link.recorder.imu_count(), 0u);
  EXPECT_EQ(link.lidar().malformed, 0u);
  EXPECT_EQ(link.lidar().reconnects, 0u);
}

TEST(LivoxLinkDiscovery, Mid70HasNoImuEntryToSearchFor) {
  Link link(DeviceType::kMid70);
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0))
      << link.lidar().detail;
  const auto imu = link.imu_status();
  EXPECT_EQ(imu.state, thermolio_msg_SENSOR_NOT_CONFIGURED);
  EXPECT_NE(imu.detail.find("mid70 has no IMU"), std::string::npos) << imu.detail;
  EXPECT_FALSE(link.emulator->imu_push_enabled());
  EXPECT_EQ(link.driver->device()->model, "mid70");
}

TEST(LivoxLinkDiscovery, DriverWaitsForTheSelectedBroadcastCode) {
  // A selector naming another serial: the emulator is heard but never taken.
  Link link(DeviceType::kAvia, {}, [](drivers::LivoxDriverConfig& c) { c.devices = {{"0TFDFCE00502151", ""}}; });
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_GT(link.emulator->counters().broadcasts_sent, 3u);
  EXPECT_EQ(link.lidar().state, thermolio_msg_SENSOR_SEARCHING) << link.lidar().detail;
  EXPECT_FALSE(link.emulator->connected_host().has_value());
  EXPECT_FALSE(link.driver->device().has_value());
}

TEST(LivoxLinkDiscovery, SelectorByIpAndCodeTakesTheDevice) {
  Link link(DeviceType::kAvia, {},
            [](drivers::LivoxDriverConfig& c) { c.devices = {{"1PQDH7600100321", "127.0.0.1"}}; });
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0))
      << link.lidar().detail;
}

// A host as plain sockets: hear the broadcast, handshake, then heartbeat or fall silent.
struct RawHost {
  net::UdpSocket broadcast_listener{"127.0.0.1", 0};
  net::UdpSocket command{"127.0.0.1", 0};
  std::array<std::byte, 2048> buffer{};

  std::optional<sockaddr_in> next_broadcast(int timeout_ms) {
    const auto d = broadcast_listener.receive(buffer, timeout_ms);
    if (!d) return std::nullopt;
    const auto frame = livox::decode_frame(livox::ByteSpan(buffer.data(), d->size));
    EXPECT_TRUE(livox::frame_is<livox::BroadcastMessage>(frame));
    return d->from;
  }
  std::optional<livox::Frame> next_ack(int timeout_ms) {
    const auto d = command.receive(buffer, timeout_ms);
    if (!d) return std::nullopt;
    return livox::decode_frame(livox::ByteSpan(buffer.data(), d->size));
  }
};

TEST(LivoxLinkHeartbeat, EmulatorDropsASilentHostAfterTheTimeoutAndBroadcastsAgain) {
  RawHost host;
  sim::SphereSource points(sim::LivoxScanPatternConfig{});
  auto config = fast_emulator_config(DeviceType::kMid70, host.broadcast_listener.port());
  config.heartbeat_timeout_s = 0.3;
  config.startup_s = 0;  // ready at once: this is about the timeout (the start-up has its own test)
  sim::LivoxEmulator device(config, points);
  device.start();

  const auto device_address = host.next_broadcast(2000);
  ASSERT_TRUE(device_address.has_value());
  EXPECT_EQ(ntohs(device_address->sin_port), device.command_port());  // broadcasts leave the command port

  livox::HandshakeRequest handshake;
  handshake.host_ip = {127, 0, 0, 1};
  handshake.data_port = 40001;  // nobody listens there: data is not the point here
  handshake.cmd_port = host.command.port();
  handshake.imu_port = 40002;
  ASSERT_TRUE(host.command.send_to(*device_address, livox::encode_message(handshake, 77)));
  const auto ack = host.next_ack(2000);
  ASSERT_TRUE(ack.has_value());
  EXPECT_EQ(ack->seq, 77);
  EXPECT_EQ(livox::from_frame<livox::HandshakeAck>(*ack).return_code, 0);
  const auto connected_at = std::chrono::steady_clock::now();
  ASSERT_TRUE(device.connected_host().has_value());

  // Heartbeats every 0.1 s for 0.8 s (well past the 0.3 s timeout): the host is kept, each heartbeat acked.
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(host.command.send_to(*device_address, livox::encode_message(livox::HeartbeatRequest{}, 100 + i)));
    const auto hb = host.next_ack(1000);
    ASSERT_TRUE(hb.has_value());
    const auto hb_ack = livox::from_frame<livox::HeartbeatAck>(*hb);
    EXPECT_EQ(hb->seq, 100 + i);
    EXPECT_EQ(hb_ack.work_state, 1);  // normal
    EXPECT_EQ(hb_ack.ack_msg, 0u);    // status code: all normal
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(device.connected_host().has_value());
  while (host.next_broadcast(0)) {}  // forget broadcasts sent before the handshake

  // Silence: dropped no earlier than the timeout, then broadcasting again.
  const auto silent_from = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_until([&] { return !device.connected_host().has_value(); }, 3.0));
  const double silent_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - silent_from).count();
  EXPECT_GE(silent_s, 0.3 - 0.11);  // the last heartbeat was sent up to ~0.1 s before silent_from
  EXPECT_EQ(device.counters().hosts_dropped_by_timeout, 1u);
  EXPECT_FALSE(device.sampling());
  EXPECT_TRUE(host.next_broadcast(2000).has_value());
  (void)connected_at;

  // A heartbeat from a host the device no longer knows goes unanswered (that is how a host notices).
  ASSERT_TRUE(host.command.send_to(*device_address, livox::encode_message(livox::HeartbeatRequest{}, 200)));
  EXPECT_FALSE(host.next_ack(300).has_value());
  EXPECT_GE(device.counters().commands_ignored, 1u);
}

TEST(LivoxLinkHeartbeat, DriverWithoutHeartbeatIsDroppedByTheDeviceAndReconnects) {
  Link link(
      DeviceType::kMid70,
      [](sim::LivoxEmulatorConfig& c) {
        c.heartbeat_timeout_s = 0.3;
        c.startup_s = 0;  // without heartbeats the driver cannot wait for "normal": it samples at once
      },
      [](drivers::LivoxDriverConfig& c) {
        c.heartbeat_period_s = 0;  // never: the device must drop us
        c.reconnect_after_s = 0.3;
      });
  ASSERT_TRUE(wait_until([&] { return link.lidar().reconnects >= 1; }, 5.0)) << link.lidar().detail;
  EXPECT_GE(link.emulator->counters().hosts_dropped_by_timeout, 1u);
  EXPECT_GE(link.emulator->counters().handshakes, 2u);
}

TEST(LivoxLinkRecovery, EmulatorStoppedAndRestartedGivesLostThenStreamingWithTheGapCounted) {
  Link link(DeviceType::kAvia);
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0))
      << link.lidar().detail;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const double packet_rate_hz = link.emulator->shot_rate_hz() / 96.0;

  const auto stopped_at = std::chrono::steady_clock::now();
  link.emulator->stop();
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_LOST); }, 3.0)) << link.lidar().detail;
  const auto lost = link.lidar();
  EXPECT_NE(lost.detail.find("link lost"), std::string::npos) << lost.detail;
  EXPECT_EQ(lost.reconnects, 0u);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(link.lidar().received, lost.received);  // nothing arrives while the device is gone

  const auto restarted_at = std::chrono::steady_clock::now();
  link.emulator->start();
  ASSERT_TRUE(wait_until([&] { return link.lidar().reconnects == 1 && link.lidar_in(thermolio_msg_SENSOR_STREAMING); },
                         5.0))
      << link.lidar().detail;
  const auto resumed_at = std::chrono::steady_clock::now();
  const auto after = link.lidar();
  EXPECT_GT(after.received, lost.received);
  // The IMU's state follows its own next packet (200 Hz), which a loaded machine may deliver a little after
  // the LiDAR's.
  EXPECT_TRUE(wait_until([&] { return link.imu_status().state == thermolio_msg_SENSOR_STREAMING; }, 2.0))
      << "IMU state " << link.imu_status().state;

  // The device clock ran on through the outage, so the stamps show the gap: dropped covers at least the
  // time the emulator was stopped and at most the time until streaming resumed (both at the packet rate).
  const double down_s = std::chrono::duration<double>(restarted_at - stopped_at).count();
  const double gap_max_s = std::chrono::duration<double>(resumed_at - stopped_at).count();
  EXPECT_GE(static_cast<double>(after.dropped), 0.95 * down_s * packet_rate_hz);
  EXPECT_LE(static_cast<double>(after.dropped), 1.05 * gap_max_s * packet_rate_hz + 10);
  EXPECT_EQ(link.emulator->counters().handshakes, 2u);  // once per emulator run
}

TEST(LivoxLinkRecovery, ConnectedButSilentDataIsStalledNotLost) {
  // Two packets per second, heartbeats acked: gaps longer than the stall timeout, shorter than the link limit.
  Link link(
      DeviceType::kMid70, [](sim::LivoxEmulatorConfig& c) { c.shot_rate_hz = 192.0; },
      [](drivers::LivoxDriverConfig& c) {
        c.stall_timeout_s = 0.2;
        c.reconnect_after_s = 3.0;
      });
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0)) << link.lidar().detail;
  EXPECT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STALLED); }, 1.5)) << link.lidar().detail;
  EXPECT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 1.5)) << link.lidar().detail;
  EXPECT_EQ(link.lidar().reconnects, 0u);
}

TEST(LivoxLinkRecovery, StopDisconnectsSoTheDeviceIsFreeAtOnce) {
  Link link(DeviceType::kMid70);
  ASSERT_TRUE(wait_until([&] { return link.lidar_in(thermolio_msg_SENSOR_STREAMING); }, 5.0));
  link.driver->stop();
  // Disconnect, not the 0.5 s heartbeat timeout: the device broadcasts again well before that.
  EXPECT_TRUE(wait_until([&] { return !link.emulator->connected_host().has_value(); }, 0.3));
  EXPECT_EQ(link.emulator->counters().hosts_dropped_by_timeout, 0u);
  EXPECT_EQ(link.lidar().state, thermolio_msg_SENSOR_NOT_CONFIGURED);
}

}  // namespace
}  // namespace thermolio::test
