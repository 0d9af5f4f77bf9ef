#pragma once
// zlib's CRC-32 (the container's checksum, CloudContainer.hpp) for other formats of ours that want the same
// check without linking zlib themselves (the thermal map file, fusion/ThermalMapFile.hpp). Incremental:
// crc32_update(crc32_update(0, a), b) == crc32_update(0, a followed by b).
#include <cstdint>
#include <span>

namespace thermolio::codec {

std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> bytes);

}  // namespace thermolio::codec
