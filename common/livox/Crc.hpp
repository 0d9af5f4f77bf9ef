#pragma once
// The two checksums of every SDK1 command frame. Both are the textbook reflected CRCs with a Livox-specific
// starting value:
//   preamble: CRC-16/MCRF4XX (poly 0x1021 reflected = 0x8408, no final xor), register starts at 0x4C49,
//             over the first 7 bytes;
//   frame:    CRC-32 (poly 0x04C11DB7 reflected = 0xEDB88320, final xor 0xFFFFFFFF) over everything before
//             it. "Initial value 0x564F580A" means the zlib convention: the CRC is continued from a previous
//             CRC *value* 0x564F580A, i.e. the register starts at 0x564F580A ^ 0xFFFFFFFF — the same as
//             Python's binascii.crc32(data, 0x564F580A), and util::crc32_update(0x564F580A, data) (zlib's,
//             the project's one CRC-32). This is what real devices check: the heartbeat frame
//             aa 01 0f 00 00 00 00 04 d7 00 03 38 ba 8d 0c captured from a device matches it.
#include <cstdint>

#include "common/livox/ByteOrder.hpp"

namespace thermolio::livox {

inline constexpr std::uint16_t kPreambleCrcSeed = 0x4C49;
inline constexpr std::uint32_t kFrameCrcSeed = 0x564F580A;

std::uint16_t preamble_crc16(ByteSpan bytes) noexcept;
std::uint32_t frame_crc32(ByteSpan bytes) noexcept;

}  // namespace thermolio::livox
