#pragma once
// Our own small header around Draco's bytes. Draco's stream has no length, no checksum and no notion of
// which of its GENERIC attributes is the temperature, and its decoder trusts sizes it reads from the stream;
// the container lets the decoder refuse damaged or oversized input before Draco sees it.
//
// Layout, little-endian, kContainerHeaderSize = 20 bytes, then payload_length bytes of Draco stream:
//    0  char[4]  magic "TLCD" (Thermo-Lio Cloud, Draco)
//    4  u16      format version, kContainerFormatVersion
//    6  u16      flags: bit 0 temperature_c, bit 1 intensity, bit 2 time_s present (CloudAttributes.hpp);
//                voxel statistics: bit 3 temperature_std_c, 4 temperature_min_c, 5 temperature_max_c,
//                6 observations, 7 first_time_s, 9 last_time_s, 10 voxel_size_m (added with issue 5;
//                a version-1 reader from before refuses them as unknown bits, so the version stays 1);
//                bit 8 kd-tree method (clear: sequential); every other bit zero
//    8  u32      point count
//   12  u32      payload length
//   16  u32      CRC-32 (zlib's) of bytes 0..15 followed by the payload, so a flipped header bit is caught
//                as surely as a flipped payload bit
// A cloud of zero points has an empty payload: Draco is not asked to encode nothing.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/codec/DecodeOptions.hpp"

namespace thermolio::codec {

inline constexpr std::array<char, 4> kContainerMagic{'T', 'L', 'C', 'D'};
inline constexpr std::uint16_t kContainerFormatVersion = 1;
inline constexpr std::size_t kContainerHeaderSize = 20;
inline constexpr std::uint16_t kFlagKdTree = 1u << 8;

enum class DracoMethod : std::uint8_t { kSequential, kKdTree };

struct ContainerHeader {
  std::uint16_t attribute_flags = 0;  // kAttributeFlagMask bits
  DracoMethod method = DracoMethod::kKdTree;
  std::uint32_t point_count = 0;
  std::uint32_t payload_length = 0;  // filled in by write_container()
  std::uint32_t crc32 = 0;           // filled in by write_container()
};

// Header (with payload_length and CRC computed here) followed by the payload.
std::vector<std::uint8_t> write_container(const ContainerHeader& header,
                                          std::span<const std::uint8_t> payload);

// Checks magic, version, flags, that the payload is exactly as long as the header says, the CRC, and the
// point count against options, in that order; throws CodecError naming the first failure. Reads no more
// than `bytes` and allocates nothing. The payload is bytes.subspan(kContainerHeaderSize).
ContainerHeader read_container_header(std::span<const std::uint8_t> bytes, const DecodeOptions& options);

// zlib CRC-32 of header bytes 0..15 and the payload, as stored at offset 16.
std::uint32_t container_crc32(std::span<const std::uint8_t> header_prefix,
                              std::span<const std::uint8_t> payload);

}  // namespace thermolio::codec
