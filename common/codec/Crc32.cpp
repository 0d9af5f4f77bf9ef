#include "common/codec/Crc32.hpp"

#include <zlib.h>

#include <algorithm>

namespace thermolio::codec {

std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  // zlib takes uInt lengths; feed it in pieces so any length is covered whole.
  constexpr std::size_t kChunk = 1u << 30;
  uLong c = crc;
  while (!bytes.empty()) {
    const std::size_t n = std::min(bytes.size(), kChunk);
    c = ::crc32(c, bytes.data(), static_cast<uInt>(n));
    bytes = bytes.subspan(n);
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace thermolio::codec
