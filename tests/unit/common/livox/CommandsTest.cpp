#include <gtest/gtest.h>

#include "common/livox/Commands.hpp"
#include "common/livox/StatusCode.hpp"

namespace thermolio::livox {
namespace {

// Encode to bytes, decode the bytes as a frame, take the message back out: what the emulator sends is what
// the driver reads and vice versa.
template <typename Message>
void expect_round_trip(const Message& message, std::uint16_t seq = 42) {
  const Bytes wire = encode_message(message, seq);
  const Frame frame = decode_frame(wire);
  EXPECT_EQ(frame.seq, seq);
  EXPECT_EQ(frame.packet_type, Message::kKey.packet_type);
  EXPECT_EQ(from_frame<Message>(frame), message);
}

TEST(LivoxCommands, BroadcastRoundTrips) {
  expect_round_trip(BroadcastMessage{"3GGDJ6K00100011", static_cast<std::uint8_t>(DeviceType::kMid70), 0});
  expect_round_trip(BroadcastMessage{"", static_cast<std::uint8_t>(DeviceType::kAvia), 0xBEEF});
  EXPECT_EQ(encode_message(BroadcastMessage{"X", 7, 0}, 0).size(), kMinFrameBytes + 19);
}

TEST(LivoxCommands, BroadcastCodeOfSixteenCharactersIsRefused) {
  EXPECT_THROW(encode_message(BroadcastMessage{"0123456789ABCDEF", 7, 0}, 0), ProtocolError);
}

TEST(LivoxCommands, HandshakeRoundTrips) {
  expect_round_trip(HandshakeRequest{{192, 168, 1, 50}, 55501, 56501, 57501});
  expect_round_trip(HandshakeAck{0});
  expect_round_trip(HandshakeAck{1});
}

TEST(LivoxCommands, DeviceInfoRoundTrips) {
  expect_round_trip(DeviceInfoRequest{});
  expect_round_trip(DeviceInfoAck{0, {3, 8, 0, 0}});
}

TEST(LivoxCommands, HeartbeatRoundTrips) {
  expect_round_trip(HeartbeatRequest{});
  LidarStatus status;
  status.pps_ok = true;
  status.time_sync = 3;
  expect_round_trip(HeartbeatAck{0, 1, 0, encode_lidar_status(status)});
  expect_round_trip(HeartbeatAck{0, 0, 1, 57});  // initialising, 57 % done
  EXPECT_EQ(to_frame(HeartbeatAck{}, 0).data.size(), 7u);
}

TEST(LivoxCommands, StartStopSamplingRoundTrips) {
  expect_round_trip(StartStopSamplingRequest{true});
  expect_round_trip(StartStopSamplingRequest{false});
  expect_round_trip(StartStopSamplingAck{0});
}

TEST(LivoxCommands, StartStopSamplingRefusesOtherValues) {
  Frame frame = to_frame(StartStopSamplingRequest{true}, 0);
  frame.data[0] = std::byte{2};
  EXPECT_THROW(from_frame<StartStopSamplingRequest>(frame), ProtocolError);
}

TEST(LivoxCommands, DisconnectRoundTrips) {
  expect_round_trip(DisconnectRequest{});
  expect_round_trip(DisconnectAck{0});
}

TEST(LivoxCommands, ImuPushFrequencyRoundTrips) {
  expect_round_trip(SetImuPushFrequencyRequest{kImuPush200Hz});
  expect_round_trip(SetImuPushFrequencyRequest{kImuPushOff});
  expect_round_trip(SetImuPushFrequencyAck{0});
  expect_round_trip(GetImuPushFrequencyRequest{});
  expect_round_trip(GetImuPushFrequencyAck{0, kImuPush200Hz});
  const Frame frame = to_frame(SetImuPushFrequencyRequest{kImuPush200Hz}, 0);
  EXPECT_EQ(frame.cmd_set, 1);
  EXPECT_EQ(frame.cmd_id, 8);
  EXPECT_EQ(to_frame(GetImuPushFrequencyRequest{}, 0).cmd_id, 9);
}

TEST(LivoxCommands, AbnormalStatusPushRoundTrips) {
  expect_round_trip(AbnormalStatusPush{0x80000011u});
  const Frame frame = to_frame(AbnormalStatusPush{}, 0);
  EXPECT_EQ(frame.cmd_set, 0);
  EXPECT_EQ(frame.cmd_id, 7);
  EXPECT_EQ(frame.packet_type, PacketType::kMessage);
}

TEST(LivoxCommands, FromFrameRefusesAnotherCommand) {
  const Frame frame = to_frame(HeartbeatRequest{}, 0);
  try {
    from_frame<HeartbeatAck>(frame);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.kind(), ProtocolErrorKind::kUnexpectedCommand);
    EXPECT_STREQ(e.what(), "expected ack 0/3, got command 0/3");
  }
}

TEST(LivoxCommands, FromFrameRefusesShortAndLongBodies) {
  Frame frame = to_frame(HeartbeatAck{}, 0);
  frame.data.pop_back();
  EXPECT_THROW(from_frame<HeartbeatAck>(frame), ProtocolError);
  frame = to_frame(HeartbeatAck{}, 0);
  frame.data.push_back(std::byte{0});
  EXPECT_THROW(from_frame<HeartbeatAck>(frame), ProtocolError);
}

TEST(LivoxStatusCode, DecodesEachField) {
  // temp 2, volt 1, motor 2, dirty 1, firmware, pps, end of life, fan, self-heating, ptp, sync 4, system 2
  const std::uint32_t code = 2u | (1u << 2) | (2u << 4) | (1u << 6) | (1u << 8) | (1u << 9) | (1u << 10) |
                             (1u << 11) | (1u << 12) | (1u << 13) | (4u << 14) | (2u << 30);
  const LidarStatus s = decode_lidar_status(code);
  EXPECT_EQ(s.temperature, 2);
  EXPECT_EQ(s.voltage, 1);
  EXPECT_EQ(s.motor, 2);
  EXPECT_EQ(s.dirty_blocked, 1);
  EXPECT_TRUE(s.firmware_abnormal);
  EXPECT_TRUE(s.pps_ok);
  EXPECT_TRUE(s.end_of_service_life);
  EXPECT_TRUE(s.fan_warning);
  EXPECT_TRUE(s.self_heating);
  EXPECT_TRUE(s.ptp_ok);
  EXPECT_EQ(s.time_sync, 4);
  EXPECT_EQ(s.reserved, 0);
  EXPECT_EQ(s.system, 2);
  EXPECT_EQ(encode_lidar_status(s), code);
  EXPECT_EQ(decode_lidar_status(0), LidarStatus{});
}

TEST(LivoxStatusCode, RoundTripsEveryBit) {
  for (int bit = 0; bit < 32; ++bit) {
    const std::uint32_t code = 1u << bit;
    EXPECT_EQ(encode_lidar_status(decode_lidar_status(code)), code) << "bit " << bit;
  }
}

}  // namespace
}  // namespace thermolio::livox
