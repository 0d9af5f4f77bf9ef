#include "common/util/Crc32.hpp"

#include <zlib.h>

#include <algorithm>

namespace thermolio::util {

std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> bytes) noexcept {
  // zlib takes uInt lengths; feed it in pieces so any length is covered whole.
  constexpr std::size_t kPiece = std::size_t{1} << 30;
  uLong c = crc;
  while (!bytes.empty()) {
    const std::size_t n = std::min(bytes.size(), kPiece);
    c = ::crc32(c, bytes.data(), static_cast<uInt>(n));
    bytes = bytes.subspan(n);
  }
  return static_cast<std::uint32_t>(c);
}

std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::byte> bytes) noexcept {
  return crc32_update(crc, std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

}  // namespace thermolio::util
