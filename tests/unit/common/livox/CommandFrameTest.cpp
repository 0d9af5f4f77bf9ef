#include <gtest/gtest.h>

#include "common/livox/CommandFrame.hpp"
#include "common/livox/Commands.hpp"
#include "common/livox/Crc.hpp"
#include "tests/unit/common/livox/LivoxTestSupport.hpp"

namespace thermolio::livox {
namespace {

using test::bytes_of;

const Bytes kCapturedHeartbeat =
    bytes_of({0xaa, 0x01, 0x0f, 0x00, 0x00, 0x00, 0x00, 0x04, 0xd7, 0x00, 0x03, 0x38, 0xba, 0x8d, 0x0c});

ProtocolErrorKind error_kind(ByteSpan bytes) {
  const FrameResult result = try_decode_frame(bytes);
  EXPECT_FALSE(result.ok());
  return result.error ? result.error->kind() : ProtocolErrorKind::kBadPayload;
}

TEST(LivoxFrame, EncodesTheCapturedHeartbeatByteForByte) {
  EXPECT_EQ(encode_message(HeartbeatRequest{}, 0), kCapturedHeartbeat);
}

TEST(LivoxFrame, DecodesTheCapturedHeartbeat) {
  const Frame frame = decode_frame(kCapturedHeartbeat);
  EXPECT_EQ(frame.packet_type, PacketType::kCommand);
  EXPECT_EQ(frame.seq, 0);
  EXPECT_EQ(frame.cmd_set, kGeneralSet);
  EXPECT_EQ(frame.cmd_id, general_id::kHeartbeat);
  EXPECT_TRUE(frame.data.empty());
  EXPECT_TRUE(frame_is<HeartbeatRequest>(frame));
}

// The stock Livox SDK 2.3.0's own handshake (tests/data/livox-sdk, seq 2): to 127.0.0.1, data 56001, cmd 55501,
// IMU 56001, packet type 1 as the SDK sends it; our encoder writes the same 25 bytes, CRCs included.
TEST(LivoxFrame, EncodesAHandshakeLikeTheReference) {
  const HandshakeRequest handshake{{127, 0, 0, 1}, 56001, 55501, 56001};
  EXPECT_EQ(encode_message(handshake, 2),
            bytes_of({0xaa, 0x01, 0x19, 0x00, 0x01, 0x02, 0x00, 0xb0, 0x31, 0x00, 0x01, 0x7f, 0x00,
                      0x00, 0x01, 0xc1, 0xda, 0xcd, 0xd8, 0xc1, 0xda, 0x39, 0x89, 0x65, 0xa8}));
}

TEST(LivoxFrame, RoundTripsEveryPacketTypeAndSeq) {
  for (PacketType type : {PacketType::kCommand, PacketType::kAck, PacketType::kMessage}) {
    for (std::uint16_t seq : {0, 1, 0x1234, 0xFFFF}) {
      const Frame frame{type, seq, 1, 9, bytes_of({1, 2, 3, 4, 5})};
      EXPECT_EQ(decode_frame(encode_frame(frame)), frame);
    }
  }
}

TEST(LivoxFrame, RejectsBadStartOfFrame) {
  Bytes bytes = kCapturedHeartbeat;
  bytes[0] = std::byte{0x55};
  EXPECT_EQ(error_kind(bytes), ProtocolErrorKind::kBadStartOfFrame);
  try {
    decode_frame(bytes);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("bad sof 0x55"), std::string::npos) << e.what();
  }
}

TEST(LivoxFrame, RejectsTrailingBytesAsLengthMismatch) {
  Bytes bytes = kCapturedHeartbeat;
  bytes.push_back(std::byte{0});
  EXPECT_EQ(error_kind(bytes), ProtocolErrorKind::kLengthMismatch);
}

TEST(LivoxFrame, RejectsMissingBytesAsTruncated) {
  EXPECT_EQ(error_kind(ByteSpan(kCapturedHeartbeat).first(14)), ProtocolErrorKind::kTruncated);
  EXPECT_EQ(error_kind(ByteSpan(kCapturedHeartbeat).first(3)), ProtocolErrorKind::kTruncated);
  EXPECT_EQ(error_kind({}), ProtocolErrorKind::kTruncated);
}

TEST(LivoxFrame, NamesBothCrcsOnAMismatch) {
  Bytes bytes = kCapturedHeartbeat;
  bytes[10] = std::byte{0x04};  // cmd_id: covered by the CRC-32 only
  try {
    decode_frame(bytes);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.kind(), ProtocolErrorKind::kFrameCrcMismatch);
    EXPECT_NE(std::string(e.what()).find("stored 0x0c8dba38"), std::string::npos) << e.what();
  }
  bytes = kCapturedHeartbeat;
  bytes[5] = std::byte{0x01};  // seq: covered by the preamble CRC
  EXPECT_EQ(error_kind(bytes), ProtocolErrorKind::kPreambleCrcMismatch);
}

TEST(LivoxFrame, RejectsUnknownVersionAndPacketType) {
  Frame frame{PacketType::kCommand, 7, 0, 3, {}};
  Bytes bytes = encode_frame(frame);
  bytes[4] = std::byte{3};  // packet type 3, then fix both CRCs so only the type is wrong
  store_u16_le(bytes.data() + 7, preamble_crc16(ByteSpan(bytes).first(7)));
  const std::uint32_t crc = frame_crc32(ByteSpan(bytes).first(bytes.size() - 4));
  for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + i] = static_cast<std::byte>(crc >> (8 * i));
  EXPECT_EQ(error_kind(bytes), ProtocolErrorKind::kBadPacketType);

  bytes = encode_frame(frame);
  bytes[1] = std::byte{2};
  store_u16_le(bytes.data() + 7, preamble_crc16(ByteSpan(bytes).first(7)));
  EXPECT_EQ(error_kind(bytes), ProtocolErrorKind::kBadVersion);
}

TEST(LivoxFrame, RefusesABodyTooLongForTheLengthField) {
  Frame frame;
  frame.data.resize(kMaxFrameBytes);
  EXPECT_THROW(encode_frame(frame), ProtocolError);
}

}  // namespace
}  // namespace thermolio::livox
