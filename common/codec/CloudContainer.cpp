#include "common/codec/CloudContainer.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

#include "common/codec/CloudAttributes.hpp"
#include "common/codec/CodecError.hpp"
#include "common/codec/HexFormat.hpp"
#include "common/util/Crc32.hpp"
#include "common/util/LittleEndian.hpp"

namespace thermolio::codec {
namespace {

constexpr std::size_t kCrcCoveredHeaderBytes = 16;
constexpr std::uint16_t kKnownFlags = kAttributeFlagMask | kFlagKdTree;

}  // namespace

std::uint32_t container_crc32(std::span<const std::uint8_t> header_prefix,
                              std::span<const std::uint8_t> payload) {
  return util::crc32_update(util::crc32(header_prefix), payload);
}

std::vector<std::uint8_t> write_container(const ContainerHeader& header,
                                          std::span<const std::uint8_t> payload) {
  if (payload.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw CodecError(CodecErrorKind::kLimitExceeded, "Draco payload of " + std::to_string(payload.size()) +
                                                         " bytes exceeds the 4 GiB container");
  }
  if ((header.attribute_flags & ~kAttributeFlagMask) != 0) {
    throw CodecError(CodecErrorKind::kInvalidOptions, "attribute flags " + hex(header.attribute_flags) +
                                                          " have bits outside the attribute mask");
  }
  std::vector<std::uint8_t> out(kContainerHeaderSize + payload.size());
  std::memcpy(out.data(), kContainerMagic.data(), kContainerMagic.size());
  util::store_u16_le(out.data() + 4, kContainerFormatVersion);
  const std::uint16_t flags =
      header.attribute_flags | (header.method == DracoMethod::kKdTree ? kFlagKdTree : std::uint16_t{0});
  util::store_u16_le(out.data() + 6, flags);
  util::store_u32_le(out.data() + 8, header.point_count);
  util::store_u32_le(out.data() + 12, static_cast<std::uint32_t>(payload.size()));
  if (!payload.empty()) std::memcpy(out.data() + kContainerHeaderSize, payload.data(), payload.size());
  const std::uint32_t crc = container_crc32(std::span(out.data(), kCrcCoveredHeaderBytes), payload);
  util::store_u32_le(out.data() + 16, crc);
  return out;
}

ContainerHeader read_container_header(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
  // Magic first, when there is enough of it, so that a foreign message is called foreign, not truncated.
  if (bytes.empty()) throw CodecError(CodecErrorKind::kTruncated, "empty message, expected a 20-byte header");
  const std::size_t magic_bytes = std::min(bytes.size(), kContainerMagic.size());
  if (std::memcmp(bytes.data(), kContainerMagic.data(), magic_bytes) != 0) {
    throw CodecError(CodecErrorKind::kBadMagic, "message does not start with \"TLCD\" (first bytes " +
                                                    hex_bytes(bytes.first(magic_bytes)) + ")");
  }
  if (bytes.size() < kContainerHeaderSize) {
    throw CodecError(CodecErrorKind::kTruncated, "message of " + std::to_string(bytes.size()) +
                                                     " bytes is shorter than the 20-byte header");
  }
  const std::uint8_t* h = bytes.data();
  const std::uint16_t version = util::load_u16_le(h + 4);
  if (version != kContainerFormatVersion) {
    throw CodecError(CodecErrorKind::kUnsupportedVersion, "format version " + std::to_string(version) +
                                                              ", this reader knows only version " +
                                                              std::to_string(kContainerFormatVersion));
  }
  const std::uint16_t flags = util::load_u16_le(h + 6);
  if ((flags & ~kKnownFlags) != 0) {
    throw CodecError(CodecErrorKind::kCorrupt, "header flags " + hex(flags) + " have unknown bits " +
                                                   hex(static_cast<std::uint16_t>(flags & ~kKnownFlags)));
  }
  ContainerHeader header;
  header.attribute_flags = flags & kAttributeFlagMask;
  header.method = (flags & kFlagKdTree) != 0 ? DracoMethod::kKdTree : DracoMethod::kSequential;
  header.point_count = util::load_u32_le(h + 8);
  header.payload_length = util::load_u32_le(h + 12);
  header.crc32 = util::load_u32_le(h + 16);

  const std::size_t available = bytes.size() - kContainerHeaderSize;
  if (available < header.payload_length) {
    throw CodecError(CodecErrorKind::kTruncated, "header announces a payload of " +
                                                     std::to_string(header.payload_length) + " bytes, only " +
                                                     std::to_string(available) + " follow");
  }
  if (available > header.payload_length) {
    throw CodecError(CodecErrorKind::kCorrupt, std::to_string(available - header.payload_length) +
                                                   " bytes follow the " +
                                                   std::to_string(header.payload_length) + "-byte payload");
  }
  const std::uint32_t crc =
      container_crc32(bytes.first(kCrcCoveredHeaderBytes), bytes.subspan(kContainerHeaderSize));
  if (crc != header.crc32) {
    throw CodecError(CodecErrorKind::kCorrupt, "CRC-32 " + hex(crc) +
                                                   " of header and payload does not match " +
                                                   hex(header.crc32) + " stored in the header");
  }
  if (header.point_count > options.max_point_count) {
    throw CodecError(
        CodecErrorKind::kLimitExceeded,
        "header claims " + std::to_string(header.point_count) +
            " points, more than DecodeOptions::max_point_count = " + std::to_string(options.max_point_count));
  }
  if ((header.point_count == 0) != (header.payload_length == 0)) {
    throw CodecError(CodecErrorKind::kCorrupt,
                     "header claims " + std::to_string(header.point_count) + " points with a payload of " +
                         std::to_string(header.payload_length) +
                         " bytes (an empty cloud has an empty payload, and only it)");
  }
  return header;
}

}  // namespace thermolio::codec
