#pragma once
// Typed SDK1 control messages, both directions (the daemon's driver sends requests and reads acks; the
// simulator's device emulator does the opposite). Each message knows its command set, id and packet type
// and how to write and read its body; to_frame / from_frame put it into and take it out of a Frame, and
// from_frame refuses a frame of any other command. Bodies have the exact sizes of the SDK1 spec.
//
// Written by hand: the Livox SDK is not packaged for Debian, and we need the device side too.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "common/livox/BodyReader.hpp"
#include "common/livox/CommandFrame.hpp"

namespace thermolio::livox {

inline constexpr std::uint8_t kGeneralSet = 0;
inline constexpr std::uint8_t kLidarSet = 1;

namespace general_id {
inline constexpr std::uint8_t kBroadcast = 0;
inline constexpr std::uint8_t kHandshake = 1;
inline constexpr std::uint8_t kDeviceInfo = 2;
inline constexpr std::uint8_t kHeartbeat = 3;
inline constexpr std::uint8_t kStartStopSampling = 4;
inline constexpr std::uint8_t kCoordinateSystem = 5;
inline constexpr std::uint8_t kDisconnect = 6;
inline constexpr std::uint8_t kAbnormalStatus = 7;
}  // namespace general_id
namespace lidar_id {
inline constexpr std::uint8_t kSetMode = 0;
inline constexpr std::uint8_t kSetReturnMode = 6;
inline constexpr std::uint8_t kGetReturnMode = 7;
inline constexpr std::uint8_t kSetImuPushFrequency = 8;
inline constexpr std::uint8_t kGetImuPushFrequency = 9;
inline constexpr std::uint8_t kSyncTime = 0x0A;
}  // namespace lidar_id

inline constexpr std::size_t kBroadcastCodeBytes = 16;

enum class DeviceType : std::uint8_t { kHub = 0, kMid40 = 1, kTele = 2, kHorizon = 3, kMid70 = 6, kAvia = 7 };

// IMU push frequency values of lidar set 8/9.
inline constexpr std::uint8_t kImuPushOff = 0;
inline constexpr std::uint8_t kImuPush200Hz = 1;

struct CommandKey {
  std::uint8_t cmd_set;
  std::uint8_t cmd_id;
  PacketType packet_type;
};

// --- Messages with no body or only a return code (many commands share these shapes) -----------------------

template <std::uint8_t Set, std::uint8_t Id>
struct EmptyRequest {
  static constexpr CommandKey kKey{Set, Id, PacketType::kCommand};
  void encode_body(Bytes&) const {}
  static EmptyRequest decode_body(BodyReader&) { return {}; }
  bool operator==(const EmptyRequest&) const = default;
};

template <std::uint8_t Set, std::uint8_t Id>
struct ReturnCodeAck {
  static constexpr CommandKey kKey{Set, Id, PacketType::kAck};
  std::uint8_t return_code = 0;  // 0 = success
  void encode_body(Bytes& out) const { append_u8(out, return_code); }
  static ReturnCodeAck decode_body(BodyReader& in) { return {in.u8()}; }
  bool operator==(const ReturnCodeAck&) const = default;
};

// A request whose body is one byte (a mode or a setting).
template <std::uint8_t Set, std::uint8_t Id>
struct ByteRequest {
  static constexpr CommandKey kKey{Set, Id, PacketType::kCommand};
  std::uint8_t value = 0;
  void encode_body(Bytes& out) const { append_u8(out, value); }
  static ByteRequest decode_body(BodyReader& in) { return {in.u8()}; }
  bool operator==(const ByteRequest&) const = default;
};

// An ack carrying a return code and one byte of value (a mode read back).
template <std::uint8_t Set, std::uint8_t Id>
struct ByteValueAck {
  static constexpr CommandKey kKey{Set, Id, PacketType::kAck};
  std::uint8_t return_code = 0;
  std::uint8_t value = 0;
  void encode_body(Bytes& out) const {
    append_u8(out, return_code);
    append_u8(out, value);
  }
  static ByteValueAck decode_body(BodyReader& in) {
    ByteValueAck m;
    m.return_code = in.u8();
    m.value = in.u8();
    return m;
  }
  bool operator==(const ByteValueAck&) const = default;
};

// Coordinate system of the point data: 0 cartesian (data types 0, 2, 4), 1 spherical (1, 3, 5).
inline constexpr std::uint8_t kCoordinatesCartesian = 0;
inline constexpr std::uint8_t kCoordinatesSpherical = 1;
using CoordinateSystemRequest = ByteRequest<kGeneralSet, general_id::kCoordinateSystem>;
using CoordinateSystemAck = ReturnCodeAck<kGeneralSet, general_id::kCoordinateSystem>;
// Return mode: 0 single first, 1 single strongest, 2 dual, 3 triple (Avia).
using SetReturnModeRequest = ByteRequest<kLidarSet, lidar_id::kSetReturnMode>;
using SetReturnModeAck = ReturnCodeAck<kLidarSet, lidar_id::kSetReturnMode>;
using GetReturnModeRequest = EmptyRequest<kLidarSet, lidar_id::kGetReturnMode>;
using GetReturnModeAck = ByteValueAck<kLidarSet, lidar_id::kGetReturnMode>;

using DeviceInfoRequest = EmptyRequest<kGeneralSet, general_id::kDeviceInfo>;
using HeartbeatRequest = EmptyRequest<kGeneralSet, general_id::kHeartbeat>;
using DisconnectRequest = EmptyRequest<kGeneralSet, general_id::kDisconnect>;
using GetImuPushFrequencyRequest = EmptyRequest<kLidarSet, lidar_id::kGetImuPushFrequency>;

using HandshakeAck = ReturnCodeAck<kGeneralSet, general_id::kHandshake>;
using StartStopSamplingAck = ReturnCodeAck<kGeneralSet, general_id::kStartStopSampling>;
using DisconnectAck = ReturnCodeAck<kGeneralSet, general_id::kDisconnect>;
using SetImuPushFrequencyAck = ReturnCodeAck<kLidarSet, lidar_id::kSetImuPushFrequency>;

// --- Messages with their own bodies ------------------------------------------------------------------------

// Device -> host on UDP 55000, about once a second while no host is connected.
struct BroadcastMessage {
  static constexpr CommandKey kKey{kGeneralSet, general_id::kBroadcast, PacketType::kMessage};
  std::string broadcast_code;    // at most 15 characters on the wire (NUL-padded to 16); usually the serial
  std::uint8_t device_type = 0;  // DeviceType; kept raw so unknown models still decode
  std::uint16_t reserved = 0;
  void encode_body(Bytes& out) const;  // throws ProtocolError (kBadPayload) for a code longer than 15
  static BroadcastMessage decode_body(BodyReader& in);
  bool operator==(const BroadcastMessage&) const = default;
};

// Host -> device. The Livox SDK sends it with packet type 1 (ack), not 0 (command), and has done so since its
// first release (sdk_core/src/device_discovery.cpp); devices answer it either way. We send what the SDK sends,
// and frame_is() takes both types for this message (kEitherRequestType).
struct HandshakeRequest {
  static constexpr CommandKey kKey{kGeneralSet, general_id::kHandshake, PacketType::kAck};
  static constexpr bool kEitherRequestType = true;
  std::array<std::uint8_t, 4> host_ip{};  // in wire order: {192, 168, 1, 50} for 192.168.1.50
  std::uint16_t data_port = 0;
  std::uint16_t cmd_port = 0;
  std::uint16_t imu_port = 0;
  void encode_body(Bytes& out) const;
  static HandshakeRequest decode_body(BodyReader& in);
  bool operator==(const HandshakeRequest&) const = default;
};

struct DeviceInfoAck {
  static constexpr CommandKey kKey{kGeneralSet, general_id::kDeviceInfo, PacketType::kAck};
  std::uint8_t return_code = 0;
  std::array<std::uint8_t, 4> firmware_version{};  // e.g. {3, 8, 0, 0} for 03.08.0000
  void encode_body(Bytes& out) const;
  static DeviceInfoAck decode_body(BodyReader& in);
  bool operator==(const DeviceInfoAck&) const = default;
};

struct HeartbeatAck {
  static constexpr CommandKey kKey{kGeneralSet, general_id::kHeartbeat, PacketType::kAck};
  std::uint8_t return_code = 0;
  std::uint8_t work_state = 0;   // 0 initialising, 1 normal, 2 power-saving, 3 standby, 4 error
  std::uint8_t feature_msg = 0;  // bit 0: rain/fog suppression on
  // While initialising: start-up progress 0..100; otherwise the LiDAR status code (decode_lidar_status).
  std::uint32_t ack_msg = 0;
  void encode_body(Bytes& out) const;
  static HeartbeatAck decode_body(BodyReader& in);
  bool operator==(const HeartbeatAck&) const = default;
};

struct StartStopSamplingRequest {
  static constexpr CommandKey kKey{kGeneralSet, general_id::kStartStopSampling, PacketType::kCommand};
  bool start = false;  // wire: 1 start, 0 stop; any other value is rejected on decode
  void encode_body(Bytes& out) const;
  static StartStopSamplingRequest decode_body(BodyReader& in);
  bool operator==(const StartStopSamplingRequest&) const = default;
};

// Device -> host when the status code changes for the worse.
struct AbnormalStatusPush {
  static constexpr CommandKey kKey{kGeneralSet, general_id::kAbnormalStatus, PacketType::kMessage};
  std::uint32_t status_code = 0;  // decode_lidar_status
  void encode_body(Bytes& out) const;
  static AbnormalStatusPush decode_body(BodyReader& in);
  bool operator==(const AbnormalStatusPush&) const = default;
};

struct SetImuPushFrequencyRequest {
  static constexpr CommandKey kKey{kLidarSet, lidar_id::kSetImuPushFrequency, PacketType::kCommand};
  std::uint8_t frequency = kImuPushOff;  // kImuPushOff or kImuPush200Hz
  void encode_body(Bytes& out) const;
  static SetImuPushFrequencyRequest decode_body(BodyReader& in);
  bool operator==(const SetImuPushFrequencyRequest&) const = default;
};

struct GetImuPushFrequencyAck {
  static constexpr CommandKey kKey{kLidarSet, lidar_id::kGetImuPushFrequency, PacketType::kAck};
  std::uint8_t return_code = 0;
  std::uint8_t frequency = kImuPushOff;
  void encode_body(Bytes& out) const;
  static GetImuPushFrequencyAck decode_body(BodyReader& in);
  bool operator==(const GetImuPushFrequencyAck&) const = default;
};

// --- Putting messages into frames and taking them out ------------------------------------------------------

std::string describe(const CommandKey& key);  // e.g. "ack 0/3"

template <typename Message>
Frame to_frame(const Message& message, std::uint16_t seq) {
  Frame frame;
  frame.packet_type = Message::kKey.packet_type;
  frame.seq = seq;
  frame.cmd_set = Message::kKey.cmd_set;
  frame.cmd_id = Message::kKey.cmd_id;
  message.encode_body(frame.data);
  return frame;
}

template <typename Message>
Bytes encode_message(const Message& message, std::uint16_t seq) {
  return encode_frame(to_frame(message, seq));
}

// A message marked kEitherRequestType (the handshake) matches a frame of packet type 0 or 1.
template <typename Message>
bool frame_is(const Frame& frame) noexcept {
  if (frame.cmd_set != Message::kKey.cmd_set || frame.cmd_id != Message::kKey.cmd_id) return false;
  if constexpr (requires { Message::kEitherRequestType; }) {
    return frame.packet_type == PacketType::kCommand || frame.packet_type == PacketType::kAck;
  } else {
    return frame.packet_type == Message::kKey.packet_type;
  }
}

// Throws ProtocolError: kUnexpectedCommand when the frame is another command, kBadPayload for a body of the
// wrong size or with an invalid value.
template <typename Message>
Message from_frame(const Frame& frame) {
  const std::string name = describe(Message::kKey);
  if (!frame_is<Message>(frame)) {
    throw ProtocolError(
        ProtocolErrorKind::kUnexpectedCommand,
        "expected " + name + ", got " + describe(CommandKey{frame.cmd_set, frame.cmd_id, frame.packet_type}));
  }
  BodyReader in(frame.data, name);
  Message message = Message::decode_body(in);
  in.expect_end();
  return message;
}

}  // namespace thermolio::livox
