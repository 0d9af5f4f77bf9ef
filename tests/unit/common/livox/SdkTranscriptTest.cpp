// The codec against the stock Livox SDK's own bytes (tests/data/livox-sdk, recorded from Livox-SDK 2.3.0):
// every frame the SDK sent decodes (CRCs, lengths), re-encodes to the same bytes, and is the message we take
// it for, so what our driver sends and our emulator reads is the SDK's wire format, not only our own.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "common/livox/Commands.hpp"
#include "common/livox/DataPacket.hpp"
#include "tests/unit/support/LivoxTranscript.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::livox {
namespace {

std::vector<::thermolio::test::TranscriptDatagram> sdk_session() {
  return ::thermolio::test::read_livox_transcript(::thermolio::test::source_path("tests/data/livox-sdk/sdk-2.3.0-sample-cc-avia.transcript"));
}

TEST(LivoxSdkTranscript, EveryCommandFrameDecodesAndReencodesToTheSameBytes) {
  int frames = 0;
  for (const auto& d : sdk_session()) {
    if (!d.is_command_frame()) continue;
    const FrameResult r = try_decode_frame(ByteSpan(d.bytes.data(), d.bytes.size()));
    ASSERT_TRUE(r.ok()) << "t=" << d.t_s;
    EXPECT_EQ(encode_frame(*r.frame), d.bytes) << "t=" << d.t_s;
    ++frames;
  }
  EXPECT_EQ(frames, 79);  // every line of the transcript but the six data packets
}

TEST(LivoxSdkTranscript, TheSdkHandshakeIsPacketTypeOneAndDecodesAsOurHandshake) {
  std::vector<HandshakeRequest> handshakes;
  for (const auto& d : sdk_session()) {
    if (!d.is_command_frame() || d.from_device()) continue;
    const Frame f = d.frame();
    if (f.cmd_set != kGeneralSet || f.cmd_id != general_id::kHandshake) continue;
    EXPECT_EQ(f.packet_type, PacketType::kAck);  // what the SDK has always sent
    ASSERT_TRUE(frame_is<HandshakeRequest>(f));
    handshakes.push_back(from_frame<HandshakeRequest>(f));
    EXPECT_EQ(d.dst_port, 65000);  // to the device's command port
  }
  ASSERT_EQ(handshakes.size(), 2u);  // the first connection and the one after the device came back
  for (const auto& h : handshakes) {
    EXPECT_EQ(h.host_ip, (std::array<std::uint8_t, 4>{127, 0, 0, 1}));
    EXPECT_EQ(h.imu_port, h.data_port);  // one host port for points and IMU
  }
  EXPECT_EQ(handshakes[0].cmd_port, 55501);
  EXPECT_EQ(handshakes[0].data_port, 56001);
  EXPECT_EQ(handshakes[1].cmd_port, 55502);
  // Our own encoding of the same request is the SDK's byte for byte.
  for (const auto& d : sdk_session()) {
    if (!d.is_command_frame() || d.from_device()) continue;
    const Frame f = d.frame();
    if (!frame_is<HandshakeRequest>(f)) continue;
    EXPECT_EQ(encode_message(from_frame<HandshakeRequest>(f), f.seq), d.bytes);
  }
}

TEST(LivoxSdkTranscript, TheSdkCommandsAreTheMessagesWeKnow) {
  // Everything the SDK's sample sent after the handshake, as our typed messages.
  std::map<std::string, int> seen;
  for (const auto& d : sdk_session()) {
    if (!d.is_command_frame() || d.from_device()) continue;
    const Frame f = d.frame();
    if (frame_is<HandshakeRequest>(f)) continue;
    EXPECT_EQ(f.packet_type, PacketType::kCommand);
    if (frame_is<HeartbeatRequest>(f)) {
      from_frame<HeartbeatRequest>(f);
      ++seen["heartbeat"];
    } else if (frame_is<DeviceInfoRequest>(f)) {
      from_frame<DeviceInfoRequest>(f);
      ++seen["device info"];
    } else if (frame_is<CoordinateSystemRequest>(f)) {
      EXPECT_EQ(from_frame<CoordinateSystemRequest>(f).value, kCoordinatesCartesian);
      ++seen["coordinates"];
    } else if (frame_is<SetReturnModeRequest>(f)) {
      EXPECT_EQ(from_frame<SetReturnModeRequest>(f).value, 1);  // single strongest, the sample's default
      ++seen["return mode"];
    } else if (frame_is<SetImuPushFrequencyRequest>(f)) {
      EXPECT_EQ(from_frame<SetImuPushFrequencyRequest>(f).frequency, kImuPush200Hz);
      ++seen["imu"];
    } else if (frame_is<StartStopSamplingRequest>(f)) {
      EXPECT_TRUE(from_frame<StartStopSamplingRequest>(f).start);
      ++seen["start"];
    } else {
      ADD_FAILURE() << "an SDK frame we do not know: " << describe({f.cmd_set, f.cmd_id, f.packet_type});
    }
  }
  EXPECT_GE(seen["heartbeat"], 20);
  for (const char* name : {"device info", "coordinates", "return mode", "imu", "start"}) {
    EXPECT_GE(seen[name], 2) << name;  // once per connection at least
  }
}

TEST(LivoxSdkTranscript, TheSdkStartsSamplingOnlyAfterAHeartbeatAckSaysNormal) {
  // The order the SDK keeps (and our driver copies): handshake, heartbeats while the device initialises,
  // the configuration and start sampling only once an ack reports work state 1.
  bool normal_seen = false;
  int starts = 0, initialising_acks = 0;
  for (const auto& d : sdk_session()) {
    if (!d.is_command_frame()) continue;
    const Frame f = d.frame();
    if (d.from_device() && frame_is<HeartbeatAck>(f)) {
      const auto ack = from_frame<HeartbeatAck>(f);
      if (ack.work_state == 0) ++initialising_acks;
      normal_seen = ack.work_state == 1 ? true : normal_seen;
    } else if (!d.from_device() && frame_is<HandshakeRequest>(f)) {
      normal_seen = false;  // a new connection
    } else if (!d.from_device() && frame_is<StartStopSamplingRequest>(f)) {
      EXPECT_TRUE(normal_seen) << "start sampling at t=" << d.t_s << " before a normal work state";
      ++starts;
    }
  }
  EXPECT_EQ(starts, 2);
  EXPECT_GE(initialising_acks, 4);
}

TEST(LivoxSdkTranscript, TheDataPacketsTheSdkAcceptedParse) {
  int points = 0, imu = 0;
  DataPacket packet;
  for (const auto& d : sdk_session()) {
    if (d.is_command_frame()) continue;
    parse_data_packet(ByteSpan(d.bytes.data(), d.bytes.size()), 4167, packet);
    if (packet.imu) {
      ++imu;
    } else {
      EXPECT_EQ(packet.header.data_type, 2);
      ++points;
    }
    EXPECT_EQ(d.dst_port, 56001);  // points and IMU on the one port the handshake named
  }
  EXPECT_EQ(points, 3);
  EXPECT_EQ(imu, 3);
}

}  // namespace
}  // namespace thermolio::livox
