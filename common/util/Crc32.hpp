#pragma once
// The one CRC-32 of the project: zlib's (reflected polynomial 0xEDB88320, register starting at 0xFFFFFFFF,
// final xor 0xFFFFFFFF; check value 0xCBF43926 for "123456789"), as MCAP, our cloud container, the thermal
// map file and the Livox SDK1 frame checksum all use it. zlib's table code runs at ~6 GB/s on one core, far
// above what the recorder writes.
//
// crc32_update(crc, bytes) continues from a previous CRC *value* (zlib's convention):
//   crc32_update(crc32_update(0, a), b) == crc32_update(0, a followed by b),
// and a protocol's "initial value" in that convention is the `crc` to start from (Livox: 0x564F580A).
#include <cstddef>
#include <cstdint>
#include <span>

namespace thermolio::util {

std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::byte> bytes) noexcept;
std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> bytes) noexcept;

inline std::uint32_t crc32(std::span<const std::byte> bytes) noexcept { return crc32_update(0, bytes); }
inline std::uint32_t crc32(std::span<const std::uint8_t> bytes) noexcept { return crc32_update(0, bytes); }

// Incremental, for a writer that checksums a chunk while it fills it.
class Crc32 {
 public:
  void update(std::span<const std::byte> bytes) noexcept { value_ = crc32_update(value_, bytes); }
  void update(std::span<const std::uint8_t> bytes) noexcept { value_ = crc32_update(value_, bytes); }
  std::uint32_t value() const noexcept { return value_; }
  void reset() noexcept { value_ = 0; }

 private:
  std::uint32_t value_ = 0;
};

}  // namespace thermolio::util
