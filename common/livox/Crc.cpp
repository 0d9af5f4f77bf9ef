#include "common/livox/Crc.hpp"

#include <array>

#include "common/util/Crc32.hpp"

namespace thermolio::livox {
namespace {

// Byte-at-a-time table for the reflected CRC-16 polynomial, built at compile time (zlib has no CRC-16).
constexpr std::array<std::uint16_t, 256> make_crc16_table() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    auto c = static_cast<std::uint16_t>(i);
    for (int bit = 0; bit < 8; ++bit)
      c = (c & 1u) ? static_cast<std::uint16_t>((c >> 1) ^ 0x8408u) : static_cast<std::uint16_t>(c >> 1);
    table[i] = c;
  }
  return table;
}

constexpr auto kCrc16Table = make_crc16_table();

}  // namespace

std::uint16_t preamble_crc16(ByteSpan bytes) noexcept {
  std::uint16_t crc = kPreambleCrcSeed;
  for (std::byte b : bytes) {
    crc = static_cast<std::uint16_t>((crc >> 8) ^ kCrc16Table[(crc ^ static_cast<std::uint8_t>(b)) & 0xFFu]);
  }
  return crc;
}

// zlib's CRC-32 continued from the value kFrameCrcSeed (see Crc.hpp).
std::uint32_t frame_crc32(ByteSpan bytes) noexcept { return util::crc32_update(kFrameCrcSeed, bytes); }

}  // namespace thermolio::livox
