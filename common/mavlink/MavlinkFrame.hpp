#pragma once
// MAVLink frames (v1 and v2) as a flight controller sends them to a companion computer over UDP: the framing,
// the X.25 checksum seeded with each message's CRC_EXTRA, MAVLink 2's truncated payloads and its optional
// signature. Written by hand: no MAVLink library is packaged for Debian, and a companion needs only a handful
// of messages (MavlinkMessages.hpp). The tests hold it to node-mavlink's bytes (tests/mavlink-peer).
//
//   v1: FE len seq sys comp msgid(1) payload[len] crc(2)
//   v2: FD len incompat compat seq sys comp msgid(3, LE) payload[len] crc(2) [signature(13) if incompat & 1]
// The checksum covers everything after the magic byte up to the payload's end, then the CRC_EXTRA byte.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace thermolio::mavlink {

using ByteSpan = std::span<const std::byte>;
using Bytes = std::vector<std::byte>;

inline constexpr std::uint8_t kMagicV1 = 0xFE;
inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kIncompatSigned = 0x01;
inline constexpr std::size_t kSignatureBytes = 13;

struct Frame {
  int version = 2;  // 1 or 2
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint32_t message_id = 0;
  bool signed_frame = false;  // v2 with a signature (not checked: we hold no key)
  Bytes payload;              // as on the wire (a v2 payload may be cut short of its trailing zeros)
};

// X.25 / CRC-16-MCRF4XX as MAVLink uses it: initial 0xFFFF, no final xor.
std::uint16_t crc_x25(ByteSpan bytes, std::uint16_t crc = 0xFFFF) noexcept;
std::uint16_t crc_x25_byte(std::uint8_t byte, std::uint16_t crc) noexcept;

// The CRC_EXTRA of a message id this codec knows (MavlinkMessages.hpp), none for another.
std::optional<std::uint8_t> crc_extra(std::uint32_t message_id) noexcept;

// What a datagram held: its frames whose checksum is right, and counts of the rest.
struct DatagramFrames {
  std::vector<Frame> frames;
  int bad_checksum = 0;     // a known message whose checksum is wrong
  int unknown_message = 0;  // a message id we do not know (its checksum cannot be checked): skipped
  int malformed = 0;        // bytes that are no frame: garbage before a magic byte, a frame cut short
  std::string first_problem;  // words for the first bad or malformed part, for logs
};

// Every frame in one UDP datagram (one usually; routers may pack several). Never throws.
DatagramFrames parse_datagram(ByteSpan datagram);

// A v2 frame with the payload's trailing zeros cut (as MAVLink 2 senders do), unsigned. The message id must
// be one crc_extra() knows; throws std::invalid_argument otherwise.
Bytes encode_v2(std::uint32_t message_id, ByteSpan payload, std::uint8_t sequence, std::uint8_t system_id,
                std::uint8_t component_id);
// A v1 frame (message ids up to 255), the payload whole.
Bytes encode_v1(std::uint32_t message_id, ByteSpan payload, std::uint8_t sequence, std::uint8_t system_id,
                std::uint8_t component_id);

}  // namespace thermolio::mavlink
