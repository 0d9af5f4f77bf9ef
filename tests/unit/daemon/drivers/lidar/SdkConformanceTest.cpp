// Our driver against the stock Livox SDK's session (tests/data/livox-sdk, recorded from Livox-SDK 2.3.0): a
// scripted device on loopback broadcasts the recorded broadcast bytes and answers each of the driver's
// frames with the recorded answer to the same command (its sequence number set to the driver's, as a device
// does), the heartbeat acks in the recorded order (initialising 6 %, 88 %, then normal). The driver must send
// what the SDK sends, byte for byte but for sequence numbers and its own ports: the handshake as packet type
// 1 with one port for points and IMU, start sampling only after an ack said "normal", the IMU push request;
// and it must take the recorded point and IMU packets on its data port.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include "common/livox/Commands.hpp"
#include "common/net/UdpSocket.hpp"
#include "daemon/drivers/lidar/LivoxDriver.hpp"
#include "tests/unit/daemon/drivers/lidar/LinkTestSupport.hpp"
#include "tests/unit/support/LivoxTranscript.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::drivers {
namespace {

using livox::Frame;
using ::thermolio::test::TranscriptDatagram;

std::string key_of(const Frame& f) { return std::to_string(f.cmd_set) + "/" + std::to_string(f.cmd_id); }

// The same frame but for the sequence number (and so the CRCs).
livox::Bytes with_seq(const Frame& f, std::uint16_t seq) {
  Frame copy = f;
  copy.seq = seq;
  return livox::encode_frame(copy);
}

struct ScriptedDevice {
  std::vector<TranscriptDatagram> transcript =
      ::thermolio::test::read_livox_transcript(::thermolio::test::source_path("tests/data/livox-sdk/sdk-2.3.0-sample-cc-avia.transcript"));
  net::UdpSocket socket{"127.0.0.1", 0, {.non_blocking = true}};
  std::map<std::string, Frame> answers;     // the first recorded device answer per command
  std::vector<Frame> heartbeat_acks;         // in recorded order: initialising ..., normal
  std::vector<livox::Bytes> data_packets;    // recorded points and IMU
  livox::Bytes broadcast;

  struct Seen {
    Frame frame;
    livox::Bytes bytes;
    bool after_normal_ack = false;
  };
  std::mutex mutex;
  std::vector<Seen> received;
  std::atomic<bool> stop{false};
  std::thread thread;

  ScriptedDevice() {
    for (const auto& d : transcript) {
      if (!d.is_command_frame()) {
        data_packets.push_back(d.bytes);
        continue;
      }
      if (!d.from_device()) continue;
      const Frame f = d.frame();
      if (livox::frame_is<livox::BroadcastMessage>(f)) {
        if (broadcast.empty()) broadcast = d.bytes;
      } else if (livox::frame_is<livox::HeartbeatAck>(f)) {
        if (heartbeat_acks.empty() || livox::from_frame<livox::HeartbeatAck>(heartbeat_acks.back()).work_state != 1)
          heartbeat_acks.push_back(f);
      } else {
        answers.emplace(key_of(f), f);
      }
    }
  }
  ~ScriptedDevice() {
    stop = true;
    if (thread.joinable()) thread.join();
  }

  void run(std::uint16_t driver_broadcast_port) {
    thread = std::thread([this, driver_broadcast_port] {
      const sockaddr_in to_driver = net::ipv4_address("127.0.0.1", driver_broadcast_port);
      std::array<std::byte, 2048> buffer{};
      std::optional<sockaddr_in> host_cmd, host_data;
      std::size_t next_heartbeat = 0;
      bool normal_sent = false, data_sent = false;
      auto last_broadcast = std::chrono::steady_clock::now() - std::chrono::seconds(1);
      while (!stop) {
        if (!host_cmd && std::chrono::steady_clock::now() - last_broadcast > std::chrono::milliseconds(50)) {
          socket.send_to(to_driver, broadcast);
          last_broadcast = std::chrono::steady_clock::now();
        }
        const auto d = socket.receive(buffer, 10);
        if (!d) continue;
        const livox::FrameResult r = livox::try_decode_frame(livox::ByteSpan(buffer.data(), d->size));
        ASSERT_TRUE(r.ok()) << "the driver sent a frame that does not decode";
        const Frame& f = *r.frame;
        {
          std::lock_guard lock(mutex);
          received.push_back({f, livox::Bytes(buffer.begin(), buffer.begin() + d->size), normal_sent});
        }
        if (livox::frame_is<livox::HandshakeRequest>(f)) {
          const auto h = livox::from_frame<livox::HandshakeRequest>(f);
          host_cmd = net::ipv4_address("127.0.0.1", h.cmd_port);
          host_data = net::ipv4_address("127.0.0.1", h.imu_port);  // the SDK's layout: IMU port = data port
        }
        if (!host_cmd) continue;
        if (livox::frame_is<livox::HeartbeatRequest>(f)) {
          const Frame& ack = heartbeat_acks[std::min(next_heartbeat++, heartbeat_acks.size() - 1)];
          normal_sent = normal_sent || livox::from_frame<livox::HeartbeatAck>(ack).work_state == 1;
          socket.send_to(*host_cmd, with_seq(ack, f.seq));
        } else if (const auto it = answers.find(key_of(f)); it != answers.end()) {
          socket.send_to(*host_cmd, with_seq(it->second, f.seq));
        }
        if (livox::frame_is<livox::SetImuPushFrequencyRequest>(f) && !data_sent) {
          for (const auto& packet : data_packets) socket.send_to(*host_data, packet);
          data_sent = true;
        }
      }
    });
  }

  std::vector<Seen> seen() {
    std::lock_guard lock(mutex);
    return received;
  }
  // The SDK's first frame of a command, as recorded.
  std::optional<TranscriptDatagram> sdk_frame(const std::string& key) const {
    for (const auto& d : transcript) {
      if (d.is_command_frame() && !d.from_device() && key_of(d.frame()) == key) return d;
    }
    return std::nullopt;
  }
};

TEST(LivoxDriverSdk, SendsWhatTheStockSdkSendsAndTakesWhatTheDeviceAnswers) {
  ScriptedDevice device;
  LivoxDriverConfig config = ::thermolio::test::loopback_driver_config();
  config.heartbeat_period_s = 0.1;
  std::atomic<int> points{0}, imu{0};
  LivoxDriver driver(config, {.on_points = [&](const LidarPacket&) { ++points; },
                              .on_imu = [&](const ImuReading&) { ++imu; }});
  driver.start();
  device.run(driver.ports().broadcast);
  ASSERT_TRUE(::thermolio::test::wait_until([&] { return points >= 3 && imu >= 3; }, 10.0))
      << "points " << points << ", IMU " << imu << "; " << driver.status()[0].detail;
  driver.stop();

  const auto seen = device.seen();
  ASSERT_FALSE(seen.empty());
  // The handshake first, as the SDK sends it: packet type 1, this host, one port for points and IMU.
  const Frame& first = seen.front().frame;
  ASSERT_TRUE(livox::frame_is<livox::HandshakeRequest>(first));
  EXPECT_EQ(first.packet_type, livox::PacketType::kAck);
  const auto h = livox::from_frame<livox::HandshakeRequest>(first);
  EXPECT_EQ(h.host_ip, (std::array<std::uint8_t, 4>{127, 0, 0, 1}));
  EXPECT_EQ(h.imu_port, h.data_port);
  EXPECT_EQ(h.data_port, driver.ports().data);
  EXPECT_EQ(driver.ports().imu, driver.ports().data);
  // Byte for byte the SDK's handshake once its ports and sequence number are ours.
  const auto sdk_handshake = device.sdk_frame("0/1");
  ASSERT_TRUE(sdk_handshake.has_value());
  auto sdk_h = livox::from_frame<livox::HandshakeRequest>(sdk_handshake->frame());
  sdk_h.cmd_port = h.cmd_port;
  sdk_h.data_port = sdk_h.imu_port = h.data_port;
  EXPECT_EQ(seen.front().bytes, livox::encode_message(sdk_h, first.seq));

  // Every other command the driver sent is the SDK's frame of that command with the driver's sequence number.
  std::map<std::string, int> commands;
  bool started = false;
  for (const auto& s : seen) {
    const std::string key = key_of(s.frame);
    if (key == "0/1") continue;
    EXPECT_EQ(s.frame.packet_type, livox::PacketType::kCommand) << key;
    if (livox::frame_is<livox::StartStopSamplingRequest>(s.frame) && livox::from_frame<livox::StartStopSamplingRequest>(s.frame).start) {
      EXPECT_TRUE(s.after_normal_ack) << "start sampling before the device said it was normal";
      started = true;
    }
    const auto sdk = device.sdk_frame(key);
    if (sdk && !(key == "0/4" && !livox::from_frame<livox::StartStopSamplingRequest>(s.frame).start)) {
      EXPECT_EQ(s.bytes, with_seq(sdk->frame(), s.frame.seq)) << key << " differs from the SDK's";
    }
    ++commands[key];
  }
  EXPECT_TRUE(started);
  EXPECT_GE(commands["0/3"], 3);  // heartbeats through the start-up
  EXPECT_GE(commands["1/8"], 1);  // the IMU push, as the SDK asks an Avia
  // The recorded packets, every one delivered: points and IMU from the one data port.
  EXPECT_EQ(points, 3);
  EXPECT_EQ(imu, 3);
}

TEST(LivoxDriverSdk, CommandsGoToTheDevicePort65000ByDefault) {
  // What the SDK hard-codes (command_channel.cpp sends to port 65000) is the default, whatever port the
  // broadcasts leave from; tests set 0 to follow an emulator on an ephemeral port.
  EXPECT_EQ(LivoxDriverConfig{}.device_command_port, 65000);
  EXPECT_FALSE(LivoxDriverConfig{}.separate_imu_port);
}

}  // namespace
}  // namespace thermolio::drivers
