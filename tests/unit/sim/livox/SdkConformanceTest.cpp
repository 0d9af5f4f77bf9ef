// The emulator against the stock Livox SDK's frames (tests/data/livox-sdk, recorded from Livox-SDK 2.3.0's
// sample_cc/lidar): a host on loopback sends the SDK's first session, frame by frame, exactly as the SDK sent
// it (only the handshake is re-encoded, with this test's ports instead of the SDK's 55501/56001, which
// another program may hold). Each answer must be what the SDK waits for: an ack (packet type 1) with the
// request's sequence number, command and the SDK's body size, return code 0; points and IMU then arrive on the
// one data port the handshake named, as the SDK asks. Before this, the emulator dropped the SDK's handshake
// (packet type 1) and the stock SDK never connected.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <thread>

#include "common/livox/Commands.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/net/UdpSocket.hpp"
#include "sim/livox/AnalyticSources.hpp"
#include "sim/livox/LivoxEmulator.hpp"
#include "tests/unit/support/LivoxTranscript.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::sim {
namespace {

using livox::Frame;

std::vector<::thermolio::test::TranscriptDatagram> first_sdk_connection() {
  auto all =
      ::thermolio::test::read_livox_transcript(::thermolio::test::source_path("tests/data/livox-sdk/sdk-2.3.0-sample-cc-avia.transcript"));
  // Up to the second broadcast after the first handshake's session: the device went away there.
  std::vector<::thermolio::test::TranscriptDatagram> out;
  int handshakes = 0;
  for (auto& d : all) {
    if (!d.is_command_frame() || d.from_device()) continue;
    if (livox::frame_is<livox::HandshakeRequest>(d.frame()) && ++handshakes == 2) break;
    out.push_back(std::move(d));
  }
  return out;
}

// The body size of each ack the SDK reads (sdk_core/include/livox_def.h's response structs).
std::size_t sdk_ack_body_bytes(std::uint8_t set, std::uint8_t id) {
  if (set == livox::kGeneralSet && id == livox::general_id::kDeviceInfo) return 5;  // code + firmware version
  if (set == livox::kGeneralSet && id == livox::general_id::kHeartbeat) return 7;   // code, state, feature, msg
  return 1;                                                                          // return code
}

TEST(LivoxEmulatorSdk, AnswersTheStockSdksSessionAsTheSdkExpects) {
  net::UdpSocket broadcasts("127.0.0.1", 0), command("127.0.0.1", 0), data("127.0.0.1", 0);
  LivoxEmulatorConfig config;
  config.device_type = livox::DeviceType::kAvia;
  config.bind_address = "127.0.0.1";
  config.command_port = 0;
  config.broadcast_address = "127.0.0.1";
  config.broadcast_port = broadcasts.port();
  config.broadcast_period_s = 0.05;
  config.startup_s = 0.4;
  SphereSource points(avia_scan_pattern_config());
  StationaryImuSource imu;
  LivoxEmulator device(config, points, &imu);
  device.start();

  std::array<std::byte, 2048> buffer{};
  const auto broadcast = broadcasts.receive(buffer, 2000);
  ASSERT_TRUE(broadcast.has_value());
  const sockaddr_in device_address = broadcast->from;

  std::map<std::string, int> acked;
  bool normal = false;
  for (const auto& d : first_sdk_connection()) {
    Frame request = d.frame();
    std::vector<std::byte> bytes = d.bytes;
    if (livox::frame_is<livox::HandshakeRequest>(request)) {
      auto h = livox::from_frame<livox::HandshakeRequest>(request);
      h.cmd_port = command.port();
      h.data_port = h.imu_port = data.port();  // still one port for both, as the SDK asked
      bytes = livox::encode_message(h, request.seq);
      ASSERT_EQ(livox::decode_frame(bytes).packet_type, livox::PacketType::kAck);  // as the SDK sends it
    }
    if (livox::frame_is<livox::StartStopSamplingRequest>(request) ||
        livox::frame_is<livox::CoordinateSystemRequest>(request)) {
      // The SDK configures and samples only after a heartbeat ack said "normal"; so does this host.
      for (int i = 0; i < 50 && !normal; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const Frame hb = livox::to_frame(livox::HeartbeatRequest{}, static_cast<std::uint16_t>(1000 + i));
        ASSERT_TRUE(command.send_to(device_address, livox::encode_frame(hb)));
        const auto answer = command.receive(buffer, 1000);
        ASSERT_TRUE(answer.has_value());
        normal = livox::from_frame<livox::HeartbeatAck>(livox::decode_frame(livox::ByteSpan(buffer.data(), answer->size)))
                     .work_state == 1;
      }
      ASSERT_TRUE(normal) << "the device never reported a normal work state";
    }
    ASSERT_TRUE(command.send_to(device_address, bytes));
    const auto answer = command.receive(buffer, 1000);
    ASSERT_TRUE(answer.has_value()) << "no answer to " << livox::describe({request.cmd_set, request.cmd_id, request.packet_type});
    const Frame ack = livox::decode_frame(livox::ByteSpan(buffer.data(), answer->size));
    const std::string name = livox::describe({request.cmd_set, request.cmd_id, livox::PacketType::kCommand});
    EXPECT_EQ(ack.packet_type, livox::PacketType::kAck) << name;
    EXPECT_EQ(ack.seq, request.seq) << name;  // the SDK matches acks to requests by sequence number
    EXPECT_EQ(ack.cmd_set, request.cmd_set) << name;
    EXPECT_EQ(ack.cmd_id, request.cmd_id) << name;
    ASSERT_EQ(ack.data.size(), sdk_ack_body_bytes(request.cmd_set, request.cmd_id)) << name;
    EXPECT_EQ(ack.data[0], std::byte{0}) << name << " refused";
    if (livox::frame_is<livox::HeartbeatRequest>(request)) {
      const auto hb = livox::from_frame<livox::HeartbeatAck>(ack);
      if (hb.work_state == 0) {
        EXPECT_LE(hb.ack_msg, 100u);  // progress in %
      }
      normal = normal || hb.work_state == 1;
    }
    if (livox::frame_is<livox::DeviceInfoRequest>(request)) {
      EXPECT_EQ(livox::from_frame<livox::DeviceInfoAck>(ack).firmware_version, config.firmware_version);
    }
    ++acked[name];
  }
  EXPECT_EQ(device.counters().malformed_commands, 0u);
  EXPECT_EQ(device.counters().handshakes, 1u);
  EXPECT_TRUE(device.sampling());
  EXPECT_TRUE(device.imu_push_enabled());
  for (const char* name : {"command 0/1", "command 0/2", "command 0/3", "command 0/4", "command 0/5",
                           "command 1/6", "command 1/8"}) {
    EXPECT_GE(acked[name], 1) << name;
  }

  // Points (type 2) and IMU (type 6) on the one data port.
  int point_packets = 0, imu_packets = 0;
  livox::DataPacket packet;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while ((point_packets < 20 || imu_packets < 5) && std::chrono::steady_clock::now() < until) {
    std::array<std::byte, 2048> datagram{};
    const auto d = data.receive(datagram, 200);
    if (!d) continue;
    livox::parse_data_packet(livox::ByteSpan(datagram.data(), d->size), 4167, packet);
    ++(packet.imu ? imu_packets : point_packets);
  }
  EXPECT_GE(point_packets, 20);
  EXPECT_GE(imu_packets, 5);
  device.stop();
}

TEST(LivoxEmulatorSdk, RefusesToSampleWhileInitialisingAndSaysHowFarItIs) {
  net::UdpSocket broadcasts("127.0.0.1", 0), command("127.0.0.1", 0);
  LivoxEmulatorConfig config;
  config.bind_address = "127.0.0.1";
  config.command_port = 0;
  config.broadcast_address = "127.0.0.1";
  config.broadcast_port = broadcasts.port();
  config.broadcast_period_s = 0.05;
  config.startup_s = 1.0;
  SphereSource points(avia_scan_pattern_config());
  LivoxEmulator device(config, points);
  device.start();
  std::array<std::byte, 2048> buffer{};
  const auto broadcast = broadcasts.receive(buffer, 2000);
  ASSERT_TRUE(broadcast.has_value());
  auto ask = [&](const livox::Bytes& bytes) {
    EXPECT_TRUE(command.send_to(broadcast->from, bytes));
    const auto answer = command.receive(buffer, 1000);
    EXPECT_TRUE(answer.has_value());
    return livox::decode_frame(livox::ByteSpan(buffer.data(), answer ? answer->size : 0));
  };
  livox::HandshakeRequest h{{127, 0, 0, 1}, 40001, command.port(), 40001};
  ASSERT_EQ(livox::from_frame<livox::HandshakeAck>(ask(livox::encode_message(h, 1))).return_code, 0);
  const auto early = livox::from_frame<livox::HeartbeatAck>(ask(livox::encode_message(livox::HeartbeatRequest{}, 2)));
  EXPECT_EQ(early.work_state, 0);
  EXPECT_LT(early.ack_msg, 100u);
  EXPECT_EQ(livox::from_frame<livox::StartStopSamplingAck>(
                ask(livox::encode_message(livox::StartStopSamplingRequest{true}, 3)))
                .return_code,
            1);
  EXPECT_FALSE(device.sampling());
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const auto later = livox::from_frame<livox::HeartbeatAck>(ask(livox::encode_message(livox::HeartbeatRequest{}, 4)));
  EXPECT_EQ(later.work_state, 1);
  EXPECT_GT(later.work_state, early.work_state);
  EXPECT_EQ(livox::from_frame<livox::StartStopSamplingAck>(
                ask(livox::encode_message(livox::StartStopSamplingRequest{true}, 5)))
                .return_code,
            0);
  EXPECT_TRUE(device.sampling());
  EXPECT_EQ(device.counters().refused_while_initialising, 1u);
  device.stop();
}

}  // namespace
}  // namespace thermolio::sim
