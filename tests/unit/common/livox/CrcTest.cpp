// Expected values computed independently with Python's standard library and a bitwise loop:
//   def crc16(d):                       # CRC-16/MCRF4XX, register seeded with 0x4C49
//       crc = 0x4C49
//       for b in d:
//           crc ^= b
//           for _ in range(8): crc = (crc >> 1) ^ 0x8408 if crc & 1 else crc >> 1
//       return crc
//   binascii.crc32(d, 0x564F580A)       # zlib CRC-32 continued from 0x564F580A
#include <gtest/gtest.h>

#include "common/livox/Crc.hpp"
#include "tests/unit/common/livox/LivoxTestSupport.hpp"

namespace thermolio::livox {
namespace {

using test::bytes_of;

TEST(LivoxCrc, PreambleCrcOfCheckString) { EXPECT_EQ(preamble_crc16(bytes_of("123456789")), 0xAB4E); }

TEST(LivoxCrc, FrameCrcOfCheckString) { EXPECT_EQ(frame_crc32(bytes_of("123456789")), 0xB08DB5B1u); }

TEST(LivoxCrc, EmptyInputGivesTheSeed) {
  EXPECT_EQ(preamble_crc16({}), kPreambleCrcSeed);
  EXPECT_EQ(frame_crc32({}), kFrameCrcSeed);
}

// A heartbeat frame as a real device exchange carries it (public capture, also reproduced by the Python
// above): aa 01 0f 00 00 00 00 | 04 d7 | 00 03 | 38 ba 8d 0c.
TEST(LivoxCrc, CapturedHeartbeatFrame) {
  const Bytes frame =
      bytes_of({0xaa, 0x01, 0x0f, 0x00, 0x00, 0x00, 0x00, 0x04, 0xd7, 0x00, 0x03, 0x38, 0xba, 0x8d, 0x0c});
  EXPECT_EQ(preamble_crc16(ByteSpan(frame).first(7)), 0xD704);
  EXPECT_EQ(frame_crc32(ByteSpan(frame).first(11)), 0x0C8DBA38u);
}

}  // namespace
}  // namespace thermolio::livox
